// prt-test: +W160 +H120 -A
// blob: transformed components (non-uniform scale makes an ellipsoid, rotated and scaled
// cylinders, a uniform scale and translate keep a sphere) and a transformed blob
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -8> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
blob {
  threshold 0.5
  sphere { <0, 0, 0>, 1, 1 scale <2, 0.6, 1> rotate 30*z }
  sphere { <0.5, 0, 0>, 0.5, 1 scale 2 translate <1, 0.5, 0> }
  cylinder { <0, 0, 0>, <0, 2, 0>, 0.5, 1 rotate -40*z scale <1, 1, 2> translate <-1.5, 0, 0> }
  sphere { <0, 0, 0>, 1, 1 matrix <1, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, -1, -1> }
  pigment { color rgb <1, 0.8, 0.3> }
  finish { phong 0.5 }
  scale <1, 1.2, 1>
  rotate -20*y
  translate 0.2*y
}
plane { y, -1.8 pigment { color rgb 0.8 } }

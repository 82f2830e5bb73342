// prt-test: +W160 +H120 -A
// blob: negative strengths carve dents and holes; sturm
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -7> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
blob {
  threshold 0.4
  cylinder { <-2.5, 0, 0>, <2.5, 0, 0>, 1.2, 1 }
  sphere { <0, 0.8, 0>, 1.2, -2 }
  sphere { <-1.5, 0, -0.8>, 0.8, strength -1 }
  sphere { <1.6, 0.5, 0>, 1, 1.5 }
  sturm
  pigment { color rgb <0.8, 0.2, 0.2> }
  finish { phong 1 }
  rotate 10*y
}
plane { y, -1.5 pigment { color rgb 0.8 } }

// prt-test: +W160 +H120 -A
// blob: cylinder components (one along the view direction, one oblique), joined to a sphere
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -8> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
blob {
  threshold 0.6
  cylinder { <-2.5, 0, 0>, <2.5, 0, 0>, 0.8, 1 }
  cylinder { <0, 0, -2.5>, <0, 0, 2.5>, 0.8, strength 1 }
  cylinder { <-1.5, -1, 1>, <1.5, 1.5, 1>, 0.6, 1.2 }
  sphere { <0, 0.8, 0>, 1, 1 }
  pigment { color rgb <0.3, 0.8, 0.4> }
  finish { specular 0.5 }
}
plane { y, -1.5 pigment { color rgb 0.8 } }

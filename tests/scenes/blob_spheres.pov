// prt-test: +W160 +H120 -A
// blob: sphere components (new syntax, with and without the strength keyword), hierarchy off
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -7> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
blob {
  threshold 0.5
  sphere { <-1.2, 0, 0>, 1.2, strength 1 }
  sphere { <0, 0.3, 0>, 1.1, 1 }
  sphere { <1.2, 0, 0.2>, 1.3, strength 1.5 }
  sphere { <0.2, -0.9, -0.5>, 0.8, 2 }
  hierarchy off
  pigment { color rgb <1, 0.5, 0.2> }
  finish { phong 0.8 }
}
plane { y, -1.5 pigment { color rgb 0.8 } }

// prt-test: +W160 +H120
// tests: inverse — intersection with an inverted sphere (equals difference), inverse plane as half-space, camera inside an inverted sphere-shell room
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.8, 0> }
light_source { <-3, 6, -4> color rgb 1 }
sphere { <0, 0, 0>, 12 inverse pigment { rgb <0.5, 0.6, 0.8> } }
plane { y, 0 pigment { rgb 0.7 } }
intersection {
  box { -0.7, 0.7 }
  sphere { <0, 0.3, -0.4>, 0.8 inverse }
  rotate y*20 translate <-1.7, 0.7, 0> pigment { rgb <0.9, 0.3, 0.2> }
}
intersection {
  sphere { 0, 0.9 }
  plane { <0.3, 0.2, 1>, -0.1 inverse }
  translate <1.6, 0.7, 0> pigment { rgb <0.3, 0.85, 0.3> }
}
difference {
  sphere { 0, 0.5 }
  object { sphere { 0, 0.3 } inverse }
  translate <0, 0.5, -1.5> pigment { rgb <1, 0.9, 0.2> }
}

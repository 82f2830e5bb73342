// prt-test: +W160 +H120
// tests: CSG difference — box minus sphere (cavity lit inside), drilled cylinders, difference of a difference, cutter with its own colour
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6.5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <4, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.7 } }
difference {
  box { -0.7, 0.7 }
  sphere { <0, 0.3, -0.3>, 0.85 pigment { rgb <1, 0.9, 0.3> } }
  rotate y*25 translate <-2.2, 0.7, 0> pigment { rgb <0.9, 0.3, 0.2> }
}
difference {
  cylinder { <0, 0, 0>, <0, 1.4, 0>, 0.8 }
  cylinder { <0, -1, 0>, <0, 2, 0>, 0.5 }
  cylinder { <-1, 0.7, 0>, <1, 0.7, 0>, 0.3 }
  cylinder { <0, 0.7, -1>, <0, 0.7, 1>, 0.3 }
  translate <0, 0, 0.4> pigment { rgb <0.2, 0.6, 0.9> }
}
difference {
  difference { sphere { 0, 0.85 } box { <-1, 0, -1>, <0, 1, 0> } }
  sphere { <0.6, -0.3, -0.6>, 0.5 }
  rotate y*-30 translate <2.2, 0.85, 0> pigment { rgb <0.3, 0.85, 0.3> } finish { phong 0.3 }
}

// prt-test: +W160 +H120
// tests: CSG union — overlapping members, texture on the union inherited by untextured members, a member's own texture wins, nested union
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
union {
  sphere { <0, 1, 0>, 0.8 }
  box { <-0.5, 0, -0.5>, <0.5, 1.1, 0.5> pigment { rgb <0.2, 0.5, 0.9> } }
  cylinder { <-1.4, 1, 0>, <1.4, 1, 0>, 0.2 }
  union {
    sphere { <-1.5, 1, 0>, 0.35 }
    sphere { <1.5, 1, 0>, 0.35 pigment { rgb <1, 0.9, 0.2> } }
  }
  pigment { rgb <0.9, 0.25, 0.2> }
  finish { phong 0.4 }
}
union {
  sphere { <0, 0.4, 0>, 0.4 } sphere { <0.45, 0.4, 0>, 0.3 } sphere { <0.8, 0.3, 0>, 0.25 }
  pigment { rgb <0.3, 0.8, 0.3> }
  rotate y*30 translate <-2.5, 0, -1>
}

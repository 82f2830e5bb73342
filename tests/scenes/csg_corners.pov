// prt-test: +W160 +H120
// tests: CSG corner cases — wedge from two planes ∩ a cylinder, difference cut by a plane, torus and open cylinder inside CSG (inside tests), empty intersection (invisible, no shadow), cutter that swallows its object, merge with an inverse member, shadow of a hole
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -6.5> look_at <0, 0.6, 0> }
light_source { <-3, 9, -5> color rgb 1 }
light_source { <4, 3, -6> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.75 } }
// wedge: cylinder cut by two planes
intersection {
  cylinder { <0, 0, 0>, <0, 1, 0>, 0.9 }
  plane { <1, 0, -0.3>, 0 } plane { <-0.4, 0, -1>, 0 }
  rotate y*-20 translate <-2.3, 0, 0.3> pigment { rgb <0.9, 0.3, 0.2> }
}
// torus with a box bite taken out, box bitten by the torus
difference {
  torus { 0.7, 0.25 rotate x*-60 }
  box { <0, -1, -1>, <1, 1, 0> }
  translate <0, 0.95, 0.6> pigment { rgb <0.2, 0.6, 0.9> }
}
// thick ring: difference of a sphere and an open cylinder (open cylinder as a cutter is still solid inside)
difference {
  sphere { 0, 0.7 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.35 open }
  plane { <0, 1, -1>, -0.3 inverse }
  translate <2.2, 0.7, 0> pigment { rgb <0.3, 0.85, 0.3> }
}
// empty intersection: must render nothing and cast nothing
intersection { sphere { <-1, 0.5, -1.5>, 0.3 } sphere { <1, 0.5, -1.5>, 0.3 } pigment { rgb 0 } }
// object swallowed by its cutter
difference { sphere { <0, 2.5, 2>, 0.2 } box { <-1, 1.5, 1>, <1, 3.5, 3> } pigment { rgb 0 } }
// merge with an inverse member = box with a spherical cavity that opens at the top
merge {
  box { <-0.45, 0, -0.45>, <0.45, 0.6, 0.45> }
  sphere { <0, 0.62, 0>, 0.35 inverse }
  translate <-0.5, 0, -1.5> pigment { rgb <1, 0.85, 0.2> }
}
// ring floating above the floor: its shadow has a hole
difference { cylinder { <0, 1.5, 0>, <0, 1.6, 0>, 0.5 } cylinder { <0, 1, 0>, <0, 2, 0>, 0.3 } translate <1, 0, -1.4> pigment { rgb <0.8, 0.4, 0.9> } }

// prt-test: +W160 +H120
// tests: quadric (general 10-term form) — ellipsoid, hyperboloid of one sheet and paraboloid clipped by boxes, cross terms
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.9, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -3> color rgb 0.35 }
plane { y, 0 pigment { rgb 0.7 } }
// ellipsoid x^2/1 + y^2/0.49 + z^2/0.36 = 1
quadric { <1, 2.0408, 2.7778>, <0, 0, 0>, <0, 0, 0>, -1 translate <-2.3, 0.7, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
// hyperboloid of one sheet x^2 - y^2 + z^2 = 0.25
intersection {
  quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.25 }
  box { <-2, -0.9, -2>, <2, 0.9, 2> }
  translate <0, 0.9, 0.5> pigment { rgb <0.2, 0.6, 0.9> }
}
// paraboloid y = x^2 + z^2 (opening up), with an xz cross term
intersection {
  quadric { <1, 0, 1>, <0, 0.5, 0>, <0, -1, 0>, 0 }
  box { <-2, 0, -2>, <2, 1.5, 2> }
  translate <2.3, 0.05, 0> pigment { rgb <0.3, 0.85, 0.3> }
}

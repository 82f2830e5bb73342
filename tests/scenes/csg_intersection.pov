// prt-test: +W160 +H120
// tests: CSG intersection — sphere∩box (rounded cube), three cylinders (Steinmetz solid), sphere∩plane half-space, nested intersection
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.7 } }
intersection {
  box { -0.7, 0.7 } sphere { 0, 0.92 }
  rotate <0, 30, 0> translate <-2.2, 0.7, 0> pigment { rgb <0.9, 0.3, 0.2> }
}
intersection {
  cylinder { -x, x, 0.7 } cylinder { -y, y, 0.7 } cylinder { -z, z, 0.7 }
  rotate <20, 40, 0> translate <0, 0.9, 0.3> pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.5 }
}
intersection {
  sphere { 0, 0.9 }
  plane { <1, 1, -1>, 0.2 }
  intersection { box { <-2, -2, -2>, <2, 2, 0.5> } sphere { 0, 1.5 } }
  translate <2.2, 0.9, 0> pigment { rgb <0.3, 0.85, 0.3> }
}

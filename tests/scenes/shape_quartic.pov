// prt-test: +W160 +H120 -A
// quartic (a torus written as a quartic, clipped), cubic and poly surfaces
#version 3.7;
camera { location <0, 4, -9> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
// torus R = 1.2, r = 0.4: (x2+y2+z2 + R2 - r2)^2 - 4 R2 (x2 + z2) = 0 with y and z swapped
// (the axis along y): 35 terms x4, x3y, x3z, x3, x2y2, x2yz, x2y, x2z2, x2z, x2, xy3, ...
#declare K = 1.2*1.2 - 0.4*0.4;
#declare F = 4*1.2*1.2;
quartic {
  < 1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K - F,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0,
    1, 0, 2*K - F, 0, K*K >
  sturm
  bounded_by { sphere { 0, 1.7 } }
  pigment { color rgb <1, 0.6, 0.2> }
  translate <-2.2, 0, 0>
}
// cubic: x3 + y3 + z3 - 1 = 0 type surface clipped by a box (20 terms)
cubic {
  < 1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 0, 0, 0, 1, 0, 0, -0.5 >
  clipped_by { box { -1, 1 } }
  bounded_by { box { -1, 1 } }
  pigment { color rgb <0.3, 0.9, 0.4> }
  rotate <20, 30, 0>
  translate <0.6, 0, 0>
}
// poly 2: an ellipsoid x2 + 2 y2 + z2 - 1 = 0 (10 terms)
poly { 2, < 1, 0, 0, 0, 2, 0, 0, 1, 0, -1 >
  pigment { color rgb <0.4, 0.5, 1> }
  translate <2.6, 0, 0>
}
plane { y, -1.5 pigment { checker color rgb 1 color rgb 0.5 } }

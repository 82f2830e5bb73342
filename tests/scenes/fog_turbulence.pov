// prt-test: +W160 +H120 -A
// tests: fog turbulence (vector), octaves, omega, lambda, turb_depth on a constant and on a ground fog
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
fog { distance 8 color rgb <0.8, 0.6, 0.5> turbulence <2, 1.5, 2.5> octaves 4 omega 0.6 lambda 2.5 turb_depth 1.2 }
sphere { <-1.5, 1, 1>, 1 pigment { rgb <0.1, 0.9, 0.2> } }
box { <0.5, 0, 2>, <2.5, 2.5, 4> pigment { rgb <0.2, 0.3, 1> } }
plane { y, 0 pigment { rgb 0.9 } }

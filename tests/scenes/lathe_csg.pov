// lathe_csg.pov — lathe and sor inside CSG: difference, intersection, merge and inverse all
// rely on their inside tests (crossing count for lathe, radius for sor).
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
difference {
  lathe { 5, <0,0>, <1,0>, <0.8,1.5>, <0.5,1.8>, <0,1.8> }
  box { <-2,0.7,-2>, <0,3,0> }
  pigment { rgb <1,0.6,0.2> } translate <-1.5,0,0> }
intersection {
  sor { 5, <0,-0.1>, <0.9,0>, <0.6,0.8>, <0.9,1.6>, <0.5,1.8> }
  sphere { <0,0.9,0>, 0.85 }
  pigment { rgb <0.3,0.6,1> } }
difference {
  box { <-0.6,0,-0.6>, <0.6,1.6,0.6> }
  lathe { quadratic_spline 5, <0,0>, <0,0.2>, <0.5,0.6>, <0.3,1.2>, <0,1.7> }
  pigment { rgb <0.6,1,0.3> } rotate <0,30,0> translate <1.6,0,0> }
merge {
  sor { 4, <0,0>, <0.3,0.2>, <0.3,1.0>, <0,1.2> }
  sphere { <0,1.05,0>, 0.25 }
  pigment { rgb <1,1,1> filter 0.6 } translate <0.2,0,-1.8> }

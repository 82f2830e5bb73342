// prt-test: +W160 +H120 +A0.2 +AM2 +R3 -J
// tests: anti-aliasing method 2 (adaptive recursive subdivision, depth 3, threshold 0.2), no jitter; thin rods, small spheres, sharp shadow edges
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.95 } }
#for (I, 0, 11)
  sphere { <-2.6 + I * 0.48, 0.15 + mod(I, 3) * 0.4, 0.5>, 0.04 + I * 0.012 pigment { rgb <0.1, 0.2, 0.8> } }
#end
cylinder { <-3, 1.8, 1>, <3, 1.2, 1>, 0.015 pigment { rgb 0 } }
cylinder { <-3, 0.02, -1>, <3, 0.02, -0.3>, 0.02 pigment { rgb <0.9, 0.1, 0.1> } }
box { <-0.5, 0, -1.5>, <0.5, 0.05, -1.2> rotate y*15 pigment { rgb 0 } }

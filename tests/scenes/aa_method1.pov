// prt-test: +W160 +H120 +A0.3 +AM1 -J
// tests: anti-aliasing method 1 (non-adaptive supersampling of pixels over threshold 0.3), no jitter; thin lines and high-contrast edges
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb 0 }
plane { y, 0 pigment { rgb 1 } }
#for (I, 0, 9)
  cylinder { <-2.5 + I * 0.5, 0, 1>, <-2.5 + I * 0.5 + 0.3, 2.5, 1>, 0.02 + I * 0.006 pigment { rgb <1, 0.2, 0.1> } }
#end
sphere { <0, 0.7, -0.5>, 0.7 pigment { rgb <0.1, 0.3, 1> } finish { phong 1 phong_size 100 } }
box { <1.4, 0, -1.2>, <2.2, 0.8, -0.4> rotate y*20 pigment { rgb 0.05 } }

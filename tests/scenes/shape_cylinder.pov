// prt-test: +W160 +H120
// tests: cylinder — closed, open (inside visible and lit), along an arbitrary axis, thin rod
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -6> look_at <0, 0.5, 0> }
light_source { <-3, 8, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
cylinder { <-2, 0, 0>, <-2, 1.5, 0>, 0.7 pigment { rgb <0.9, 0.3, 0.2> } }
cylinder { <0.3, 0, 0.5>, <0.3, 1.2, 0.5>, 0.8 open pigment { rgb <0.2, 0.6, 0.9> } }
cylinder { <1.5, 0.3, -1.5>, <2.8, 1.8, 0.5>, 0.35 pigment { rgb <0.3, 0.8, 0.3> } }
cylinder { <-3, 0.1, -1.5>, <2, 0.1, -2>, 0.08 pigment { rgb <1, 0.9, 0.2> } }

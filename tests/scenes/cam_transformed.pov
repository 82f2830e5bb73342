// prt-test: +W160 +H120
// tests: camera transformed after definition — rotate and translate on the camera, angle and look_at then moved as a whole
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 55 rotate <25, -40, 0> translate <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.7, 0.5> } }
background { rgb <0.3, 0.3, 0.4> }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } }
box { <-2, 0, 1>, <-1.2, 1.6, 1.8> pigment { rgb <0.2, 0.5, 0.9> } }
cylinder { <1.5, 0, 1>, <1.5, 2, 1>, 0.3 pigment { rgb <0.9, 0.9, 0.2> } }
cone { <1, 0, -2>, 0.5, <1, 1.2, -2>, 0 pigment { rgb <0.3, 0.85, 0.3> } }

// prt-test: +W160 +H120
// tests: plane primitive — floor, a tilted wall with an unnormalised normal and offset, a ceiling seen from below; shadows on planes
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> }
light_source { <2, 4, -4> color rgb 1 }
plane { y, -0.5 pigment { rgb <0.8, 0.7, 0.6> } }
plane { <1, 0, -2>, -3 pigment { rgb <0.3, 0.5, 0.8> } }
plane { -y, -4 pigment { rgb <0.9, 0.9, 0.5> } }
plane { <-1, 0, 0>, -3.5 pigment { rgb <0.4, 0.8, 0.4> } }
sphere { <0, 0.5, 0>, 1 pigment { rgb <0.9, 0.2, 0.2> } }

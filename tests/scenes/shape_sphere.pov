// prt-test: +W160 +H120
// tests: sphere primitive — several radii and centres, one tiny, one large and close; point light, floor plane
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.7, 0.6> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.2, 0.1> } }
sphere { <-2.2, 0.5, 0.5>, 0.5 pigment { rgb <0.1, 0.6, 0.9> } }
sphere { <2.1, 0.7, -0.3>, 0.7 pigment { rgb <0.2, 0.8, 0.2> } }
sphere { <0.9, 0.15, -1.6>, 0.15 pigment { rgb <1, 0.9, 0.1> } }
sphere { <-1.1, 2.6, 3>, 1.4 pigment { rgb <0.7, 0.3, 0.8> } }

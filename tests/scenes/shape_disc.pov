// prt-test: +W160 +H120
// tests: disc — plain, with hole radius, tilted, seen from its back side; shadows cast by discs
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <-3, 8, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
disc { <-2, 1, 0>, <0, 0, -1>, 0.9 pigment { rgb <0.9, 0.3, 0.2> } }
disc { <0, 1.2, 0.5>, <0.3, 0.5, -1>, 1.0, 0.45 pigment { rgb <0.2, 0.6, 0.9> } }
disc { <2.1, 1, 0>, <-1, 0, 1>, 0.8 pigment { rgb <0.3, 0.85, 0.3> } }
disc { <0, 0.6, -2>, y, 0.5, 0.2 pigment { rgb <1, 0.9, 0.2> } }

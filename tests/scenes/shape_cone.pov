// prt-test: +W160 +H120
// tests: cone — pointed, truncated, open truncated (inside visible), upside-down, base radius smaller than cap
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
cone { <-2.5, 0, 0>, 0.8, <-2.5, 2, 0>, 0 pigment { rgb <0.9, 0.3, 0.2> } }
cone { <-0.7, 0, 0>, 0.8, <-0.7, 1.4, 0>, 0.35 pigment { rgb <0.2, 0.6, 0.9> } }
cone { <1.1, 0, -0.3>, 0.3, <1.1, 1.3, -0.3>, 0.8 open pigment { rgb <0.3, 0.8, 0.3> } }
cone { <2.8, 1.8, 0.5>, 0.7, <2.8, 0, 0.5>, 0.1 pigment { rgb <1, 0.85, 0.2> } }

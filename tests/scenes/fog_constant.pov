// prt-test: +W160 +H120 -A
// tests: constant fog (fog_type 1, the default) over objects at several depths, a floor and the background it hides
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
fog { distance 6 color rgb <0.8, 0.75, 0.7> }
sphere { <-1.8, 1, -2>, 0.8 pigment { rgb <1, 0.2, 0.1> } }
sphere { <0.5, 1, 2>, 1 pigment { rgb <0.1, 0.9, 0.2> } }
box { <1.5, 0, 7>, <3.5, 3, 9> pigment { rgb <0.2, 0.3, 1> } }
plane { y, 0 pigment { rgb 0.9 } }

// prt-test: +W160 +H120 -A
// tests: fog colour filter (tints what is seen through it) and transmit (least light let through) over the background and a far wall
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.9, 0.6, 0.2> }
fog { distance 4 color rgbft <0.2, 0.4, 0.9, 0.6, 0.3> }
sphere { <-1.5, 1, 0>, 1 pigment { rgb <1, 1, 1> } }
box { <-1, 0, 10>, <6, 4, 11> pigment { rgb <0.9, 0.9, 0.9> } }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.5> } }

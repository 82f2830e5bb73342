// prt-test: +W160 +H120
// tests: pigment filter vs transmit (rgbf, rgbt, rgbft, colour keyword form), against a striped backdrop of boxes, no ior (straight through)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 1, 0> }
light_source { <-3, 6, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
box { <-4, 0, 2>, <-1.5, 3, 2.2> pigment { rgb <1, 1, 1> } }
box { <-1.5, 0, 2>, <1.5, 3, 2.2> pigment { rgb <0.9, 0.9, 0.2> } }
box { <1.5, 0, 2>, <4, 3, 2.2> pigment { rgb <0.2, 0.3, 0.9> } }
box { <-4, 1.3, 1.9>, <4, 1.6, 2.0> pigment { rgb <0.1, 0.1, 0.1> } }
sphere { <-2.2, 1.1, 0>, 0.65 pigment { rgbf <1, 0.2, 0.2, 0.8> } }
sphere { <-0.75, 1.1, 0>, 0.65 pigment { rgbt <1, 0.2, 0.2, 0.8> } }
sphere { <0.75, 1.1, 0>, 0.65 pigment { rgbft <0.2, 1, 0.2, 0.5, 0.3> } }
sphere { <2.2, 1.1, 0>, 0.65 pigment { color red 1 green 0.6 blue 0.1 filter 0.6 transmit 0.2 } }
box { <-0.5, 0, -1.5>, <0.5, 0.5, -1.2> pigment { rgbf <0.5, 0.5, 1, 1> } }

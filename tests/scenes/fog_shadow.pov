// prt-test: +W160 +H120 -A
// tests: fog on shadow rays for a light with media_attenuation on (through a filtering pane and a solid glass ball), none for a light without it
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 1, 0> angle 60 }
light_source { <-6, 8, -4> color rgb <20, 18, 16> media_attenuation on }
light_source { <6, 8, -4> color rgb <0.3, 0.3, 0.4> }
background { color rgb <0.1, 0.2, 0.6> }
fog { distance 6 color rgb <0.5, 0.5, 0.55> }
box { <-2.5, 1.5, -1>, <-0.5, 3.5, -0.9> pigment { rgbf <0.6, 1, 0.6, 0.8> } hollow }
sphere { <1.5, 1, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.0 } }
sphere { <-1.5, 0.6, 1.5>, 0.6 pigment { rgb <1, 0.3, 0.1> } }
plane { y, 0 pigment { rgb 0.9 } }

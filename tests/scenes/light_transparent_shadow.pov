// prt-test: +W160 +H120
// tests: shadows filtered through transparent objects — filter tints the shadow, transmit lightens it, two overlapping coloured panes, a no_shadow pane, an ior sphere (straight-line shadow ray, POV style)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0.3, 0> }
light_source { <0, 8, -2> color rgb 1.2 }
plane { y, 0 pigment { rgb 1 } }
box { <-2.8, 1.2, -0.8>, <-1.6, 1.25, 0.4> pigment { rgbf <1, 0.2, 0.2, 0.9> } }
box { <-1.2, 1.2, -0.8>, <0, 1.25, 0.4> pigment { rgbt <0.2, 0.2, 1, 0.7> } }
box { <0.4, 1.0, -0.8>, <1.4, 1.05, 0.4> pigment { rgbf <1, 1, 0, 0.9> } }
box { <0.9, 1.4, -0.5>, <1.9, 1.45, 0.7> pigment { rgbf <0, 1, 1, 0.9> } }
box { <2.2, 1.2, -0.8>, <3, 1.25, 0.4> pigment { rgbf <0.2, 1, 0.2, 0.9> } no_shadow }
sphere { <0, 0.6, -2>, 0.5 pigment { rgbf <1, 0.7, 0.4, 0.9> } interior { ior 1.5 } }

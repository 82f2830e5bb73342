// prt-test: +W160 +H120
// tests: no_shadow (object lit but casts no shadow, also on a CSG), hollow (accepted; no visible effect without media), ordinary shadow beside
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> }
light_source { <-2, 8, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-2, 1, 0>, 0.7 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <0, 1, 0>, 0.7 pigment { rgb <0.2, 0.6, 0.9> } no_shadow }
union { box { <-0.4, 0.3, -0.4>, <0.4, 1.1, 0.4> } sphere { <0, 1.3, 0>, 0.35 } no_shadow
  translate x*2 pigment { rgb <0.3, 0.85, 0.3> } }
sphere { <0, 0.4, -1.6>, 0.4 hollow pigment { rgb <1, 0.9, 0.2> } }
sphere { <-1, 0.3, -1.8>, 0.3 hollow on pigment { rgbf <1, 1, 1, 0.7> } }

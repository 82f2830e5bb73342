// prt-test: +W160 +H120 -A
// img_alpha_shadow: shadows through an alpha PNG and through palette entries with filter/transmit
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,3,-5> look_at <0,0.5,0> angle 50 }
light_source { <2,8,-6> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
plane { z, 0 pigment { image_map { png "../images/card_alpha.png" once } translate <-0.5,0,0> scale 2 } clipped_by { box { <-1,0.2,-1>, <1,1.8,1> } } }
plane { z, 1 pigment { image_map { png "../images/pal.png" once filter 2, 0.9 transmit 4, 1 } translate <0,0,0> scale 1.5 translate <1,0.3,0> } clipped_by { box { <1,0.3,0>, <2.5,1.8,2> } } }

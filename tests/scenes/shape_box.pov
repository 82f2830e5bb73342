// prt-test: +W160 +H120
// tests: box primitive — corners given in either order, rotated boxes, a thin slab, shading of each face
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.2, 2.6, -4.8> look_at <0, 0.6, 0.3> }
light_source { <-5, 9, -3> color rgb 1 }
light_source { <6, 3, -8> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.75 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> pigment { rgb <0.9, 0.3, 0.2> } }
box { <1, 1, 1>, <-1, -1, -1> scale 0.5 rotate <0, 35, 0> translate <-2, 0.5, 0> pigment { rgb <0.2, 0.5, 0.9> } }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> rotate <30, 20, 45> translate <2, 0.9, -0.5> pigment { rgb <0.3, 0.85, 0.3> } }
box { <-2.5, 0, 1.5>, <2.5, 0.05, 2.5> pigment { rgb <0.9, 0.85, 0.2> } }

// prt-test: +W160 +H120 -A
// tests: prism with interior_texture: POV-Ray's side normals follow the winding (a clockwise outline shows its interior_texture outside), caps face +y
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.45 } }
prism { 0, 1, 5, <-1,-1>, <-1,1>, <1,1>, <1,-1>, <-1,-1> open translate x*-1.2 texture { pigment { rgb <1,0,0> } } interior_texture { pigment { rgb <0,1,0> } } }
prism { 0, 1, 5, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1> translate <1.2,0.3,0> rotate x*-30 texture { pigment { rgb <1,0,0> } } interior_texture { pigment { rgb <0,1,0> } } }

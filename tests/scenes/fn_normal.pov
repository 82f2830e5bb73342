// prt-test: +W160 +H120
// fn_normal: function patterns as normals (with bump amount, slope_map-free sampling) and in a normal_map
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Ripple = function { sin(sqrt(x*x + y*y) * 12) * 0.5 + 0.5 }
sphere { <-2.2,0,0>, 1 pigment { rgb <1,0.8,0.5> } normal { function { Ripple(x, y, z) } 0.8 } finish { phong 0.6 } }
sphere { <0,0,0>, 1 pigment { rgb <0.6,0.8,1> } normal { function { f_noise3d(x*5, y*5, z*5) } bump_size 1.5 } finish { phong 0.6 } }
sphere { <2.2,0,0>, 1 pigment { rgb <0.8,1,0.6> } finish { phong 0.6 }
  normal { function { abs(x) } normal_map { [0 bumps 0.8 scale 0.1] [1 function { f_sphere(x, y, z, 0.2) * 3 } 1] } } }

// prt-test: +W160 +H120
// fn_texture_map: a function pattern choosing textures (texture_map) and a function pattern with warps, turbulence and a wave form
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
plane { z, 1.5 texture { function { f_noise3d(x*2, y*2, 0) } texture_map {
  [0.4 pigment { rgb <0.2,0.3,0.8> } finish { ambient 0.3 }]
  [0.6 pigment { rgb <1,0.9,0.7> } normal { bumps 0.5 scale 0.2 } finish { phong 0.5 }] } } }
sphere { <-1.5,0,0>, 1.2 pigment { function { abs(x) + abs(y) } triangle_wave frequency 2 turbulence 0.3
  color_map { [0 rgb <1,0,0>] [1 rgb <1,1,0>] } } }
sphere { <1.5,0,0>, 1.2 pigment { function { f_r(x, y, z) } warp { repeat x*0.5 } phase 0.3 scale 0.7
  color_map { [0 rgb <0,0.5,0>] [0.5 rgb <0.9,1,0.9>] [1 rgb <0,0,0.5>] } } }

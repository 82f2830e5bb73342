// prt-test: +W160 +H120
// fn_noise3d: functions.inc noise functions (f_noise3d with the global noise generator, f_snoise3d, f_ridged_mf, f_noise_generator) as pigment functions
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 1 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Map = color_map { [0 rgb <0,0,0.3>] [0.5 rgb <0.9,0.9,0.6>] [1 rgb <0.6,0.1,0>] }
sphere { <-2.2,1.1,0>, 1 pigment { function { f_noise3d(x*3, y*3, z*3) } color_map { Map } } }
sphere { <0,1.1,0>, 1 pigment { function { f_snoise3d(x*4, y*4, z*4) * 0.5 + 0.5 } color_map { Map } } }
sphere { <2.2,1.1,0>, 1 pigment { function { f_ridged_mf(x*2, y*2, z*2, 0.9, 2.0, 5, 0.8, 1.5, 2) * 0.5 } color_map { Map } } }
sphere { <-2.2,-1.1,0>, 1 pigment { function { f_noise_generator(x*3, y*3, z*3, 3) } color_map { Map } } }
sphere { <0,-1.1,0>, 1 pigment { function { f_hetero_mf(x, y, z, 0.5, 2.1, 4, 0.3, 1, 2) * 0.4 + 0.3 } color_map { Map } } }
sphere { <2.2,-1.1,0>, 1 pigment { function { f_ridge(x*2, y*2, z*2, 2.2, 4.5, 0.6, 0.5, 0.3, 2) * 0.5 + 0.5 } color_map { Map } } }

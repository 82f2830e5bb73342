// prt-test: +W160 +H120
// fn_internal: functions.inc internal(N) functions (f_sphere, f_torus, f_rounded_box, f_superellipsoid, f_helix1, f_heart, f_r, f_th, f_ph) as pigment functions
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Map = color_map { [0 rgb <0,0,0.3>] [0.5 rgb <0.9,0.9,0.6>] [1 rgb <0.6,0.1,0>] }
#declare Bands = function(v) { abs(mod(v*4, 1)) }
sphere { <-2.2,1.1,0>, 1 pigment { function { Bands(f_sphere(x, y-0.3, z, 0.5)) } color_map { Map } } }
sphere { <0,1.1,0>, 1 pigment { function { Bands(f_torus(x, y, z, 0.6, 0.2)) } color_map { Map } } }
sphere { <2.2,1.1,0>, 1 pigment { function { Bands(f_rounded_box(x, y, z, 0.1, 0.5, 0.3, 0.4)) } color_map { Map } } }
sphere { <-2.2,-1.1,0>, 1 pigment { function { Bands(f_superellipsoid(x*1.5, y*1.5, z*1.5, 0.3, 0.6)) } color_map { Map } } }
sphere { <0,-1.1,0>, 1 pigment { function { Bands(f_helix1(x, y, z, 2, 3, 0.1, 0.6, 1, 1, 0) + 0.1*f_heart(x, y, z, 1)) } color_map { Map } } }
sphere { <2.2,-1.1,0>, 1 pigment { function { Bands(f_r(x,y,z) + f_th(x,y,z)/6.3 + f_ph(x,y,z)/3) } color_map { Map } } }

// prt-test: +W160 +H120
// fn_pattern: pattern functions (function { pattern { ... } }) and functions.inc's f_agate/f_wood/f_checker, used by other functions
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Map = color_map { [0 rgb <0,0,0.3>] [0.5 rgb <0.9,0.9,0.6>] [1 rgb <0.6,0.1,0>] }
#declare Marb = function { pattern { marble turbulence 0.6 scale 0.5 } }
#declare Agt = function { pattern { agate scale 0.7 } }
#declare Chk = function { pattern { checker scale 0.4 } }
sphere { <-2.2,1.1,0>, 1 pigment { function { Marb(x, y, z) } color_map { Map } } }
sphere { <0,1.1,0>, 1 pigment { function { Agt(x, y, z) * 0.5 + Chk(x, y, z) * 0.5 } color_map { Map } } }
sphere { <2.2,1.1,0>, 1 pigment { function { f_wood(x*3, y*3, z*3) } color_map { Map } } }
sphere { <-2.2,-1.1,0>, 1 pigment { function { f_granite(x, y, z) } color_map { Map } } }
sphere { <0,-1.1,0>, 1 pigment { function { f_checker(x*2, y*2, z*2) * 0.3 + f_spiral1(x, y, z) * 0.7 } color_map { Map } } }
sphere { <2.2,-1.1,0>, 1 pigment { function { f_bozo(x*3, y*3, z*3) * f_onion(x*2, y*2, z*2) } color_map { Map } } }

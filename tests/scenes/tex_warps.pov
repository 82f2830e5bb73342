// prt-test: +W160 +H120
// tex_warps: warp turbulence, repeat with flip, black_hole, planar/cylindrical/spherical/toroidal/cubic mapping
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { checker rgb <1,0,0>, rgb 1 scale 0.3 warp { turbulence 0.5 octaves 3 } } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { gradient x color_map { [0 rgb 0] [1 rgb <0,1,0>] } warp { repeat x*0.5 flip x } scale 0.6 } } }
sphere { <0,1.1,0>, 1 texture { pigment { checker rgb 0, rgb 1 scale 0.2 warp { black_hole <0,0,-1>, 0.8 strength 1.5 falloff 3 } } } }
sphere { <0,-1.1,0>, 1 texture { pigment { checker rgb <0,0,1>, rgb 1 scale <0.1,0.2,1> warp { cylindrical orientation y dist_exp 0.5 } } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { checker rgb <1,1,0>, rgb 0 scale 0.1 warp { spherical orientation z } } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { checker rgb <1,0,1>, rgb 1 scale 0.25 warp { toroidal orientation y major_radius 0.5 } warp { cubic } } } }

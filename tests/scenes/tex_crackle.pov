// prt-test: +W160 +H120
// tex_crackle: crackle with metric/offset/form/solid, cells
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { crackle scale 0.4 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { crackle metric 1 color_map { [0 rgb 0] [0.1 rgb <1,0,0>] [1 rgb 1] } scale 0.4 } } }
sphere { <0,1.1,0>, 1 texture { pigment { crackle form <1,0,0> offset 0.3 scale 0.4 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { crackle solid color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 0.4 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { cells color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } scale 0.3 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { crackle form <-1,1,0> metric 3 turbulence 0.2 scale 0.5 } } }

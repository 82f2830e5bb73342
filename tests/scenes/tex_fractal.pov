// prt-test: +W160 +H120
// tex_fractal: mandel, julia, magnet with exponent, interior/exterior
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { mandel 30 scale 0.7 translate x*0.3 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { mandel 20 exponent 3 color_map { [0 rgb 0] [1 rgb <1,1,0>] } scale 0.7 } } }
sphere { <0,1.1,0>, 1 texture { pigment { julia <0.353,0.288>, 40 color_map { [0 rgb 0] [0.3 rgb <0,0,1>] [1 rgb 1] } scale 0.6 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { julia <-0.7,0.2>, 30 interior 1, 1 exterior 2, 0.5 color_map { [0 rgb 0] [1 rgb <1,0.5,0>] } scale 0.6 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { magnet 1 mandel 20 color_map { [0 rgb 0] [1 rgb <0,1,0.5>] } scale 0.4 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { magnet 2 julia <0.1,0.2>, 20 color_map { [0 rgb 0] [1 rgb <1,0,1>] } scale 0.5 } } }

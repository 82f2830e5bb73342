// prt-test: +W160 +H120
// tex_colormap_forms: [v color], old [a b color c1 color c2], filter/transmit, declared maps, colour_map spelling
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare M = color_map { [0 rgb <1,0,0>] [0.5 rgb <1,1,0>] [1 rgb <0,0,1>] }
plane { z, 2 pigment { checker rgb 1, rgb 0.2 } }
sphere { <-2.2,1.1,0>, 1 texture { pigment { gradient x color_map { M } scale 0.7 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { gradient x colour_map { [0.0 0.3 color rgb <1,0,0> color rgb <0,1,0>] [0.3 1.0 color red 0 green 0 blue 1 color rgb 1] } scale 0.7 } } }
sphere { <0,1.1,0>, 1 texture { pigment { bozo color_map { [0 rgbf <1,0,0,0.8>] [1 rgbt <0,0,1,0.7>] } scale 0.3 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { gradient y color_map { [0.2 color rgb 0] [0.2 rgb <1,0,0>] [0.6 rgb <1,0,0>] [0.6 rgb 1] } } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { granite color_map { M } scale 0.8 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { leopard color_map { [0 color rgb 1 transmit 0.6] [1 color rgb <0,0.5,0> filter 0.5] } scale 0.1 } } }

// prt-test: +W160 +H120
// tex_pigment_map: pigment_map, average, pigment_pattern, object pattern, pigment identifiers with modifiers
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare P = pigment { bozo color_map { [0 rgb <1,0,0>] [1 rgb 1] } scale 0.3 }
sphere { <-2.2,1.1,0>, 1 texture { pigment { gradient y pigment_map { [0 P] [0.5 checker rgb 0, rgb 1 scale 0.3] [1 rgb <0,0,1>] } scale 2 translate -y } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { average pigment_map { [1 gradient x color_map { [0 rgb <1,0,0>] [1 rgb 0] }] [1 gradient y color_map { [0 rgb <0,1,0>] [1 rgb 0] }] [2 rgb <0,0,1>] } } } }
sphere { <0,1.1,0>, 1 texture { pigment { pigment_pattern { checker rgb 0, rgb 1 scale 0.4 } color_map { [0 rgb <1,0,1>] [1 rgb <0,1,0>] } } } }
sphere { <0,-1.1,0>, 1 texture { pigment { object { sphere { 0, 0.7 } rgb <1,0.5,0>, rgb <0,0,0.5> } translate <0,0,-0.4> } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { P scale 2 rotate z*30 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { marble pigment_map { [0 P] [1 granite] } turbulence 0.5 } } }

// prt-test: +W160 +H120
// tex_texture_map: texture_map, checker/hexagon texture lists, declared textures in maps, transforms
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare TA = texture { pigment { rgb <1,0,0> } finish { phong 0.9 } }
#declare TB = texture { pigment { bozo scale 0.2 } normal { bumps 0.5 scale 0.1 } }
sphere { <-2.2,1.1,0>, 1 texture { gradient x texture_map { [0 TA] [1 TB] } scale 2 translate -x } }
sphere { <-2.2,-1.1,0>, 1 texture { checker texture { TA } texture { pigment { rgb <0,0,1> } } scale 0.4 } }
sphere { <0,1.1,0>, 1 texture { hexagon texture { TA } texture { TB } texture { pigment { rgb <0,1,0> } finish { reflection 0.3 } } rotate x*90 scale 0.3 } }
sphere { <0,-1.1,0>, 1 texture { bozo texture_map { [0.3 pigment { rgb 1 } finish { phong 1 }] [0.6 TB] [0.6 TA] } scale 0.5 } }
sphere { <2.2,1.1,0>, 1 texture { marble texture_map { [0 pigment { rgbt <1,1,1,0.6> }] [1 TA] } scale 0.5 } }
sphere { <2.2,-1.1,0>, 1 texture { spotted texture_map { [0 TA] [0.5 TA] [0.5 pigment { rgb 0.3 } normal { dents 1 scale 0.2 }] } scale 0.3 rotate y*30 } }

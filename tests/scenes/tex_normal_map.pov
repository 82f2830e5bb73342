// prt-test: +W160 +H120
// tex_normal_map: normal_map, slope_map, checker normal list, facets, average, normal identifiers
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare N = normal { bumps 0.8 scale 0.15 }
sphere { <-2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { gradient x normal_map { [0 bumps 0.8 scale 0.1] [0.5 N] [1 dents 1 scale 0.2] } } finish { phong 0.6 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { gradient y 1 slope_map { [0 <0,1>] [0.5 <1,0>] [1 <0,-1>] } scale 0.4 } finish { phong 0.6 } } }
sphere { <0,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { checker normal { N } normal { wrinkles 0.8 scale 0.2 } scale 0.5 } finish { phong 0.6 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { facets size 0.2 } finish { phong 0.6 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { average normal_map { [1 bumps 0.8 scale 0.2] [1 ripples 0.6 scale 0.3] } } finish { phong 0.6 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { N scale 2 rotate z*30 } finish { phong 0.6 } } }

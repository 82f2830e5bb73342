// prt-test: +W160 +H120
// tex_slope_aoi: slope and aoi patterns (surface-normal dependent), pigment identifiers with modifiers
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { slope y color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } } finish { phong 0.6 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { slope { <0,1,0>, 0.3, 0.8 } color_map { [0 rgb 0] [1 rgb 1] } } finish { phong 0.6 } } }
sphere { <0,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { slope { <0,1,0> altitude <0,1,0>, -1, 1 } color_map { [0 rgb <1,1,0>] [1 rgb <0,0.5,0>] } } finish { phong 0.6 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { aoi color_map { [0 rgb 1] [1 rgb <0.5,0,0>] } } finish { phong 0.6 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { slope { point_at <0,5,-5> } color_map { [0 rgb 0] [1 rgb <0,1,1>] } } finish { phong 0.6 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } pigment { aoi color_map { [0 rgb 0] [0.5 rgb <1,0.5,0>] [1 rgb 1] } } normal { bumps 0.5 scale 0.2 } finish { phong 0.6 } } }

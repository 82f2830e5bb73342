// prt-test: +W160 +H120
// cam_normal_declared: a declared orthographic camera with a normal, used with a transform
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare C = camera { orthographic location <0,2,-6> look_at <0,0.5,0> normal { bumps 0.3 scale 0.05 } }
camera { C rotate y*10 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.2,0.3,0.5> }
plane { y, 0 pigment { checker rgb 1, rgb <0.1,0.3,0.1> } }
sphere { <0,1,0>, 1 pigment { gradient y color_map { [0 rgb <1,0,0>] [1 rgb <1,1,0>] } } finish { phong 0.5 } }

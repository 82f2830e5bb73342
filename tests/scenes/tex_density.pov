// prt-test: +W160 +H120
// tex_density: boxed, cylindrical, planar, spherical, gradient with a colour map
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { boxed color_map { [0 rgb 0] [1 rgb <1,0.5,0>] } scale 0.9 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { cylindrical color_map { [0 rgb 0] [1 rgb <0,1,1>] } scale 0.8 } } }
sphere { <0,1.1,0>, 1 texture { pigment { planar color_map { [0 rgb 0] [1 rgb <1,1,0>] } scale 0.5 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { spherical color_map { [0 rgb 0] [1 rgb 1] } scale 1.2 translate <0.3,0.3,-0.8> } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { gradient y color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 2 translate -y } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { onion color_map { [0 rgb 1] [1 rgb <0,0,0.5>] } scale 0.5 } } }

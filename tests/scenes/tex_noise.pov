// prt-test: +W160 +H120
// tex_noise: noise patterns with their default maps and colour maps (bozo, spotted, bumps, granite, dents, leopard)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { bozo scale 0.3 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { spotted color_map { [0 rgb <0,0,0.5>] [1 rgb <1,1,0>] } scale 0.2 } } }
sphere { <0,1.1,0>, 1 texture { pigment { bumps color_map { [0 rgb 0] [1 rgb <1,0.5,0>] } scale 0.25 noise_generator 1 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { granite scale 0.8 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { dents color_map { [0 rgb 0] [0.2 rgb <0,1,0>] [1 rgb 1] } scale 0.3 noise_generator 3 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { leopard color_map { [0 rgb 0] [1 rgb <1,0.8,0.5>] } scale 0.1 } } }

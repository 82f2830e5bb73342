// prt-test: +W160 +H120
// tex_normals_sampled: sampled normal patterns (granite, agate, crackle, gradient, marble, leopard) with bump_size, accuracy, turbulence
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { granite 0.4 scale 0.5 } finish { phong 0.6 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { agate bump_size 0.6 scale 0.5 } finish { phong 0.6 } } }
sphere { <0,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { crackle 0.8 scale 0.3 accuracy 0.01 } finish { phong 0.6 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { gradient x 0.7 scale 0.3 sine_wave } finish { phong 0.6 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { marble 0.6 turbulence 0.6 scale 0.5 } finish { phong 0.6 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { leopard 1 scale 0.1 } finish { phong 0.6 } } }

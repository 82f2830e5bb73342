// prt-test: +W160 +H120
// tex_gradient_waves: gradient/radial/spiral1/waves/ripples/quilted with frequency, phase and wave forms
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { gradient <1,1,0> color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } frequency 3 sine_wave } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { radial color_map { [0 rgb 1] [1 rgb <0,0.5,0>] } frequency 6 triangle_wave rotate x*90 } } }
sphere { <0,1.1,0>, 1 texture { pigment { spiral1 3 color_map { [0 rgb <1,1,0>] [1 rgb <0.5,0,0>] } rotate x*90 scallop_wave } } }
sphere { <0,-1.1,0>, 1 texture { pigment { waves color_map { [0 rgb 0] [1 rgb <0,1,1>] } frequency 2 phase 0.3 cubic_wave scale 0.5 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { ripples color_map { [0 rgb 0] [1 rgb <1,0.5,1>] } poly_wave 2 scale 0.6 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { quilted control0 0.2 control1 0.9 color_map { [0 rgb 0.1] [1 rgb <1,0.9,0.5>] } scale 0.4 ramp_wave } } }

// prt-test: +W160 +H120
// tex_normals: the dedicated normal patterns (bumps, dents, ripples, waves, wrinkles, quilted)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { bumps 0.6 scale 0.2 } finish { phong 0.6 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { dents 1.5 scale 0.3 } finish { phong 0.6 } } }
sphere { <0,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { ripples 0.8 frequency 3 scale 0.5 } finish { phong 0.6 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { waves 0.7 phase 0.2 scale 0.4 } finish { phong 0.6 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { wrinkles 0.9 scale 0.3 } finish { phong 0.6 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { rgb <0.9,0.7,0.5> } normal { quilted 0.8 control0 0.5 control1 0.5 scale 0.3 } finish { phong 0.6 } } }

// prt-test: +W160 +H120
// tex_wood_marble: turbulence patterns (wood, marble, agate, onion, wrinkles, spiral2) with octaves/omega/lambda
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { wood color_map { [0 rgb <0.6,0.3,0.1>] [1 rgb <1,0.8,0.5>] } turbulence 0.1 scale 0.2 rotate x*70 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { marble turbulence 0.8 octaves 4 omega 0.6 lambda 2.5 color_map { [0 rgb 1] [0.5 rgb <0.2,0.2,0.5>] [1 rgb 1] } scale 0.5 } } }
sphere { <0,1.1,0>, 1 texture { pigment { agate agate_turb 0.6 scale 0.5 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { onion color_map { [0 rgb <1,0,0>] [1 rgb 1] } scale 0.3 turbulence 0.3 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { wrinkles scale 0.4 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { spiral2 5 color_map { [0 rgb <1,0,1>] [1 rgb 0] } scale 0.6 } } }

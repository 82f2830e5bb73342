// prt-test: +W160 +H120
// cam_normal: camera { normal { ... } } perturbs the primary rays (POV-Ray's camera normal:
// the pattern at the image-plane point <x, y, 0>, x and y in [-0.5, 0.5])
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,2,-6> look_at <0,0.5,0> angle 50
         normal { ripples 0.4 frequency 3 scale 0.5 translate <0.1,0.05,0> } rotate y*20 translate x*0.5 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.2,0.3,0.5> }
plane { y, 0 pigment { checker rgb 1, rgb <0.1,0.3,0.1> } }
sphere { <0,1,0>, 1 pigment { gradient y color_map { [0 rgb <1,0,0>] [1 rgb <1,1,0>] } } finish { phong 0.5 } }
box { <-3,0,1>, <-1.5,2.5,2> pigment { rgb <0.2,0.4,1> } }

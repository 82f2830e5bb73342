// prt-test: +W160 +H120 -A
// tests: #version 3.1: focal_point is measured from the location given so far (here the default, the origin: focal distance 6, the front sphere sharp; #version 3.7 would measure from <0,0,-6>: 12), and the rotate moves the camera after it; prt measured 43.1 dB, 0.80 % off (against POV-Ray at 400 lens samples POV-Ray itself is at 46.0 dB, 0.58 % off, prt at 46.0 dB, 0.59 % off)
#version 3.1;
global_settings { assumed_gamma 1.0 }
camera { focal_point <0, 0, 6> location <0, 0, -6> look_at <0, 0, 0> angle 40
         aperture 0.5 blur_samples 19 rotate y*20 }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <0, 0, 0>, 1.2 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
sphere { <1.5, -0.5, 6>, 0.8 pigment { rgb <0.3, 0.8, 0.4> } }

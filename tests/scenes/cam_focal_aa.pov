// prt-test: +W160 +H120 +A0.3
// prt-test-tolerance: min-psnr 35 max-off 0.02 — lens and AA noise: prt measured 44.1 dB, 1.3 % off; against POV-Ray at 400 lens samples (variance 0, +A0.3) POV-Ray itself is at 45.8 dB, 0.58 % off and prt at 45.5 dB, 0.61 % off
// tests: focal blur with anti-aliasing: every AA sample traces its own lens rays (blur_samples 7: the 7-point hexagonal grid, one batch)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 0.8, 0> angle 45
         aperture 0.3 blur_samples 7 focal_point <0, 0.8, 0> }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <0, 0.8, 0>, 0.9 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
sphere { <1.8, 0.5, 4>, 0.5 pigment { rgb <0.3, 0.8, 0.4> } }
plane { y, 0 pigment { rgb 0.7 } }

// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 30 max-off 0.14 — lens noise (loose): prt measured 31.8 dB, 11.5 % off; against POV-Ray at 400 lens samples (variance 0) POV-Ray itself is at 34.3 dB, 7.3 % off and prt at 34.4 dB, 7.1 % off, so the two renders carry noise of the same size, drawn independently (POV-Ray against itself with +WT1 and +WT2 is identical: its jitter is a fixed table by pixel)
// tests: a row of checkered spheres at three depths, aperture 0.4, blur_samples 20 (the 19-point hexagonal grid plus one sample from the disc), confidence 0.95, variance 1/200
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> angle 50
         aperture 0.4 blur_samples 20 focal_point <0, 0.8, 0> confidence 0.95 variance 1/200 }
light_source { <3, 6, -5> color rgb 1 }
sphere { <-2, 0.8, -2>, 0.8 pigment { checker rgb <1, 0.2, 0.1>, rgb 1 scale 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { checker rgb <0.1, 0.8, 0.2>, rgb 1 scale 0.3 } }
sphere { <2, 0.8, 3>, 0.8 pigment { checker rgb <0.2, 0.3, 1>, rgb 1 scale 0.3 } }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 } }

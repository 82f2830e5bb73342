// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 29.5 max-off 0.16 — lens noise (loose): prt measured 30.9 dB, 12.3 % off; against POV-Ray at 400 lens samples (variance 0) POV-Ray itself is at 33.0 dB, 7.9 % off and prt at 32.9 dB, 8.2 % off (the same noise size, drawn independently)
// tests: blur_samples MIN, MAX (7, 60: the 37-point grid plus 23 disc samples, at least 7 rays), confidence 0.975, variance 1/255, a wide aperture and the focal point behind the middle sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 0.5, 0> angle 40
         aperture 0.8 blur_samples 7, 60 focal_point <0, 0.5, 2> confidence 0.975 variance 1/255 }
light_source { <-4, 8, -6> color rgb 1 }
#for (i, 0, 4)
  sphere { <-2 + i, 0.5, -2 + 2 * i>, 0.5 pigment { rgb <0.2 + 0.2 * i, 0.9 - 0.15 * i, 0.4> } finish { phong 0.5 } }
#end
plane { y, 0 pigment { checker rgb 0.8, rgb 0.2 } }

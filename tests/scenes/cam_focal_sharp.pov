// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 35 max-off 0.01 — the default on purpose: the sphere in focus and the flat colours around it hardly move under the lens (prt measured 44.9 dB, 0.61 % off; against POV-Ray at 400 lens samples POV-Ray itself is at 47.2 dB, 0.31 % off and prt at 46.8 dB, 0.35 % off)
// tests: focal blur in focus (focal_point on the front sphere, 37 samples: the 37-point hexagonal grid and its batches 7, 6, 6, 4, 4, 4, 4, 2), the far sphere blurred; prt jitters from its own per-sample stream, so only the blurred silhouette differs, by noise
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 0.8, 0> angle 45
         aperture 0.3 blur_samples 37 focal_point <0, 0.8, 0> }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <0, 0.8, 0>, 0.9 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
sphere { <1.8, 0.5, 4>, 0.5 pigment { rgb <0.3, 0.8, 0.4> } }
plane { y, 0 pigment { rgb 0.7 } }

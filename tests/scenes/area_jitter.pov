// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 35 max-off 0.01 — jitter noise, the default tolerance on purpose (loose next to the 50 dB of the other area_*.pov): prt measured 44.0 dB, 0.28 % off; POV-Ray against itself with 1 thread instead of 2 gives 43.7 dB, 0.32 % off, and against its render without jitter 44.5 dB
// tests: jitter on area lights (point and spotlight, shadow grid and area_illumination lightlets): prt jitters from its own per-pixel stream, not POV-Ray's random numbers, so penumbrae differ by noise
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <2, 6, -2> color rgb 0.8 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 jitter }
light_source { <-3, 5, -2> color rgb 0.4 spotlight point_at <0, 0, 0> radius 25 falloff 35
               area_light <2, 0, 0>, <0, 0, 2>, 4, 4 jitter area_illumination }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
box { <-1.8, 0, -1.8>, <-1.2, 1.5, -1.2> pigment { rgb <0.2, 0.8, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }

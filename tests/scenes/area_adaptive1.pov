// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (about 80 dB here), while a wrong adaptive level changes this image by only 33-38 dB and 0.02-6 % of its pixels
// tests: area_light 9x9 with adaptive 1: a sphere and a ring near the light hide grid points between the corners, so the forced subdivision levels and the corner colour test (> 0.1) decide what is seen
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -7> look_at <0, 0, 0> angle 55 }
light_source { <0, 6, 0> color rgb 1.2 area_light <8, 0, 0>, <0, 0, 8>, 9, 9 adaptive 1 }
sphere { <0, 4.9, 0>, 0.6 pigment { rgb <1, 0.3, 0.2> } }
torus { 1.8, 0.12 translate y*5.4 pigment { rgb <0.2, 0.3, 1> } }
sphere { <2.5, 1, 1>, 1 pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <-2, 0, -1>, <-2, 1.5, -1>, 0.1 pigment { rgb 1 } }
plane { y, 0 pigment { rgb 0.9 } finish { ambient 0 } }

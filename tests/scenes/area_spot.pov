// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (70-85 dB), while the features tested here (orient, rotated axes, identifiers, area_illumination) change the image by only 24-48 dB
// tests: area_light on a spotlight (cone attenuation from the centre, shadows from the grid) and on a parallel light declared as an identifier, used with an extra transform
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <2, 6, -2> color rgb 1.2 spotlight point_at <0, 0, 0> radius 20 falloff 30 tightness 2
               area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 }
#declare Sun = light_source { <-4, 6, -2> color rgb 0.3 parallel point_at <0, 0, 0> area_light <2, 0, 0>, <0, 0, 2>, 4, 4 }
light_source { Sun rotate y*20 }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { specular 0.4 } }
box { <-1.8, 0, -1.8>, <-1.2, 1.5, -1.2> pigment { rgb <0.2, 0.8, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }

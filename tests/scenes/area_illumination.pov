// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (70-85 dB), while the features tested here (orient, rotated axes, identifiers, area_illumination) change the image by only 24-48 dB
// tests: area_illumination (each grid point lights with its own direction and attenuation: a large near light, a faded spotlight with highlights) and area_illumination off
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <2, 3, -2> color rgb 0.8 area_light <6, 0, 0>, <0, 0, 6>, 5, 5 area_illumination }
light_source { <-2, 5, -2> color rgb 1.5 spotlight point_at <0, 0, 0> radius 15 falloff 25 tightness 5
               fade_distance 3 fade_power 2 area_light <6, 0, 0>, <0, 0, 6>, 4, 4 area_illumination on }
light_source { <0, 6, 4> color rgb 0.2 area_light <2, 0, 0>, <0, 0, 2>, 3, 3 area_illumination off }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } }
box { <-1.8, 0, -1.8>, <-1.2, 1.5, -1.2> pigment { rgb <0.2, 0.8, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }

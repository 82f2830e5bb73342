// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (70-85 dB), while the features tested here (orient, rotated axes, identifiers, area_illumination) change the image by only 24-48 dB
// tests: orient (the grid turned to face each point, square with axis 1's length) on a circular light whose axes lie in the light's own plane, and a rotated light (axes turn with it)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <3, 5, -1> color rgb 0.7 area_light <4, 0, 0>, <0, 1, 0>, 5, 5 orient circular }
light_source { <0, 6, 0> color rgb 0.4 area_light <4, 0, 0>, <0, 0, 0.5>, 7, 3 rotate y*50 translate <-2, 0, -1> }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } }
box { <-1.8, 0, -1.8>, <-1.2, 1.5, -1.2> pigment { rgb <0.2, 0.8, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }

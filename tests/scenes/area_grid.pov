// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (70-85 dB), while the features tested here (orient, rotated axes, identifiers, area_illumination) change the image by only 24-48 dB
// tests: area_light grids sampled at every point (no adaptive): 5x5 with a phong highlight from the centre, an uneven 6x3 grid and a 2x5 grid (one axis of two points) as coloured fill lights
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <2, 6, -2> color rgb 0.8 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <-3, 5, -1> color rgb <0.2, 0.3, 0.5> area_light <3, 0, 0>, <0, 0, 1.5>, 6, 3 }
light_source { <-4, 3, -4> color rgb <0.4, 0.3, 0.1> area_light <1, 0, 0>, <0, 2, 0>, 2, 5 }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
box { <-1.8, 0, -1.8>, <-1.2, 1.5, -1.2> pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <1.5, 0, -1.5>, <1.5, 2, -1.5>, 0.15 pigment { rgb 1 } }
plane { y, 0 pigment { rgb 0.9 } }

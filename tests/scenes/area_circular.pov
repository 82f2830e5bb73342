// prt-test: +W160 +H120 -A
// prt-test-tolerance: min-psnr 50 max-off 0.001 — stricter than the default: prt samples the grid as POV-Ray does (inf dB here), while a square grid instead of the circle changes this image by 43 dB
// tests: circular area_light (a 6x6 grid mapped onto circles): small blockers near the plane cast shadows that show the light's round outline
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> angle 50 }
light_source { <0, 5, 0> color rgb 1.3 area_light <6, 0, 0>, <0, 0, 6>, 6, 6 circular }
box { <-0.1, 1.5, -0.1>, <0.1, 1.7, 0.1> pigment { rgb <0.9, 0.3, 0.2> } }
box { <-2.1, 2.5, 0.9>, <-1.9, 2.7, 1.1> pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.5, 0.9> } }
plane { y, 0 pigment { rgb 0.9 } finish { ambient 0 } }

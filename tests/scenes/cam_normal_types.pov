// prt-test: +W160 +H120 -A
// tests: camera normal with ultra_wide_angle: the pattern is evaluated at the angular image coordinates
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { ultra_wide_angle location <0, 0.5, 0> angle 160 look_at <0, 0.5, 1> normal { bumps 0.4 scale 0.2 } }
light_source { <-6, 9, -4> color rgb 1 }
sphere { 0, 40 pigment { checker rgb <0.9, 0.35, 0.3> rgb <0.25, 0.35, 0.8> scale 4 } finish { ambient 1 diffuse 0 } }
plane { y, -1.5 pigment { checker rgb 0.85 rgb 0.45 } }
sphere { <0, 0, 6>, 1.5 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <5, 0.5, 1>, 1.2 pigment { rgb <0.9, 0.8, 0.2> } }
box { <-6, -1.5, -1>, <-4, 1.5, 1> pigment { rgb <0.8, 0.3, 0.8> } }
cylinder { <0, -1.5, -6>, <0, 3, -6>, 0.8 pigment { rgb <0.2, 0.8, 0.9> } }
sphere { <1, 5, 2>, 1 pigment { rgb <1, 0.5, 0.1> } }

// prt-test: +W160 +H120
// tests: finish ambient (scalar and coloured) against global ambient_light, emission (3.7), diffuse 0 with ambient only; one dim light
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <1, 0.9, 0.8> }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 0.5 }
plane { y, 0 pigment { rgb 0.7 } finish { ambient 0.05 } }
sphere { <-2.4, 0.7, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { ambient 0 } }
sphere { <-0.8, 0.7, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { ambient 0.4 } }
sphere { <0.8, 0.7, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { ambient rgb <0.1, 0.5, 0.9> diffuse 0.3 } }
sphere { <2.4, 0.7, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { emission 0.7 diffuse 0 ambient 0 } }
sphere { <0, 1.9, 1>, 0.5 pigment { rgb <0.3, 0.9, 0.3> } finish { emission rgb <0.2, 0.2, 0.8> ambient 0.1 } }

// prt-test: +W160 +H120
// tests: #version 3.7 without any global_settings — 3.7's default assumed_gamma (1.0, sRGB output), default max_trace_level 5 on a mirror pair, default ambient_light 1 and finish defaults
#version 3.7;
camera { location <0, 1.2, -4.5> look_at <0, 0.6, 0> }
light_source { <-2.5, 6, -3> color rgb 1 }
plane { y, 0 pigment { rgb <0.5, 0.45, 0.4> } }
plane { z, 2 pigment { rgb 0.1 } finish { reflection 0.9 } }
plane { -z, 5 pigment { rgb 0.1 } finish { reflection 0.9 } }
sphere { <-1, 0.6, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <0.9, 0.5, -0.5>, 0.5 pigment { rgb <0.25, 0.5, 0.75> } }
box { <-0.25, 0, -1.5>, <0.25, 0.5, -1.0> pigment { rgb 0.5 } }

// prt-test: +W160 +H120
// tests: two facing plane mirrors (nested reflections down to max_trace_level), a mirror sphere reflecting mirrors, reflection through glass
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0.8, 1.6, -1.8> look_at <-0.4, 1.0, 1> angle 70 }
light_source { <0, 5, 0> color rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.65, 0.5> } }
plane { z, 3 pigment { rgb 0.05 } finish { reflection 0.92 ambient 0 diffuse 0.05 } }
plane { -z, 3 pigment { rgb 0.05 } finish { reflection 0.92 ambient 0 diffuse 0.05 } }
sphere { <-0.6, 0.6, 0.6>, 0.6 pigment { rgb 0.1 } finish { reflection 0.9 } }
sphere { <0.8, 0.4, 1.2>, 0.4 pigment { rgb <0.9, 0.2, 0.2> } }
cylinder { <-1.8, 0, 0>, <-1.8, 2.5, 0>, 0.2 pigment { rgb <0.2, 0.5, 0.9> } }
sphere { <0.4, 1.4, 0.2>, 0.3 pigment { rgbf <1, 1, 0.6, 0.8> } interior { ior 1.4 } }

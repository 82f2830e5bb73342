// prt-test: +W160 +H120
// tests: max_trace_level 3 cutting off a hall of facing mirrors (rays past the limit return black), default adc_bailout
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 1.2, -2> look_at <0.6, 1, 3> }
light_source { <0, 4, 0> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.7, 0.5> } }
plane { z, 3 pigment { rgb 0.1 } finish { reflection 0.95 } }
plane { -z, 3 pigment { rgb 0.1 } finish { reflection 0.95 } }
plane { x, 2.5 pigment { rgb 0.1 } finish { reflection 0.3 } }
sphere { <0.8, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <-0.8, 0.5, 1.5>, 0.5 pigment { rgb <0.2, 0.6, 0.9> } finish { reflection 0.5 } }

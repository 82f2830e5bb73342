// prt-test: +W160 +H120
// tests: adc_bailout 0.3 stopping reflections whose weight falls below it (0.6, 0.36, then cut) between facing mirrors, with max_trace_level high enough not to matter
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 30 adc_bailout 0.3 }
camera { location <0, 1.2, -2> look_at <0.6, 1, 3> }
light_source { <0, 4, 0> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.7, 0.5> } }
plane { z, 3 pigment { rgb <0.2, 0.25, 0.4> } finish { reflection 0.6 } }
plane { -z, 3 pigment { rgb <0.2, 0.25, 0.4> } finish { reflection 0.6 } }
sphere { <0.8, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <-0.8, 0.5, 1.5>, 0.5 pigment { rgb <0.2, 0.6, 0.9> } finish { reflection 0.6 } }

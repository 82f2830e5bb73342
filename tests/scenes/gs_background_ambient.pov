// prt-test: +W160 +H120
// tests: background colour (seen directly, through transparency and in a reflection), global ambient_light colour scaling every ambient term
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.6, 1.5, 0.8> }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 0.7 }
background { color rgb <0.8, 0.5, 0.2> }
sphere { <-1.5, 0.8, 0>, 0.7 pigment { rgb <0.7, 0.7, 0.9> } finish { ambient 0.3 } }
sphere { <0.2, 0.8, 0>, 0.7 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <1.8, 0.8, 0>, 0.7 pigment { rgbt <0.5, 0.5, 1, 0.6> } }
disc { <0, 0, 0>, y, 3 pigment { rgb 0.8 } }

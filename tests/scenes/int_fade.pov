// prt-test: +W160 +H120
// tests: interior fade_distance and fade_power (absorption by thickness: thick vs thin part of a filtered glass), fade_power 1 vs 2, rgbt fade colour
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.5, -6> look_at <0, 0.9, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.8, 0.8, 0.8> }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.85> } }
box { <-5, 0, 2>, <5, 3, 2.1> pigment { rgb <0.95, 0.95, 0.9> } }
sphere { <-2.1, 1, 0>, 0.9 pigment { rgbf <0.9, 0.95, 1, 1> } interior { ior 1.2 fade_distance 0.8 fade_power 1 } }
sphere { <0, 1, 0>, 0.9 pigment { rgbf <1, 0.8, 0.5, 1> } interior { ior 1.2 fade_distance 1.0 fade_power 2 } }
box { <-0.3, 0, -0.5>, <0.3, 2, 0.5> rotate y*40 translate <2.1, 0, 0> pigment { rgbt <0.3, 1, 0.4, 0.9> } interior { ior 1.0 fade_distance 0.4 fade_power 1001 } }

// prt-test: +W160 +H120
// tests: reflection { fresnel on } with interior ior (angle-dependent strength), conserve_energy on transparent and opaque, metallic 0.5 in the reflection block
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 1.6, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.6, 0.7, 0.9> }
plane { y, 0 pigment { rgb <0.4, 0.4, 0.35> } finish { reflection { 0, 1 fresnel on } } interior { ior 1.5 } }
box { <-5, 0, 3>, <5, 1.2, 3.5> pigment { rgb <0.9, 0.3, 0.2> } }
box { <-5, 1.2, 3>, <5, 2.4, 3.5> pigment { rgb <0.2, 0.5, 0.9> } }
sphere { <-2.2, 0.7, 0>, 0.7 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection { 1 fresnel } conserve_energy } interior { ior 1.5 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgbt <0.9, 0.9, 1, 0.8> } finish { reflection { 0.5 } conserve_energy } interior { ior 1.3 } }
sphere { <2.2, 0.7, 0>, 0.7 pigment { rgb <0.8, 0.6, 0.2> } finish { diffuse 0.8 reflection { 0.2, 0.9 fresnel on metallic 0.5 } conserve_energy } interior { ior 2.5 } }

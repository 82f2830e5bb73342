// prt-test: +W160 +H120
// tests: torus — flat, upright, tilted, thick (minor close to major), shadows and highlight
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
torus { 0.8, 0.25 translate <-2, 0.25, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
torus { 0.7, 0.2 rotate <90, 0, 0> translate <0, 0.9, 0.3> pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.5 } }
torus { 0.6, 0.5 rotate <50, 0, 30> translate <2, 1, 0> pigment { rgb <0.3, 0.85, 0.3> } finish { phong 0.5 } }

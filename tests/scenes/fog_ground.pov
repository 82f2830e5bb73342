// prt-test: +W160 +H120 -A
// tests: ground fog (fog_type 2) with fog_offset and fog_alt: dense near the floor, thinning upward, over the background
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
fog { fog_type 2 distance 3 color rgb <0.9, 0.9, 0.95> fog_offset 0.5 fog_alt 0.8 }
cylinder { <-2, 0, 0>, <-2, 4, 0>, 0.5 pigment { rgb <1, 0.3, 0.1> } }
cylinder { <1.5, 0, 4>, <1.5, 5, 4>, 0.7 pigment { rgb <0.2, 0.9, 0.3> } }
sphere { <0, 3, 2>, 0.8 pigment { rgb <0.9, 0.8, 0.1> } }
plane { y, 0 pigment { rgb <0.5, 0.4, 0.3> } }

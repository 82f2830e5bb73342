// prt-test: +W160 +H120
// tests: shadowless light (lights but casts no shadows), fade_distance/fade_power 1 and 2 on point lights (falloff across the floor), light inside a box-free room
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.3, 0> }
light_source { <-2.5, 1.5, 0> color rgb 3 fade_distance 1 fade_power 2 }
light_source { <2.5, 1.5, 0> color rgb <2, 1.6, 1> fade_distance 1.5 fade_power 1 }
light_source { <0, 6, -6> color rgb <0.3, 0.3, 0.5> shadowless }
plane { y, 0 pigment { rgb 0.9 } finish { ambient 0 } }
sphere { <-1.3, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.9, 0.2> } finish { ambient 0 } }
sphere { <1.3, 0.5, 0>, 0.5 pigment { rgb <0.2, 0.7, 0.9> } finish { ambient 0 } }
sphere { <0, 0.5, -1.5>, 0.5 pigment { rgb <0.9, 0.3, 0.2> } finish { ambient 0 } }

// prt-test: +W160 +H120
// tests: point lights — three coloured lights (red, green, blue) giving coloured overlapping shadows, light intensity > 1, a light with colour keyword syntax
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-3, 5, -2> color rgb <1, 0, 0> }
light_source { <3, 5, -2> color rgb <0, 1, 0> }
light_source { <0, 5, 3> color red 0 green 0 blue 1.5 }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 1 } finish { ambient 0 } }
box { <-2.5, 0, -1.5>, <-2, 1.5, -1> pigment { rgb 1 } finish { ambient 0 } }

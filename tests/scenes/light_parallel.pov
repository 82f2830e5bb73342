// prt-test: +W160 +H120
// tests: parallel lights with point_at — parallel shadows of equal size regardless of distance, two coloured parallel lights from different sides (two shadow sets), weak point fill
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> }
light_source { <-3, 4, -2> color rgb 1 parallel point_at <0, 0, 0> }
light_source { <4, 6, 4> color rgb <0.5, 0.6, 1> parallel point_at <2, 0, 0> }
light_source { <0, 10, -10> color rgb 0.15 }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.05 } }
#for (I, 0, 3)
  cylinder { <-2 + I * 1.3, 0, 1 - I * 0.6>, <-2 + I * 1.3, 1.2, 1 - I * 0.6>, 0.2 pigment { rgb <0.9, 0.35, 0.2> } }
#end
sphere { <0, 2.5, 0>, 0.4 pigment { rgb <0.2, 0.6, 0.9> } }
sphere { <2, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.9, 0.2> } }

// prt-test: +W160 +H120
// tests: spotlight — radius, falloff, tightness (0 vs 50), point_at, coloured spots, a spot pointing sideways at a wall; no other light
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> }
plane { y, 0 pigment { rgb 0.9 } finish { ambient 0 } }
box { <-5, 0, 3>, <5, 4, 3.2> pigment { rgb 0.9 } finish { ambient 0 } }
light_source { <-2.5, 4, -1> color rgb <1, 0.9, 0.6> spotlight point_at <-2.5, 0, 0> radius 10 falloff 20 tightness 0 }
light_source { <0, 4, -1> color rgb <0.6, 0.8, 1> spotlight point_at <0, 0, 0.5> radius 5 falloff 25 tightness 50 }
light_source { <2.5, 4, -1> color rgb <1, 0.5, 0.5> spotlight point_at <2.5, 0, 0> radius 15 falloff 16 }
light_source { <0, 1, -3> color rgb <0.6, 1, 0.6> spotlight point_at <0, 2.2, 3> radius 6 falloff 12 tightness 10 }
sphere { <0, 0.5, 0.5>, 0.5 pigment { rgb <0.9, 0.9, 0.2> } finish { ambient 0 } }
cylinder { <-2.5, 0, 0>, <-2.5, 1, 0>, 0.3 pigment { rgb <0.9, 0.3, 0.2> } finish { ambient 0 } }

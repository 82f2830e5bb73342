// prt-test: +W160 +H120
// tests: clipped_by (open shell shows its inside), bounded_by (a proper bound and one that cuts), clipped_by { bounded_by }
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <2, 2, -6> color rgb 0.4 }
plane { y, 0 pigment { rgb 0.7 } }
sphere { 0, 0.9 clipped_by { plane { <0, 1, -1>, 0.2 } } translate <-2.2, 0.9, 0> pigment { rgb <0.9, 0.3, 0.2> } }
union {
  sphere { <-0.3, 0, 0>, 0.5 } sphere { <0.3, 0.3, 0>, 0.5 }
  bounded_by { box { <-0.85, -0.55, -0.55>, <0.85, 0.85, 0.55> } }
  translate <0, 0.6, 0.5> pigment { rgb <0.2, 0.6, 0.9> }
}
sphere { 0, 0.8 bounded_by { box { <-1, -1, -1>, <1, 0.3, 1> } } clipped_by { bounded_by }
  translate <2.1, 0.8, 0> pigment { rgb <0.3, 0.85, 0.3> } }
box { -0.4, 0.4 clipped_by { sphere { 0, 0.5 } } rotate y*30 translate <0.3, 0.4, -1.7> pigment { rgb <1, 0.85, 0.2> } }

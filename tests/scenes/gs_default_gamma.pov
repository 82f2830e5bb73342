// prt-test: +W160 +H120
// tests: POV defaults without #version and without assumed_gamma (legacy gamma handling and its warning), default ambient 0.1 and diffuse 0.6, default camera
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.5, 0.5, 0.5> } }
sphere { <-1, 0.7, 0>, 0.7 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <1, 0.7, 0.5>, 0.7 pigment { rgb <0.2, 0.4, 0.6> } }
box { <-0.3, 0, -1.2>, <0.3, 0.4, -0.8> pigment { rgb <0.9, 0.9, 0.9> } }

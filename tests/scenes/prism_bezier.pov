// prt-test: +W160 +H120 -A
// tests: prism bezier_spline: a rounded heart-like outline of four Bezier segments and a second outline (a hole) of two
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
prism { bezier_spline 0, 0.6, 24,
  <0,-1>, <0.6,-0.6>, <1.2,0>, <1,0.6>,   <1,0.6>, <0.8,1.2>, <0.2,1.1>, <0,0.6>,
  <0,0.6>, <-0.2,1.1>, <-0.8,1.2>, <-1,0.6>,   <-1,0.6>, <-1.2,0>, <-0.6,-0.6>, <0,-1>,
  <0,0>, <0.3,0>, <0.3,0.4>, <0,0.4>,   <0,0.4>, <-0.3,0.4>, <-0.3,0>, <0,0>
  scale 1.3 rotate y*-15 pigment { rgb <0.9, 0.2, 0.5> } finish { phong 0.5 } }

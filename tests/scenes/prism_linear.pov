// prt-test: +W160 +H120 -A
// tests: prism linear_spline, linear_sweep: a square with a square hole (two outlines), a triangle closed by prt with a warning, a float point, transformed
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
prism { linear_sweep linear_spline -0.2, 0.8, 10,
  <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>, <-0.4,-0.4>, <0.4,-0.4>, <0.4,0.4>, <-0.4,0.4>, <-0.4,-0.4>
  translate <-1.3, 0.2, 0> rotate y*25 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
prism { 0, 1.5, 3, <0,0>, <1,0>, 0.5 scale 0.9 translate <1.2, 0, -0.5> pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.5 } }

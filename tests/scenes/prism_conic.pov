// prt-test: +W160 +H120 -A
// tests: prism conic_sweep: a square frustum, a pentagon cone through the apex (height 0), a quadratic cone, turned over
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
prism { conic_sweep linear_spline 0.5, 1, 5, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>
  rotate x*180 translate <-1.8, 1, 0> pigment { rgb <0.95, 0.5, 0.2> } finish { phong 0.5 } }
prism { conic_sweep 0, 1, 6, <0,1>, <0.95,0.31>, <0.59,-0.81>, <-0.59,-0.81>, <-0.95,0.31>, <0,1>
  rotate x*180 translate <0, 1.2, 0> pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } }
prism { conic_sweep quadratic_spline -1, -0.3, 6, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>
  translate <1.8, 1.1, 0> pigment { rgb <0.3, 0.5, 0.95> } finish { phong 0.5 } }

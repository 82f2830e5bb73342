// prt-test: +W160 +H120 -A
// tests: prism open: no caps, so the inside shows through the top (linear and cubic), with a rotation
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
prism { 0, 1, 5, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1> open
  rotate y*30 translate <-1.3, 0, 0> pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.5 } }
prism { cubic_spline 0, 1.2, 8, <0,-1>, <-1,0>, <0,-1.3>, <1,0>, <0,0.6>, <-1,0>, <0,-1.3>, <1,0> open
  rotate x*-20 translate <1.4, 0.3, 0> pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.5 } }

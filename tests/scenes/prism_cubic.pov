// prt-test: +W160 +H120 -A
// tests: prism cubic_spline: a Catmull-Rom outline (leading and trailing control points), with and without sturm, under a tilt
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
prism { cubic_spline 0, 1, 8, <0,-1>, <-1,0>, <0,-1.3>, <1,0>, <0,0.6>, <-1,0>, <0,-1.3>, <1,0>
  translate <-1.4, 0, 0> pigment { rgb <0.2, 0.4, 0.95> } finish { phong 0.6 } }
prism { cubic_spline 0, 1, 8, <0,-1>, <-1,0>, <0,-1.3>, <1,0>, <0,0.6>, <-1,0>, <0,-1.3>, <1,0>
  sturm rotate <30, 40, 0> translate <1.4, 0.6, 0> pigment { rgb <0.95, 0.8, 0.2> } finish { phong 0.6 } }

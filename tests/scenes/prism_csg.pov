// prt-test: +W160 +H120 -A
// tests: prism in CSG: difference (a sphere minus a prism), intersection of two crossed prisms, merge with a box, inverse
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
difference {
  sphere { <0, 0.9, 0>, 0.9 }
  prism { -1, 1, 4, <0,0.3>, <0.6,-0.4>, <-0.6,-0.4>, <0,0.3> rotate x*-90 translate <0, 0.9, 0> }
  translate <-2, 0, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
intersection {
  prism { quadratic_spline -0.8, 0.8, 6, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1> scale 0.8 }
  prism { -0.8, 0.8, 5, <-0.6,-0.6>, <0.6,-0.6>, <0.6,0.6>, <-0.6,0.6>, <-0.6,-0.6> rotate z*90 }
  translate <0, 0.8, 0> pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } }
intersection {
  box { <-0.8, 0, -0.8>, <0.8, 1.4, 0.8> }
  prism { 0, 1, 4, <0,0.5>, <0.5,-0.4>, <-0.5,-0.4>, <0,0.5> inverse scale <1, 2, 1> }
  translate <2, 0, 0> pigment { rgb <0.3, 0.5, 0.95> } finish { phong 0.5 } }

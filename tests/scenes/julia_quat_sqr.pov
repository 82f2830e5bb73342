// prt-test: +W160 +H120 -A
// julia_fractal, quaternion sqr (the defaults: max_iteration 20, precision 20, slice <0,0,0,1>, 0), scaled and rotated, with a shadow on a plane
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0, 0> angle 45 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -1.3 pigment { color rgb 0.8 } }
julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  max_iteration 8
  pigment { color rgb <1, 0.75, 0.5> }
  finish { phong 0.6 phong_size 40 }
  scale 1.1 rotate <20, 30, 0>
}

// prt-test: +W160 +H120 -A
// julia_fractal, hypercomplex sqr and hypercomplex reciprocal side by side (hypercomplex: bounding radius 4, the gradient step estimate)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <5, -2, -8> color rgb 0.4 }
background { color rgb <0.25, 0.25, 0.3> }
julia_fractal {
  <-0.745, 0, 0.113, 0.05>
  hypercomplex
  max_iteration 9
  pigment { color rgb <0.9, 0.5, 0.6> }
  finish { phong 0.9 phong_size 20 }
  rotate <135, -30, 0> translate -1.3*x
}
julia_fractal {
  <0.2, 0.1, 0.59, -0.2>
  hypercomplex reciprocal
  max_iteration 6
  pigment { color rgb <0.6, 0.9, 0.5> }
  scale 0.8 rotate <83, 0, -70> translate 1.4*x
}

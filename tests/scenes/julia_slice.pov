// prt-test: +W160 +H120 -A
// julia_fractal cut by other 3-D slices of 4-D space: quaternion sqr with slice <0,0,1,1>, 0.1 (normalised) and hypercomplex cube with slice <0.3,0,0,1>, 0.2
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.2, 0.2, 0.25> }
julia_fractal {
  <0.33, 0.54, 0.52, 0.32>
  quaternion sqr
  max_iteration 7
  slice <0, 0, 1, 1>, 0.1
  pigment { color rgb <1, 0.6, 0.2> }
  translate -1.2*x
}
julia_fractal {
  <-0.745, 0, 0.113, 0.05>
  hypercomplex cube
  max_iteration 8
  slice <0.3, 0, 0, 1>, 0.2
  pigment { color rgb <0.4, 0.7, 1> }
  scale 0.7 rotate <135, -30, 0> translate 1.3*x
}

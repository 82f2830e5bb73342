// prt-test: +W160 +H120 -A
// julia_fractal in CSG: intersection with a box (every crossing is reported), difference with a sphere, and a glass julia_fractal (rays start inside)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.3, 0.35, 0.4> }
plane { y, -1.5 pigment { checker color rgb 0.9 color rgb 0.3 } }
intersection {
  julia_fractal { <-0.54, 0.57, 0.0, -0.37> max_iteration 8 cube pigment { color rgb <0.8, 0.5, 0.8> } }
  box { <-3, -3, -3>, <3, 3, 0.1> pigment { color rgb <1, 0.9, 0.5> } }
  rotate <0, 30, 110> translate -1.4*x
}
difference {
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> max_iteration 8 pigment { color rgb <0.5, 0.9, 0.6> } }
  sphere { <0, 0, -1>, 0.7 pigment { color rgb <1, 0.3, 0.3> } }
  rotate y*20 translate 1.3*x
}
julia_fractal {
  <0.02, -0.02, 0.8, 0> max_iteration 10
  pigment { color rgbf <0.8, 0.3, 0.2, 0.9> }
  interior { ior 1.5 }
  scale 0.7 translate <0, -0.6, -1.5>
}

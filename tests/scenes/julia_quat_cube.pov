// prt-test: +W160 +H120 -A
// julia_fractal, quaternion cube (cube before quaternion: the parameters may come in any order), precision 30, translated, reflective
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.3, 0.3, 0.35> }
plane { y, -1.3 pigment { checker color rgb 0.9 color rgb 0.4 } }
julia_fractal {
  <-0.03, 0.5, -0.2, -0.5>
  cube quaternion
  max_iteration 7
  precision 30
  pigment { color rgb <0.5, 0.8, 1> }
  finish { phong 0.8 reflection 0.2 }
  rotate y*40 translate <0.1, 0, 0>
}

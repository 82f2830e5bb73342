// prt-test: +W160 +H120 -A
// julia_fractal, hypercomplex functions (precision 10): sin (POV-Ray's plain iteration starts from z = y, its normals read the march's leftover orbit), exp and pwr(2, 0.3)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.2, 0.2, 0.25> }
julia_fractal {
  <0.5, 0.1, 0, 0> hypercomplex sin max_iteration 6 precision 10 slice <0.3, 0, 0, 1>, 0
  pigment { color rgb <0.4, 0.7, 1> } scale 0.6 translate <-2, 1, 0>
}
julia_fractal {
  <0.5, 0.1, 0.2, 0> hypercomplex exp max_iteration 6 precision 10
  pigment { color rgb <1, 0.7, 0.4> } scale 0.5 translate <2, 1, 0>
}
julia_fractal {
  <0.5, 0.1, 0.2, 0> hypercomplex pwr(2, 0.3) max_iteration 6 precision 10
  pigment { color rgb <0.6, 1, 0.5> } scale 0.4 translate <0, -1.3, 0>
}

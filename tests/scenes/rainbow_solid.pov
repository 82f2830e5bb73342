// prt-test: +W160 +H120 -A
// tests: no rainbow on a ray that ends inside a solid (not hollow) object, POV-Ray's hollow rule: the left half of the sky is seen from inside a clear solid, the right half from inside the same clear but hollow object
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 90 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.2, 0.3, 0.6> }
rainbow {
  angle 25 width 20 direction <0, 0, 1>
  color_map { [0 rgbf <1, 0, 0, 0.3>] [0.5 rgbf <0, 1, 0, 0.3>] [1 rgbf <0, 0, 1, 0.3>] }
}
intersection { plane { -z, -5 } plane { x, 0 } pigment { rgbt 1 } }
intersection { plane { -z, -5 } plane { -x, 0 } pigment { rgbt 1 } hollow }

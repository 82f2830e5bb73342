// prt-test: +W160 +H120 -A
// blob: a glass blob (refraction through the field surface, inside tests for the interior)
// over a checkered floor, and its shadow
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -7> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
blob {
  threshold 0.5
  sphere { <-0.8, 0, 0>, 1.3, 1 }
  sphere { <0.8, 0.2, 0>, 1.2, 1 }
  cylinder { <-1.5, -0.5, 0.5>, <1.5, -0.5, 0.5>, 0.6, 1 }
  pigment { color rgbf <0.9, 1, 0.9, 0.9> }
  finish { phong 0.9 reflection 0.1 }
  interior { ior 1.5 }
}
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.2 } }

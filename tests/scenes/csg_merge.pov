// prt-test: +W160 +H120
// tests: CSG merge vs union on transparent members — merge hides inner surfaces, union shows them; merge of opaque members
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.9, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.6, 0.5> } }
box { <-4, 0, 2>, <4, 3, 2.2> pigment { rgb <0.2, 0.3, 0.8> } }
#declare Glassy = texture { pigment { rgbf <1, 0.6, 0.5, 0.8> } finish { phong 0.6 } }
union {
  sphere { <-0.5, 1, 0>, 0.8 } sphere { <0.5, 1, 0>, 0.8 } sphere { <0, 1.6, 0>, 0.6 }
  texture { Glassy } translate x*-1.6
}
merge {
  sphere { <-0.5, 1, 0>, 0.8 } sphere { <0.5, 1, 0>, 0.8 } sphere { <0, 1.6, 0>, 0.6 }
  texture { Glassy } translate x*1.6
}
merge {
  box { <-0.3, 0, -0.3>, <0.3, 0.5, 0.3> } sphere { <0, 0.5, 0>, 0.35 }
  pigment { rgb <0.9, 0.9, 0.2> } translate <0, 0, -1.5>
}

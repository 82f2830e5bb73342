// prt-test: +W160 +H120 -A
// superellipsoid in CSG: difference (cavity lit inside), intersection with a sphere, inverse, merge, clipped_by a superellipsoid, a superellipsoid bounded_by (a true bound)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0, 0> angle 45 }
light_source { <-6, 14, -10> color rgb 1 }
light_source { <8, 5, -8> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -1.2 pigment { color rgb 0.75 } }
difference {
  superellipsoid { <0.25, 0.25> }
  sphere { <0, 0.6, -0.6>, 0.95 }
  pigment { color rgb <1, 0.4, 0.2> }
  rotate <0, 20, 0> translate <-3, 0, 1.2>
}
intersection {
  superellipsoid { <0.1, 1> rotate <90, 0, 0> }
  sphere { 0, 1.2 }
  pigment { color rgb <0.3, 0.9, 0.4> }
  rotate <-30, 30, 0> translate <0, 0, 1.2>
}
intersection {
  box { -1, 1 }
  superellipsoid { <2.2, 2.2> inverse }
  pigment { color rgb <0.4, 0.5, 1> }
  rotate <0, -35, 0> translate <3, 0, 1.2>
}
merge {
  superellipsoid { <0.3, 0.6> scale <1, 0.5, 0.5> }
  superellipsoid { <0.3, 0.6> scale <0.5, 1, 0.5> }
  pigment { color rgb <1, 1, 0.3> }
  translate <-2.4, 0, -2.2>
}
sphere { 0, 1.15 clipped_by { superellipsoid { <0.4, 0.4> } }
  pigment { color rgb <1, 0.5, 1> } rotate <-40, 20, 0> translate <0.4, 0, -2.2> }
cylinder { <0, -1, 0>, <0, 1, 0>, 1 bounded_by { superellipsoid { <1, 0.2> rotate <90, 0, 0> scale 1.2 } }
  pigment { color rgb <0.3, 1, 1> } rotate <-20, 0, 0> translate <2.8, 0, -2.2> }

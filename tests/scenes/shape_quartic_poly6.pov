// prt-test: +W160 +H120 -A
// poly of orders 5 and 6 from shapesq.inc (Glob_5, Twin_Glob), bounded and clipped
#version 3.7;
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0, 0, -6> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
object { Twin_Glob sturm
  bounded_by { sphere { 0, 1.5 } } clipped_by { sphere { 0, 1.5 } }
  pigment { color rgb <1, 0.6, 0.2> } rotate <0, 30, 20> translate <-1.1, 0.6, 0> }
object { Glob_5 sturm
  bounded_by { sphere { 0, 2 } } clipped_by { box { <-1.5, -1, -1>, <0.2, 1, 1> } }
  pigment { color rgb <0.3, 0.9, 0.4> } rotate <0, -30, 0> translate <1.2, -0.6, 0> }

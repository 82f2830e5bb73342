// prt-test: +W160 +H120 -A
// blob in CSG: difference with a box, intersection with a sphere, an inverse blob in an
// intersection (a blob-shaped hole), a union carrying the texture
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
#declare B = blob {
  threshold 0.5
  sphere { <-0.6, 0, 0>, 1.2, 1 }
  sphere { <0.6, 0, 0>, 1.2, 1 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.6, 1 }
}
difference {
  object { B }
  box { <-2, 0, -2>, <2, 2, 0> }
  pigment { color rgb <1, 0.4, 0.3> }
  translate -2.8*x
}
intersection {
  object { B }
  sphere { <0, 0, 0>, 1.1 }
  pigment { color rgb <0.3, 1, 0.4> }
}
intersection {
  box { <-1.4, -0.5, -1.4>, <1.4, 0.5, 1.4> }
  object { B inverse scale 0.8 }
  pigment { color rgb <0.4, 0.6, 1> }
  translate 2.8*x
}
union {
  object { B scale 0.4 translate <-0.5, 0, -3> }
  object { B scale 0.4 translate <0.7, 0, -3> }
  pigment { color rgb <1, 1, 0.3> }
  translate -1.2*y
}

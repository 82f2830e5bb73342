// prt-test: +W160 +H120 -A
// tests: fog on reflected and refracted rays: a mirror showing objects in front of it and the fogged background, a glass block in fog
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
fog { distance 6 color rgb <0.85, 0.8, 0.75> }
box { <-3, 0, 1>, <3, 3, 1.2> pigment { rgb 0.05 } finish { reflection 0.9 } rotate y * 20 }
box { <0.6, 0.2, -1.5>, <1.8, 1.4, -0.3> pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
sphere { <-1.5, 1, -2>, 0.7 pigment { rgb <1, 0.2, 0.1> } }
cylinder { <-3, 0, -4>, <-3, 4, -4>, 0.5 pigment { rgb <0.1, 0.9, 0.2> } }
cylinder { <3, 0, -9>, <3, 4, -9>, 0.5 pigment { rgb <1, 0.9, 0.2> } }
plane { y, 0 pigment { rgb 0.9 } }

// prt-test: +W160 +H120 -A
// tests: fog only on rays inside no solid object: a non-hollow and a hollow glass block, the camera inside a clear non-hollow ball without interior
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
fog { distance 3 color rgb <0.85, 0.8, 0.75> }
sphere { <0, 1.5, -6>, 1.5 pigment { rgbf <1, 1, 1, 1> } }
box { <-3, 0.1, -3>, <-0.2, 2.5, 1> pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.2 } }
box { <0.2, 0.1, -3>, <3, 2.5, 1> pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.2 } hollow }
sphere { <-1.6, 1, 1.8>, 0.7 pigment { rgb <1, 0.2, 0.1> } }
sphere { <1.6, 1, 1.8>, 0.7 pigment { rgb <1, 0.2, 0.1> } }
plane { y, 0 pigment { rgb 0.9 } }

// prt-test: +W160 +H120 -A
// tests: fake caustics (interior caustics) in the shadow of clear objects use the layer's perturbed normal (bumps, waves), as POV-Ray's ComputeShadowTexture does
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0, 0> angle 60 }
light_source { <2, 30, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } finish { ambient 0.1 diffuse 0.7 } }
box { <-4, 2, -2>, <-0.5, 2.2, 3>
  pigment { rgbf <0.8, 0.8, 1, 0.9> }
  normal { bumps 0.6 scale 0.4 }
  interior { ior 1.0 caustics 1.0 }
}
sphere { <2, 1.5, 0>, 1.2
  pigment { rgbf <1, 0.9, 0.8, 0.9> }
  normal { waves 0.5 frequency 3 }
  interior { ior 1.0 caustics 0.6 }
}

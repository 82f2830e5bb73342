// sig_flat.pov — the signature test scene: object k carries prt's signature colour k as a flat
// emissive colour, so POV-Ray's render of it is the signature prt computes from the geometry.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#macro Flat(R, G, B) pigment { srgb <R, G, B> / 255 } finish { emission 1 diffuse 0 ambient 0 } #end
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 50 }
plane { y, 0 Flat(230, 25, 75) }
sphere { <-2.2, 0.8, 0>, 0.8 Flat(60, 180, 75) }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate y * 30 Flat(255, 225, 25) }
cylinder { <2.2, 0, 0>, <2.2, 1.6, 0>, 0.5 Flat(0, 130, 200) }
difference {
  sphere { <0, 0.5, -2.5>, 0.5 }
  box { <-1, 0.5, -3.5>, <1, 2, -1.5> }
  Flat(245, 130, 48)
}
torus { 0.6, 0.15 rotate x * 90 translate <-1.2, 0.9, -2> Flat(145, 30, 180) }
cone { <1.3, 0, -2>, 0.5, <1.3, 1, -2>, 0 Flat(70, 240, 240) }
union {
  sphere { <0, 2.4, 1>, 0.4 }
  sphere { <0.6, 2.4, 1>, 0.3 }
  Flat(240, 50, 230)
}

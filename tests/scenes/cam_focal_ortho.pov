// prt-test: +W160 +H120 -A
// tests: POV-Ray 3.7 with an orthographic camera and aperture starts every lens ray at location + lens offset (the orthographic origin shift is dropped), so the whole image shows the point straight ahead; prt measured 69.9 dB, 0 % off
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -6> look_at <0, 0, 0>
         aperture 0.2 blur_samples 7 focal_point <0, 0, 0> }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <0, 0, 0>, 1 pigment { rgb <1, 0.5, 0.2> } }
sphere { <2, 1, 0>, 0.5 pigment { rgb <0.3, 0.8, 0.4> } }

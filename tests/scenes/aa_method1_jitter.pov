// prt-test: +W160 +H120 +A0.3
// prt-test-tolerance: max-off 0.02 — jitter: prt jitters deterministically but not with POV-Ray's offsets; POV-Ray with and without jitter differs in 2.9 % of these pixels, and no AA at all still fails (33.7 dB)
// tests: anti-aliasing at POV's default settings for +A0.3 (method 1, jitter on, depth 3); edges differ only within the jitter noise
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.9 } }
sphere { <-1.3, 0.7, 0>, 0.7 pigment { rgb <0.9, 0.2, 0.1> } }
box { <0.3, 0, -0.5>, <1.3, 1, 0.5> rotate y*30 pigment { rgb <0.1, 0.5, 0.9> } }
torus { 0.4, 0.08 rotate x*70 translate <2.2, 0.6, -0.5> pigment { rgb <1, 0.9, 0.2> } }

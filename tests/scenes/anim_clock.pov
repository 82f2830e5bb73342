// prt-test: +W160 +H120 -A +K0.35
// The clock reaches the scene as POV-Ray gives it (+K, single precision): positions, a
// rotation and a colour driven by clock, clock_on and clock_delta (0 for a single frame).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.4 } }
sphere { <-2 + 4 * clock, 0.6, 0>, 0.6 pigment { rgb <clock, 1 - clock, 0.5> } }
box { -0.5, 0.5 rotate y * 360 * clock translate <0, 0.5 + clock_on, 1.5> pigment { rgb <0.3, 0.5, 1> } }
sphere { <1.8, 0.3, -1>, 0.2 + clock_delta pigment { rgb 1 } }   // clock_delta is 0 for one frame

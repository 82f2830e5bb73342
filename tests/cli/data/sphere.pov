// sphere.pov — a trivial scene for the command-line tests (tests/cli/*.sh)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0, 0> }
light_source { <5, 5, -5> color rgb <1, 1, 1> }
background { color rgb <0.2, 0.3, 0.4> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
plane { y, -1 pigment { color rgb <0.8, 0.8, 0.8> } }

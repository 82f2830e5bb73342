// scene.pov — the REPL tests' base scene: a camera, a light, a floor and a ball (colors.inc).
#version 3.7;
#include "colors.inc"
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <5, 10, -5> White }
plane { y, 0 pigment { color Gray50 } }
sphere { <0, 1, 0>, 1 pigment { Red } finish { phong 0.5 } }

// prt-test: +W160 +H120
// tests: standard includes with foundation features only — colors.inc names, finish.inc, metals.inc/golds.inc textures, transforms.inc (Shear_Trans, Axis_Rotate_Trans), math.inc and consts.inc values
#version 3.7;
#include "colors.inc"
#include "consts.inc"
#include "math.inc"
#include "finish.inc"
#include "metals.inc"
#include "golds.inc"
#include "transforms.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color White }
light_source { <5, 4, -5> color Gray40 }
background { color SkyBlue }
plane { y, 0 pigment { color Tan } }
sphere { <-2.4, 0.6, 0>, 0.6 texture { T_Gold_3C } }
sphere { <-0.8, 0.6, 0>, 0.6 texture { T_Chrome_4D } }
box { -0.45, 0.45 transform { Shear_Trans(x, y + x * 0.4, z) } translate <0.8, 0.45, 0> pigment { color ForestGreen } finish { Shiny } }
cylinder { <0, -0.5, 0>, <0, 0.5, 0>, 0.3 transform { Axis_Rotate_Trans(<1, 1, 0>, 45) } translate <2.3, 0.7, 0> pigment { color Orange } finish { Dull } }
sphere { <0, 0.3, -1.6>, even(4) * 0.15 pigment { color Scarlet } finish { Glossy } }
sphere { <1.2, 0.3, -1.6>, 0.3 * sind(90) pigment { color NeonBlue } finish { Phong_Shiny } }

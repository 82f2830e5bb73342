// prt-test: +W160 +H120
// tests: colours written with component keywords alone (`blue 0.4`, `red 1 green 0.5`) in a colour map and a pigment, as advanced/whiltile.pov uses them
#version 3.7;
#include "colors.inc"
camera{location <0,0,-3> look_at 0}
light_source{<2,4,-3> rgb 1}
sphere{0,1 pigment{gradient x color_map{[0 blue 0.4][0.5 red 1 green 0.5][1 color Red]} scale 0.5}}
plane{y,-1 pigment{blue 0.7 green 0.2}}

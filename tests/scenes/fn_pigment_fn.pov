// prt-test: +W160 +H120
// fn_pigment_fn: pigment functions (function { pigment { ... } }) with .red/.x/.gray members, called at parse time and at render time
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Pig = function { pigment { gradient x color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 0.7 } }
#declare Hex = function { pigment { hexagon color rgb <1,0.2,0.2>, color rgb <0.2,1,0.2>, color rgb <0.2,0.2,1> scale 0.3 } }
#declare C = Pig(0.2, 0, 0);
sphere { <-2.2,1.1,0>, 1 pigment { function { Pig(x, y, z).red } color_map { [0 rgb 0] [1 rgb <1,0.5,0>] } } }
sphere { <0,1.1,0>, 1 pigment { function { Pig(x, y, z).green * 0.5 + Pig(x, y, z).z * 0.5 } color_map { [0 rgb 0] [1 rgb <0,1,1>] } } }
sphere { <2.2,1.1,0>, 1 pigment { function { Hex(x, y, z).gray } color_map { [0 rgb 0] [1 rgb 1] } } }
sphere { <-2.2,-1.1,0>, 1 pigment { color C } }
sphere { <0,-1.1,0>, 1 pigment { average pigment_map {
  [function { Hex(x, y, z).x } color_map { [0 rgb 0] [1 rgb <3,0,0>] }]
  [function { Hex(x, y, z).y } color_map { [0 rgb 0] [1 rgb <0,3,0>] }]
  [function { Hex(x, y, z).blue } color_map { [0 rgb 0] [1 rgb <0,0,3>] }] } } }
#declare HexP = pigment { hexagon color rgb <1,0.2,0.2>, color rgb <0.2,1,0.2>, color rgb <0.2,0.2,1> scale 0.3 }
#declare C2 = eval_pigment(HexP, <0.1, 0.2, 0>);
sphere { <2.2,-1.1,0>, 1 pigment { color C2 + Pig(0.8, 0, 0) * 0.5 } }

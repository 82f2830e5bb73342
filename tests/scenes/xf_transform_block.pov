// prt-test: +W160 +H120
// tests: transform {} blocks — declared transform applied, nested transform, transform { T inverse }, inverse inside a transform undoing a move
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#declare T = transform { scale <1, 2, 1> rotate z*20 translate <0, 0.1, 0> }
#declare Up = transform { translate <0, 1.5, 0> }
#declare Block = box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> }
object { Block transform T translate x*-2 pigment { rgb <0.9, 0.3, 0.2> } }
object { Block transform { T rotate y*45 } translate x*-0.7 pigment { rgb <0.2, 0.6, 0.9> } }
object { Block transform T transform { T inverse } translate x*0.6 pigment { rgb <0.3, 0.85, 0.3> } }
sphere { 0, 0.45 translate y*0.45 transform Up transform { Up inverse } translate x*1.9 pigment { rgb <1, 0.85, 0.2> } }
sphere { 0, 0.3 transform { Up scale 0.5 rotate x*-30 } translate <0, 0, -1.5> pigment { rgb <0.8, 0.4, 0.9> } }

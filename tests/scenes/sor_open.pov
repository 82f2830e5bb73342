// sor_open.pov — sor open: no discs, the inside seen through the mouth (interior_texture), and
// the same outline closed beside it.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
#declare S = sor { 6, <0.8,-0.2>, <0.8,0>, <0.5,0.6>, <0.9,1.2>, <0.7,1.8>, <0.75,2.1> open
  texture { pigment { rgb <0.2,0.8,0.4> } finish { phong 0.4 } }
  interior_texture { pigment { rgb <1,0.3,0.3> } } }
object { S rotate <-25,0,0> translate <-1.2,0.3,0> }
object { S rotate <25,0,0> translate <1.2,0.3,0> }

// sor_closed.pov — sor with its base and cap discs (the default): a vase seen from above so
// the cap disc shows, and one scaled and rotated.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
sor { 7, <0,0>, <0.7,0>, <0.9,0.5>, <0.4,1.0>, <0.5,1.4>, <0.7,1.8>, <0.6,2.2>
  pigment { rgb <0.9,0.6,0.3> } finish { phong 0.5 } translate <-1.3,0,0> }
sor { 5, <0.5,-0.5>, <0.6,0>, <0.3,0.7>, <0.8,1.2>, <0.7,1.5>
  sturm pigment { rgb <0.4,0.4,1> } rotate <0,0,-40> translate <1.3,0.5,0> }

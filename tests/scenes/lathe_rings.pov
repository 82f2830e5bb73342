// prt-test: +W160 +H120 -A
// lathe_rings.pov — a lathe of two nested ring profiles cut in half: rays through the middle
// cross it eight times, more than a shape reports at once, so CSG (and clipped_by) must ask
// it again.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.4, -3.6> look_at <0.3, 0.3, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -0.2 pigment { checker rgb 1 rgb 0.6 } }
intersection {
  lathe { 11, <0.4,0>, <0.6,0>, <0.6,1>, <0.4,1>, <0.4,0>, <1.2,0>, <1.4,0>, <1.4,1>, <1.2,1>,
    <1.2,0>, <0.4,0> }
  box { <-2,-1,0>, <2,2,2> }
  pigment { rgb <1,0.6,0.2> } finish { phong 0.4 } }
difference {
  box { <-0.5,0,-0.5>, <0.5,0.8,0.5> }
  sor { 6, <0,-0.1>, <0.3,0>, <0.1,0.3>, <0.35,0.5>, <0.1,0.7>, <0,0.9> }
  box { <-1,-1,-1>, <1,2,0> }
  pigment { rgb <0.4,0.7,1> } translate <1.9,0,-0.6> }
// the same rings clipped instead of intersected: the nearest hit after the clipped ones
lathe { 11, <0.4,0>, <0.6,0>, <0.6,1>, <0.4,1>, <0.4,0>, <1.2,0>, <1.4,0>, <1.4,1>, <1.2,1>,
    <1.2,0>, <0.4,0>
  clipped_by { box { <-2,-1,0>, <2,2,2> } }
  pigment { rgb <0.5,1,0.5> } scale 0.5 translate <-1.5,0,-0.8> }

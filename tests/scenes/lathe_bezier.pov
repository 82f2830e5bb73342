// lathe_bezier.pov — bezier_spline lathes: four points per segment, a closed two-segment
// outline (a bulb) and a single open segment.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
lathe { bezier_spline 8,
  <0,0>, <1.2,0>, <1.2,1.2>, <0.3,1.4>,
  <0.3,1.4>, <0.1,1.5>, <0.4,2.0>, <0,2.1>
  pigment { rgb <0.9,0.3,0.3> } finish { phong 0.4 } translate <-1.2,0,0> }
lathe { bezier_spline 4, <0.2,0>, <1.5,0.5>, <0.05,1.2>, <0.6,1.8>
  pigment { rgb <0.3,0.8,0.8> } translate <1.3,0,0> }

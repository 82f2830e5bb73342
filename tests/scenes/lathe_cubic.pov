// lathe_cubic.pov — cubic_spline lathes (Catmull-Rom: the first and last points only set the
// slopes), a closed smooth ring and a goblet.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
lathe { cubic_spline 8, <0.3,0.3>, <0.6,0>, <0.9,0.3>, <0.6,0.6>, <0.3,0.3>, <0.6,0>, <0.9,0.3>, <0.6,0.6>
  pigment { rgb <1,0.8,0.2> } finish { phong 0.7 } rotate <-30,0,0> translate <-1.4,0.8,0> }
lathe { cubic_spline 9, <0,-0.2>, <0,0>, <0.7,0.05>, <0.1,0.3>, <0.1,1.1>, <0.8,1.4>, <0.9,2.0>, <0.85,2.0>, <0.7,1.5>
  pigment { rgb <0.5,0.7,1> } finish { specular 0.4 } translate <1.2,0,0> }

// lathe_linear.pov — linear_spline lathes (the default type): a closed vase profile, an open
// ring profile and one turned about a tilted axis; point counts as POV-Ray reads them.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
lathe { 7, <0,0>, <1,0>, <1,0.3>, <0.5,0.8>, <0.8,1.6>, <0.6,1.8>, <0,1.8>
  pigment { rgb <1,0.45,0.2> } finish { phong 0.6 } translate <-1.6,0,0> }
lathe { linear_spline 5, <0.5,0>, <0.9,0>, <0.9,0.6>, <0.5,0.6>, <0.5,0>
  pigment { rgb <0.3,0.5,1> } rotate <0,0,25> translate <0.3,0.4,-0.5> }
lathe { linear_spline 4, <0,0>, <0.6,0.5>, <0.2,1.5>, <0,2>
  pigment { rgb <0.9,0.9,0.2> } scale <1,1.2,0.7> translate <1.8,0,0.5> }

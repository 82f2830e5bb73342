// lathe_glass.pov — glass with an interior: a refracting lathe (ior 1.5) and sor (ior 1.33, fade)
// over a checker, so the rays that enter and leave them must pair up.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
lathe { cubic_spline 7, <0,-0.1>, <0,0>, <0.8,0.2>, <0.5,0.9>, <0.7,1.6>, <0,1.9>, <0,2.0>
  pigment { rgbf <1,1,1,0.95> } finish { phong 0.8 reflection 0.05 }
  interior { ior 1.5 } translate <-1.1,0,0> }
sor { 6, <0,-0.1>, <0.6,0>, <0.7,0.4>, <0.3,1.0>, <0.6,1.6>, <0.5,1.9>
  pigment { rgbt <0.8,1,0.9,0.9> } interior { ior 1.33 fade_distance 1 fade_power 2 }
  translate <1.1,0,0> }

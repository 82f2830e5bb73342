// lathe_quadratic.pov — quadratic_spline lathes: the first point only sets the slope, sturm
// accepted, a scaled and rotated copy through object { }.
// prt-test: +W160 +H120 -A
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb 0.6 } }
#declare Q = lathe { quadratic_spline 6, <0,-0.5>, <0,0>, <0.9,0.3>, <0.4,1.0>, <0.7,1.7>, <0,2.0>
  sturm pigment { rgb <0.3,0.9,0.4> } finish { phong 0.5 } }
object { Q translate <-1.3,0,0> }
object { Q scale 0.7 rotate <0,0,-30> translate <1.2,0.6,0> pigment { rgb <1,0.5,0.8> } }

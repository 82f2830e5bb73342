// prt-test: +W160 +H120 -A
// tests: prism quadratic_spline: a rounded outline with a rounded hole (control point before each outline), upright and tilted
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
#declare P = prism { quadratic_spline 0, 0.8, 12,
  <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <-0.3,0>, <0,-0.5>, <0.5,0>, <0,0.3>, <-0.3,0>, <0,-0.5>
  pigment { rgb <0.3, 0.85, 0.3> } finish { phong 0.5 } }
object { P translate <-1.4, 0, 0> }
object { P rotate <-60, 0, 20> translate <1.4, 1, 0.3> }

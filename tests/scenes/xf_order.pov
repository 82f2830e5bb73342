// prt-test: +W160 +H120
// tests: transform order — translate-then-rotate vs rotate-then-translate, rotate about all three axes (x, y, z order), negative scale (mirror)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -5.2> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#declare Arrow = union {
  box { <0, -0.1, -0.1>, <1, 0.1, 0.1> }
  cone { <1, 0, 0>, 0.25, <1.5, 0, 0>, 0 }
  sphere { 0, 0.18 }
}
object { Arrow translate <1.5, 0.3, 0> rotate y*60 pigment { rgb <0.9, 0.3, 0.2> } }
object { Arrow rotate y*60 translate <1.5, 0.3, 0> pigment { rgb <0.2, 0.6, 0.9> } }
object { Arrow rotate <30, 45, 60> translate <-2, 1, 0> pigment { rgb <0.3, 0.85, 0.3> } }
object { Arrow scale <-1, 1, 1> translate <-0.5, 0.3, -1.8> pigment { rgb <1, 0.85, 0.2> } }
object { Arrow rotate z*90 scale 0.8 translate <2.6, 0, -1> pigment { rgb <0.8, 0.4, 0.9> } }

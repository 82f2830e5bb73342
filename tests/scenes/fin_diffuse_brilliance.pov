// prt-test: +W160 +H120
// tests: diffuse coefficient (0.2 .. 1) and brilliance (0.3, 1, 4, 10) — terminator shape and falloff, ambient 0
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.45, -5.6> look_at <0, 0.45, 0> }
light_source { <-6, 5, -3> color rgb 1.2 }
background { rgb <0.1, 0.1, 0.15> }
#declare Ball = sphere { 0, 0.7 pigment { rgb <0.9, 0.8, 0.3> } }
object { Ball translate <-2.4, 1.3, 0> finish { ambient 0 diffuse 0.2 } }
object { Ball translate <-0.8, 1.3, 0> finish { ambient 0 diffuse 0.5 } }
object { Ball translate < 0.8, 1.3, 0> finish { ambient 0 diffuse 0.8 } }
object { Ball translate < 2.4, 1.3, 0> finish { ambient 0 diffuse 1.0 } }
object { Ball translate <-2.4, -0.4, 0> finish { ambient 0 diffuse 0.8 brilliance 0.3 } }
object { Ball translate <-0.8, -0.4, 0> finish { ambient 0 diffuse 0.8 brilliance 1 } }
object { Ball translate < 0.8, -0.4, 0> finish { ambient 0 diffuse 0.8 brilliance 4 } }
object { Ball translate < 2.4, -0.4, 0> finish { ambient 0 diffuse 0.8 brilliance 10 } }

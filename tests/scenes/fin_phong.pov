// prt-test: +W160 +H120
// tests: phong highlights — phong amount 0.3/1, phong_size 5..200, two lights giving two highlights, highlight on a coloured light
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.45, -5.6> look_at <0, 0.45, 0> }
light_source { <-6, 6, -8> color rgb 1 }
light_source { <8, 2, -6> color rgb <0.3, 0.5, 1> }
background { rgb <0.05, 0.05, 0.1> }
#declare Ball = sphere { 0, 0.7 pigment { rgb <0.7, 0.15, 0.1> } }
object { Ball translate <-2.4, 1.3, 0> finish { phong 0.3 phong_size 5 } }
object { Ball translate <-0.8, 1.3, 0> finish { phong 0.3 phong_size 20 } }
object { Ball translate < 0.8, 1.3, 0> finish { phong 0.3 phong_size 60 } }
object { Ball translate < 2.4, 1.3, 0> finish { phong 0.3 phong_size 200 } }
object { Ball translate <-2.4, -0.4, 0> finish { phong 1 phong_size 5 } }
object { Ball translate <-0.8, -0.4, 0> finish { phong 1 phong_size 20 } }
object { Ball translate < 0.8, -0.4, 0> finish { phong 1 phong_size 60 } }
object { Ball translate < 2.4, -0.4, 0> finish { phong 1 } }

// prt-test: +W160 +H120
// tests: reflection — plain amount, coloured reflection, reflection { min max falloff }, exponent, metallic reflection; mirrored floor
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { rgb <0.3, 0.3, 0.3> } finish { reflection 0.3 } }
box { <-5, 0, 3>, <5, 0.8, 3.5> pigment { rgb <0.9, 0.3, 0.2> } }
box { <-5, 0.8, 3>, <5, 1.6, 3.5> pigment { rgb <0.9, 0.9, 0.2> } }
box { <-5, 1.6, 3>, <5, 2.4, 3.5> pigment { rgb <0.2, 0.8, 0.3> } }
#declare Ball = sphere { 0, 0.6 pigment { rgb <0.2, 0.2, 0.25> } }
object { Ball translate <-2.6, 0.6, 0> finish { reflection 0.9 } }
object { Ball translate <-1.3, 0.6, 0> finish { reflection rgb <0.9, 0.5, 0.2> } }
object { Ball translate <0, 0.6, 0> finish { reflection { 0.05, 0.9 falloff 2 } } }
object { Ball translate <1.3, 0.6, 0> finish { reflection { 0.6 exponent 0.4 } } }
object { Ball translate <2.6, 0.6, 0> pigment { rgb <1, 0.7, 0.2> } finish { reflection { 0.8 metallic } } }

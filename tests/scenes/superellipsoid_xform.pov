// prt-test: +W160 +H120 -A
// superellipsoid transformed: non-uniform scale, shear matrix, mirror scale, declared and copied with object { } and superellipsoid { ID }, one float for both exponents, a camera inside one
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0, 0> angle 45 }
light_source { <-6, 14, -10> color rgb 1 }
light_source { <8, 4, -6> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.4> }
superellipsoid { <0.2, 4> scale 30 pigment { color rgb <0.9, 0.85, 0.7> } finish { diffuse 0.6 ambient 0.3 } }
#declare R = superellipsoid { 0.4 pigment { color rgb <1, 0.4, 0.2> } finish { phong 0.5 } }
object { R scale <1.6, 0.6, 0.8> rotate <0, 30, 0> translate <-3, -0.3, 1.5> }
object { R pigment { color rgb <0.3, 0.9, 0.4> }
  matrix < 1, 0, 0,  0.6, 1, 0,  0, 0, 1,  0, 0, 0 > rotate <0, -20, 0> translate <0, 0, 1.5> }
superellipsoid { R scale <-1, 1, 1> rotate <0, 40, 0> translate <3, 0, 1.5> pigment { color rgb <0.4, 0.5, 1> } }
superellipsoid { <3, 0.6> scale <1.3, 0.8, 0.6> rotate <20, 60, 30> translate <-1.6, 0, -2> pigment { color rgb <1, 1, 0.3> } }
superellipsoid { <0.15, 1.8> rotate <90, 0, 0> scale <0.7, 1.1, 0.7> rotate <0, 0, -25> translate <1.8, 0, -2> pigment { color rgb <1, 0.5, 1> } }

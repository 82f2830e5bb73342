// prt-test: +W160 +H120 -A
// superellipsoid: rounded box, sphere, octahedron, star-like (e, n > 2), near-cylinder, flat pillow; shadows on a floor
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.2, 0> angle 48 }
light_source { <-8, 15, -12> color rgb 1 }
light_source { <10, 6, -6> color rgb 0.35 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { color rgb 0.8 } }
#declare F = finish { phong 0.6 phong_size 30 }
superellipsoid { <0.2, 0.2> pigment { color rgb <1, 0.3, 0.2> } finish { F } translate <-3.2, 0, 1.5> }
superellipsoid { <1, 1> pigment { color rgb <0.3, 1, 0.3> } finish { F } translate <0, 0, 1.5> }
superellipsoid { <2, 2> pigment { color rgb <0.3, 0.4, 1> } finish { F } rotate <-20, 30, 0> translate <3.2, 0, 1.5> }
superellipsoid { <2.5, 2.5> pigment { color rgb <1, 1, 0.3> } finish { F } rotate <-10, 20, 0> translate <-3.2, 0, -1.6> }
superellipsoid { <1, 0.1> pigment { color rgb <1, 0.4, 1> } finish { F } rotate <-90, 0, 0> rotate <0, 30, 0> translate <0, 0, -1.6> }
superellipsoid { <0.5, 3> pigment { color rgb <0.3, 1, 1> } finish { F } rotate <-70, 0, 20> translate <3.2, 0, -1.6> }

// prt-test: +W160 +H120 -A
// img_planar: map_type 0 image_map tiled on a plane and a box (no interpolation), scaled and rotated; pixel centres and the y flip
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,2,-5> look_at <0,0.5,0> angle 60 }
light_source { <-5,10,-10> rgb 1 }
plane { y, 0 pigment { image_map { png "../images/card.png" } rotate x*90 scale 1.5 } }
box { <-2.2,0.2,-0.5>, <-0.7,1.7,0.5> pigment { image_map { png "../images/card.png" map_type 0 } translate <-2.2,0.2,0> scale 1.5 } finish { ambient 0.3 } }
box { <0.5,0.2,-0.5>, <2,1.7,0.5> pigment { image_map { tga "../images/card.tga" } scale 0.5 rotate z*20 } finish { ambient 0.3 } }

// prt-test: +W160 +H120 -A
// img_cylindrical: map_type 2 (cylindrical) image maps on cylinders, tiled and `once`
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1,-6> look_at <0,0.5,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
background { rgb <0.2,0.2,0.5> }
cylinder { <-1.2,-0.5,0>, <-1.2,1.8,0>, 0.9 pigment { image_map { png "../images/card.png" map_type 2 } translate <0,-0.5,0> scale <1,2,1> translate <-1.2,0,0> } finish { ambient 0.4 } }
cylinder { <1.2,-0.5,0>, <1.2,1.8,0>, 0.9 pigment { image_map { png "../images/card.png" map_type 2 once interpolate 2 } rotate y*90 translate <1.2,0,0> } finish { ambient 0.4 } }

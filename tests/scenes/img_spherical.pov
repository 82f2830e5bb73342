// prt-test: +W160 +H120 -A
// img_spherical: map_type 1 (spherical) image maps on spheres, plain and bilinear, rotated
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-6> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
sphere { <-1.2,0,0>, 1 pigment { image_map { png "../images/card.png" map_type 1 } } finish { ambient 0.4 } }
sphere { <1.2,0,0>, 1 pigment { image_map { png "../images/card.png" map_type 1 interpolate 2 } rotate y*60 rotate x*30 } finish { ambient 0.4 } translate <1.2,0,0> translate <-1.2,0,0> }

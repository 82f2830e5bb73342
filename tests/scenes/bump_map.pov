// prt-test: +W160 +H120 -A
// bump_map: image bump maps with bump_size, use_color on a colour image, use_index on a palette image, interpolate 2, on a plane and a sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,3,-5> look_at <0,0,0> angle 55 }
light_source { <-5,10,-3> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } normal { bump_map { png "../images/bumps.png" bump_size 3 } rotate x*90 scale 2 translate <-2.5,0,-1> } }
box { <0.3,0,-1.5>, <2.3,0.3,0.5> pigment { rgb <0.8,0.7,0.5> } normal { bump_map { png "../images/bumps_rgb.png" interpolate 2 bump_size 2 use_color } rotate x*90 scale 2 translate <0.3,0,-1.5> } }
sphere { <-1.2,0.8,1.5>, 0.8 pigment { rgb <0.5,0.8,0.5> } normal { bump_map { png "../images/pal.png" map_type 1 use_index bump_size 0.05 } } }
sphere { <1.3,0.8,1.5>, 0.8 pigment { rgb <0.6,0.6,0.9> } normal { bump_map { png "../images/ramp.png" map_type 1 interpolate 4 bump_size -1.5 } } }

// prt-test: +W160 +H120 -A
// uv_sphere: uv_mapping of an image_map and of a checker on spheres (object transforms do not move uv-mapped textures)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1,-6> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
sphere { 0, 1 texture { uv_mapping pigment { image_map { png "../images/card.png" interpolate 2 } } finish { ambient 0.4 } } rotate y*40 translate <-1.2,0,0> }
sphere { 0, 1 pigment { uv_mapping checker rgb <1,0.5,0>, rgb <0,0.3,0.8> scale <0.125,0.25,1> } scale <1,0.8,1> translate <1.2,0,0> }

// prt-test: +W160 +H120 -A
// uv_torus: uv_mapping on a torus (u around the major radius, v around the minor one), image map and gradient
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,3,-4> look_at <0,0,0> angle 55 }
light_source { <-5,10,-10> rgb 1 }
torus { 1, 0.4 texture { uv_mapping pigment { image_map { png "../images/card.png" } } finish { ambient 0.4 } } rotate y*20 translate <-1.2,0,0.5> }
torus { 0.8, 0.3 pigment { uv_mapping gradient x color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } } rotate x*30 translate <1.3,0,0> }

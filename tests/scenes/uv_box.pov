// prt-test: +W160 +H120 -A
// uv_box: POV-Ray's 4x3 cube net on boxes with uv_mapping, seen from outside, and a camera inside a uv-mapped skybox reflected by a mirror sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0.3,-2.5> look_at <0,0,0> angle 70 }
box { -10, 10 texture { uv_mapping pigment { image_map { png "../images/cubenet.png" } } finish { ambient 1 diffuse 0 } } hollow no_shadow }
light_source { <-5,8,-9> rgb 1 }
box { -0.5, 0.5 texture { uv_mapping pigment { image_map { png "../images/cubenet.png" } } finish { ambient 0.5 } } rotate <30,40,0> translate <-1.1,0,0> }
sphere { <1.1,0,0>, 0.7 pigment { rgb 1 } finish { reflection 1 ambient 0 diffuse 0 } }

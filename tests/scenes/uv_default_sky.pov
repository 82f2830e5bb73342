// prt-test: +W160 +H120 -A
// uv_default_sky: uv_mapping on shapes without uv (plane, cylinder: POV-Ray's default u, v = world x, y) and a spherical image map on a sky_sphere seen in a mirror
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,3,-6> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
plane { y, -1 pigment { uv_mapping checker rgb 1, rgb <1,0,0> scale 0.5 } translate x*0.25 }
cylinder { <-1.5,-1,0>, <-1.5,1,0>, 0.6 pigment { uv_mapping gradient x color_map { [0 rgb 0] [1 rgb <0,1,0>] } } }
sky_sphere { pigment { image_map { png "../images/card.png" map_type 1 interpolate 2 } } }
sphere { <1.2,0,0>, 1 pigment { rgb 1 } finish { reflection 1 ambient 0 diffuse 0 } }

// prt-test: +W160 +H120 -A
// sky_image_rotated: a bilinear spherical sky image turned inside the sky_sphere (pigment rotate) plus a sky_sphere rotate, seen around the horizon and in a mirror sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.2, -3> look_at <0.5, 0.3, 0> angle 90 }
sky_sphere { pigment { image_map { png "../cubemaps/sky.png" map_type 1 interpolate 2 } rotate y*40 } rotate x*10 }
sphere { <0, 0, 0>, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }

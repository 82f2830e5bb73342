// prt-test: +W160 +H120 -A
// sky_image: sky_sphere with a spherical image map (map_type 1), looking up towards the zenith past a mirror sphere that shows the lower half
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 1.5, 0> angle 80 }
sky_sphere { pigment { image_map { png "../cubemaps/sky.png" map_type 1 } } }
light_source { <-3, 5, -4> rgb 1 }
sphere { <0.9, 0, 0>, 0.8 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
sphere { <-1.1, -0.2, 0>, 0.5 pigment { rgb <0.8, 0.5, 0.3> } finish { ambient 0.2 diffuse 0.7 } }

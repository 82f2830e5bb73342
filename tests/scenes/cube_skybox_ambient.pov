// prt-test: +W160 +H120 -A
// cube_skybox_ambient: the skybox the pre-3.7 way (ambient 1 diffuse 0) with a bilinear cube net, a scaled and turned box, looking down at the Y faces' seams, a lit sphere that the box does not shadow, a mirror sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, 0> look_at <-0.6, -1, 0.9> angle 90 }
light_source { <3, 4, -2> rgb 1 }
box { <-1, -1, -1>, <1, 1, 1>
  texture { uv_mapping pigment { image_map { png "../cubemaps/cross.png" interpolate 2 } }
            finish { ambient 1 diffuse 0 } }
  scale 40 rotate y*25 hollow no_shadow }
sphere { <-1, -2.2, 1.6>, 0.6 pigment { rgb <0.9, 0.8, 0.6> } finish { ambient 0.1 diffuse 0.8 } }
sphere { <0.9, -2.0, 1.8>, 0.8 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }

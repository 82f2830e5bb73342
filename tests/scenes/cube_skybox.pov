// prt-test: +W160 +H120 -A
// cube_skybox: the standard POV-Ray skybox — a camera inside a uv-mapped box with a 4x3 cube net, emission 1, hollow no_shadow — seen across a corner (three faces) and in a mirror sphere (the faces behind the camera)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, 0> look_at <1, 0.7, 1.3> angle 100 }
box { -50, 50
  texture { uv_mapping pigment { image_map { png "../cubemaps/cross.png" } }
            finish { emission 1 ambient 0 diffuse 0 } }
  hollow no_shadow }
sphere { <2.2, 1.5, 2.9>, 1.2 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }

// prt-test: +W160 +H120 -A
// img_material_map: material_map picking textures by palette index (planar, once) and by red on an RGB image (spherical)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-6> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
background { rgb <0.1,0.1,0.2> }
plane { z, 0 texture { material_map { png "../images/matmap.png" once
      texture { pigment { rgb <1,0,0> } }
      texture { pigment { checker rgb 1, rgb 0 scale 0.1 } }
      texture { pigment { rgb <0,0,1> } finish { phong 1 } } }
    translate <-0.5,-0.5,0> scale <2.4,1.8,1> translate <-1.2,0,0> }
  clipped_by { box { <-2.6,-1.5,-1>, <0,1.5,1> } } }
sphere { <1.4,0,0>, 1.1 texture { material_map { png "../images/pal.png" map_type 1
      texture { pigment { rgb <1,0.8,0> } }
      texture { pigment { rgb <0,0.6,0> } }
      texture { pigment { rgb <0.2,0.2,1> } } } rotate y*30 translate <1.4,0,0> } }

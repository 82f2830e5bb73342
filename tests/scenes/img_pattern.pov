// prt-test: +W160 +H120 -A
// img_pattern: image_pattern as a pigment pattern with a colour map (grey, use_alpha, use_index), as a normal pattern and in a texture_map
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-6> look_at <0,0,0> angle 55 }
light_source { <-5,10,-10> rgb 1 }
#macro Q(X, Y) translate <-0.5,-0.5,0> scale <1.6,1.2,1> translate <X,Y,0> #end
#macro C(X, Y) clipped_by { box { <X-0.8,Y-0.6,-1>, <X+0.8,Y+0.6,1> } } #end
plane { z, 0 pigment { image_pattern { png "../images/ramp.png" } color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } Q(-1.9,1.3) } finish { ambient 0.6 } C(-1.9,1.3) }
plane { z, 0 pigment { image_pattern { png "../images/card_alpha.png" use_alpha interpolate 2 } color_map { [0 rgb <1,1,0>] [1 rgb <0,0.5,0>] } Q(0,1.3) } finish { ambient 0.6 } C(0,1.3) }
plane { z, 0 pigment { image_pattern { png "../images/pal.png" use_index once } color_map { [0 rgb 0] [0.02 rgb 1] } Q(1.9,1.3) } finish { ambient 0.6 } C(1.9,1.3) }
plane { z, 0 pigment { rgb 0.8 } normal { image_pattern { png "../images/bumps.png" interpolate 2 } 1.5 Q(-1.9,-1.3) } finish { ambient 0.3 } C(-1.9,-1.3) }
plane { z, 0 texture { image_pattern { png "../images/card.png" } texture_map { [0 pigment { rgb <1,0.5,0> }] [1 pigment { rgb <0,0.5,1> } finish { phong 1 }] } Q(0,-1.3) } C(0,-1.3) }
plane { z, 0 pigment { image_pattern { png "../images/card.png" gamma 2.2 } frequency 2 color_map { [0 rgb 0] [1 rgb <1,0.8,0.6>] } Q(1.9,-1.3) } finish { ambient 0.6 } C(1.9,-1.3) }

// prt-test: +W160 +H120 -A
// img_once_interp: `once` image maps with interpolate 2 (bilinear), 3 (bicubic), 4 (normalized distance) and none, over a background
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at <0,0,0> right x*4.4 up y*3.3 }
background { rgb <0.1,0.3,0.1> }
#macro P(I, X, Y)
  plane { z, 0 pigment { image_map { png "../images/card.png" once #if (I > 0) interpolate I #end } translate <-0.5,-0.5,0> scale 1.6 translate <X,Y,0> }
          finish { ambient 1 diffuse 0 } clipped_by { box { <X-1,Y-0.8,-1>, <X+1,Y+0.8,1> } } }
#end
P(0, -1.1, 0.85)
P(2, 1.1, 0.85)
P(3, -1.1, -0.85)
P(4, 1.1, -0.85)

// prt-test: +W160 +H120 -A
// img_filter_transmit: palette filter/transmit per index, filter all / transmit all on palette and RGB images, an alpha PNG and a palette with tRNS, over a checkered wall
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-6> look_at <0,0,0> angle 55 }
light_source { <-5,10,-10> rgb 1 }
plane { z, 2 pigment { checker rgb <1,0.3,0.3>, rgb <0.3,0.3,1> scale 0.4 } finish { ambient 0.6 } }
#macro Q(X, Y) translate <-0.5,-0.5,0> scale <1.6,1.2,1> translate <X,Y,0> #end
#macro C(X, Y) clipped_by { box { <X-0.8,Y-0.6,-1>, <X+0.8,Y+0.6,1> } } #end
plane { z, 0 pigment { image_map { png "../images/pal.png" once filter 0, 0.8 transmit 3, 0.6 filter 4, 0.5 } Q(-1.9, 1.3) } finish { ambient 0.8 } C(-1.9, 1.3) }
plane { z, 0 pigment { image_map { png "../images/pal.png" once transmit all 0.5 } Q(0, 1.3) } finish { ambient 0.8 } C(0, 1.3) }
plane { z, 0 pigment { image_map { png "../images/card.png" once filter all 0.7 } Q(1.9, 1.3) } finish { ambient 0.8 } C(1.9, 1.3) }
plane { z, 0 pigment { image_map { png "../images/card.png" once transmit all 0.4 interpolate 2 } Q(-1.9, -1.3) } finish { ambient 0.8 } C(-1.9, -1.3) }
plane { z, 0 pigment { image_map { png "../images/card_alpha.png" once } Q(0, -1.3) } finish { ambient 0.8 } C(0, -1.3) }
plane { z, 0 pigment { image_map { png "../images/pal_trns.png" once filter all 0.3 } Q(1.9, -1.3) } finish { ambient 0.8 } C(1.9, -1.3) }

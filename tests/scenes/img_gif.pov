// prt-test: +W160 +H120 -A
// img_gif: a GIF palette image (filter/transmit per index) over a checkered wall, and spherical on a sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-6> look_at <0,0,0> angle 55 }
light_source { <-5,10,-10> rgb 1 }
plane { z, 2 pigment { checker rgb <1,0.3,0.3>, rgb <0.3,0.3,1> scale 0.4 } finish { ambient 0.6 } }
plane { z, 0 pigment { image_map { gif "../images/pal.gif" once filter 1, 0.6 transmit 4, 0.8 interpolate 2 }
        translate <-0.5,-0.5,0> scale <2.4,1.8,1> translate <-1.4,0,0> } finish { ambient 0.8 }
        clipped_by { box { <-2.6,-0.9,-1>, <-0.2,0.9,1> } } }
sphere { <1.4,0,0>, 1.1 pigment { image_map { gif "../images/pal.gif" map_type 1 } rotate y*20 } finish { ambient 0.4 } }

// prt-test: +W160 +H120 -A
// img_formats_gamma: POV-Ray 3.7's decoding per file: PNG without chunks (sRGB), sRGB and gAMA chunks, 16-bit, grey (8-bit table), PPM/PGM (not decoded), TGA, alpha TGA, `gamma` overrides, type from the extension
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at <0,0,0> right x*4 up y*3 }
background { rgb 0.5 }
#macro Q(X, Y) translate <-0.5,-0.5,0> scale <1,0.75,1> translate <X,Y,0> #end
#macro C(X, Y) clipped_by { box { <X-0.5,Y-0.375,-1>, <X+0.5,Y+0.375,1> } } #end
plane { z, 0 pigment { image_map { png "../images/card.png" once } Q(-1.5, 1.125) } finish { ambient 1 diffuse 0 } C(-1.5, 1.125) }
plane { z, 0 pigment { image_map { png "../images/card_srgb.png" once } Q(-0.5, 1.125) } finish { ambient 1 diffuse 0 } C(-0.5, 1.125) }
plane { z, 0 pigment { image_map { png "../images/card_gama.png" once } Q(0.5, 1.125) } finish { ambient 1 diffuse 0 } C(0.5, 1.125) }
plane { z, 0 pigment { image_map { png "../images/card16.png" once } Q(1.5, 1.125) } finish { ambient 1 diffuse 0 } C(1.5, 1.125) }
plane { z, 0 pigment { image_map { png "../images/ramp.png" once } Q(-1.5, 0.375) } finish { ambient 1 diffuse 0 } C(-1.5, 0.375) }
plane { z, 0 pigment { image_map { ppm "../images/card.ppm" once } Q(-0.5, 0.375) } finish { ambient 1 diffuse 0 } C(-0.5, 0.375) }
plane { z, 0 pigment { image_map { pgm "../images/ramp.pgm" once } Q(0.5, 0.375) } finish { ambient 1 diffuse 0 } C(0.5, 0.375) }
plane { z, 0 pigment { image_map { tga "../images/card.tga" once } Q(1.5, 0.375) } finish { ambient 1 diffuse 0 } C(1.5, 0.375) }
plane { z, 0 pigment { image_map { tga "../images/card_alpha.tga" once } Q(-1.5, -0.375) } finish { ambient 1 diffuse 0 } C(-1.5, -0.375) }
plane { z, 0 pigment { image_map { png "../images/card.png" gamma 1.0 once } Q(-0.5, -0.375) } finish { ambient 1 diffuse 0 } C(-0.5, -0.375) }
plane { z, 0 pigment { image_map { png "../images/card.png" gamma 2.2 once } Q(0.5, -0.375) } finish { ambient 1 diffuse 0 } C(0.5, -0.375) }
plane { z, 0 pigment { image_map { ppm "../images/card.ppm" gamma srgb once } Q(1.5, -0.375) } finish { ambient 1 diffuse 0 } C(1.5, -0.375) }
plane { z, 0 pigment { image_map { "../images/card.png" once } Q(-1.5, -1.125) } finish { ambient 1 diffuse 0 } C(-1.5, -1.125) }
plane { z, 0 pigment { image_map { png "../images/pal.png" gamma 1.8 once } Q(-0.5, -1.125) } finish { ambient 1 diffuse 0 } C(-0.5, -1.125) }
plane { z, 0 pigment { image_map { png "../images/ramp.png" gamma 1.0 once } Q(0.5, -1.125) } finish { ambient 1 diffuse 0 } C(0.5, -1.125) }
plane { z, 0 pigment { image_map { png "../images/card16.png" gamma 1.5 once } Q(1.5, -1.125) } finish { ambient 1 diffuse 0 } C(1.5, -1.125) }

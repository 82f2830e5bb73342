// prt-test: +W160 +H120 -A
// cube_six_faces: an environment cube of six separately image-mapped planes (one image per face, each scaled onto its face), the camera inside, and a mirror sphere showing the faces behind it
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, 0> look_at <-1, 0.5, 1.4> angle 100 }
#declare S = 30;
#macro Face(File, Rot)
  plane { -z, -S
    texture { pigment { image_map { png File } translate <-0.5, -0.5, 0> scale 2 * S }
              finish { emission 1 ambient 0 diffuse 0 } }
    rotate Rot hollow no_shadow }
#end
Face("../cubemaps/face_zmax.png", <0, 0, 0>)
Face("../cubemaps/face_xmax.png", <0, 90, 0>)
Face("../cubemaps/face_zmin.png", <0, 180, 0>)
Face("../cubemaps/face_xmin.png", <0, -90, 0>)
Face("../cubemaps/face_ymax.png", <-90, 0, 0>)
Face("../cubemaps/face_ymin.png", <90, 0, 0>)
sphere { <-1.6, 0.8, 2.4>, 1.0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }

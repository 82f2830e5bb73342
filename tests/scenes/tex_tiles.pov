// prt-test: +W160 +H120 -A
// texture { tiles { ... tile2 ... } }: a checker of two textures (pigment, normal, finish each), patterned tiles, layered tiles, transforms after tiles, a declared tiles texture on a sphere
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0, 0> angle 45 }
light_source { <-6, 14, -10> color rgb 1 }
light_source { <8, 5, -8> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.4> }
#declare Gloss = texture { pigment { color rgb <0.9, 0.85, 0.8> } finish { phong 0.9 phong_size 60 reflection 0.2 } }
plane { y, -1
  texture {
    tiles {
      texture { pigment { gradient x color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <0.6, 0.8, 1>] } scale 0.5 } }
      tile2
      texture { Gloss }
      texture { pigment { color rgbt <1, 0.2, 0.1, 0.7> } }
    }
    scale 1.5 rotate <0, 30, 0> translate <0.4, 0, 0>
  }
}
#declare T = texture { tiles { texture { pigment { color rgb <1, 0.8, 0.2> } normal { bumps 0.6 scale 0.1 } }
                               tile2 texture { pigment { color rgb <0.2, 0.6, 0.3> } finish { phong 0.8 } } } scale 0.4 }
sphere { <-1.8, 0.2, 0.5>, 1.2 texture { T } }
box { <-1, -1, -1>, <1, 1, 1> texture { T rotate <0, 0, 45> } rotate <0, -30, 0> translate <1.8, 0, 0.5> }

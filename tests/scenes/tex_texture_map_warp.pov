// prt-test: +W160 +H120
// tex_texture_map_warp: the textures of a texture_map or texture list see the map's point after
// its transforms and warps (POV-Ray's tpoint): turbulence, warp {}, transforms before the
// entries, a texture list, a nested map and normals in the entries
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare TA = texture { pigment { checker rgb 1, rgb 0 scale 0.3 } finish { ambient 0.6 } }
#declare TB = texture { pigment { gradient y color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } } finish { ambient 0.6 } }
box { <-1,-1,0>, <1,1,0.1> texture { gradient x turbulence 0.5 texture_map { [0.5 TA] [0.5 TB] } } translate <-2.3,1.15,0> }
box { <-1,-1,0>, <1,1,0.1> texture { gradient x scale 2 rotate z*20 texture_map { [0.5 TA] [0.5 TB] } } translate <0,1.15,0> }
box { <-1,-1,0>, <1,1,0.1> texture { bozo warp { repeat x*0.7 } warp { turbulence 0.3 octaves 2 }
      texture_map { [0.4 TA] [0.6 TB] } scale 0.8 } translate <2.3,1.15,0> }
box { <-1,-1,0>, <1,1,0.1> texture { checker texture { TA } texture { TB } turbulence 0.3 scale 0.5 } translate <-2.3,-1.15,0> }
box { <-1,-1,0>, <1,1,0.1> texture { gradient y texture_map {
        [0.5 gradient x turbulence 0.2 texture_map { [0.5 TA] [0.5 TB] }]
        [0.5 pigment { marble turbulence 0.4 } finish { ambient 0.6 }] } warp { turbulence 0.2 } } translate <0,-1.15,0> }
sphere { 0, 1 texture { gradient x warp { turbulence 0.4 } texture_map {
        [0.5 pigment { rgb <1,0.8,0.2> } normal { bumps 0.6 scale 0.1 } finish { phong 1 }]
        [0.5 pigment { wood scale 0.2 } normal { gradient y 0.5 scale 0.2 }] } } translate <2.3,-1.15,0> }

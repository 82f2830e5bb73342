// prt-test: +W160 +H120
// tex_texture_average: texture { average texture_map { ... } } — two, three and four textures,
// with and without weights, with different finishes and normals (each texture is shaded, then
// the results are averaged)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { average texture_map {
    [pigment { rgb <1,0,0> } finish { phong 1 }]
    [pigment { checker rgb 1, rgb <0,0,1> scale 0.3 } finish { ambient 0.4 }] } } }
sphere { <0,1.1,0>, 1 texture { average texture_map {
    [3 pigment { rgb <1,0.8,0> } finish { specular 0.8 roughness 0.01 }]
    [1 pigment { gradient y color_map { [0 rgb 0] [1 rgb <0,1,1>] } } normal { bumps 0.8 scale 0.2 }] } } }
sphere { <2.2,1.1,0>, 1 texture { average texture_map {
    [1 pigment { rgb <1,0,0> }]
    [2 pigment { rgb <0,1,0> } finish { diffuse 0.9 }]
    [1 pigment { rgb <0,0,1> } finish { ambient 0.5 }] } } }
sphere { <-1.1,-1.1,0>, 1 texture { average texture_map {
    [pigment { radial frequency 8 } rotate x*90]
    [pigment { radial frequency 8 } rotate x*90 rotate z*22.5]
    [pigment { bozo scale 0.3 }]
    [pigment { rgbt <1,1,1,0.8> }] } } }
sphere { <1.1,-1.1,0>, 1 texture { average texture_map {
    [pigment { wood scale 0.3 } finish { reflection 0.3 }]
    [pigment { marble turbulence 0.5 } normal { dents 1 scale 0.3 }] } rotate y*30 scale 1.2 } }
plane { y, -2.2 pigment { checker rgb 0.8, rgb 0.3 } }

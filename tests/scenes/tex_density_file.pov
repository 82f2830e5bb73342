// prt-test: +W320 +H240
// tex_density_file: density_file df3 with interpolate 0, 1 and 2 on 8-bit (spiral.df3, a
// standard include), 16-bit and 32-bit voxels (made by tests/mkdf3.py), as pigments and as a normal
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 45 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare M = color_map { [0 rgb <0,0,0.3>] [0.4 rgb <1,0,0>] [0.7 rgb <1,1,0>] [1 rgb 1] }
#macro Slab(File, Interp, Pos)
    box { <0.01,0.01,0.3>, <0.99,0.99,0.7>
        pigment { density_file df3 File interpolate Interp color_map { M } }
        finish { ambient 0.6 diffuse 0.4 }
        translate -0.5 scale <2.2,2.2,0.2> rotate <-20,25,0> translate Pos }
#end
Slab("spiral.df3", 0, <-2.6,1.3,0>)
Slab("spiral.df3", 1, <0,1.3,0>)
Slab("spiral.df3", 2, <2.6,1.3,0>)
Slab("tex_density16.df3", 0, <-2.6,-1.3,0>)
Slab("tex_density16.df3", 1, <0,-1.3,0>)
sphere { 0, 1
    pigment { density_file df3 "tex_density32.df3" interpolate 2 color_map { M }
              translate -0.5 scale 2 }
    finish { ambient 0.4 }
    translate <2.6,-1.3,0> }
plane { z, 1.5
    pigment { rgb 0.7 }
    normal { density_file df3 "spiral.df3", 2 interpolate 1 translate <-0.5,-0.5,0> scale <9,9,0.5> } }

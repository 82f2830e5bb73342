// prt-test: +W160 +H120
// tex_uv_mapping: uv_mapping in a pigment, a normal and a texture (pushed into its pigment,
// normal and texture_map), on a sphere and a box; object transforms do not move uv patterns
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1.5,-6> look_at <0,0,0> angle 50 }
light_source { <-3,5,-10> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { 0, 1 pigment { uv_mapping checker rgb <1,0,0> rgb <0,0,1> scale 0.125 rotate z*10 }
         finish { ambient 0.3 } rotate y*30 scale 1.2 translate <-2.2,0.6,0> }
box { -0.8, 0.8 texture { uv_mapping pigment { checker rgb <1,1,0> rgb <0,0.6,0> scale 0.1 }
                          normal { bumps 0.5 scale 0.05 } }
      rotate <20,30,0> translate <0,0.6,0> }
sphere { 0, 1 pigment { rgb 0.8 } normal { uv_mapping gradient x 0.6 frequency 8 }
         finish { phong 0.6 } translate <2.2,0.6,0> }
sphere { 0, 1 texture { uv_mapping gradient x texture_map {
             [0.3 pigment { rgb <1,0.5,0> } finish { phong 1 }]
             [0.7 pigment { checker rgb 1, rgb 0 scale 0.05 }] } }
         scale <1,0.7,1> translate <-1.1,-1.3,0> }
box { -0.7, 0.7 pigment { uv_mapping gradient y color_map { [0 rgb <0,1,1>] [1 rgb <1,0,1>] } }
      rotate <-30,40,0> translate <1.3,-1.3,0> }

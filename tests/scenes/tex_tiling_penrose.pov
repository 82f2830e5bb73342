// prt-test: +W480 +H160
// tex_tiling_penrose: tiling 25 (Penrose P1 pentagons), 26 and 27 (the other Penrose tilings) from above,
// around the five-fold centre and far from it
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,10,0> look_at <0,0,0> right x*12 up z*4 }
light_source { <0,30,0> rgb 1 }
#declare Map = color_map { [0 rgb <1,0.3,0.2>] [0.4 rgb <1,0.8,0.3>] [0.5 rgb <0.1,0.1,0.1>]
                           [0.6 rgb <0.2,0.5,1>] [1 rgb <0.8,1,0.8>] }
box { <-1.95,-0.1,-1.95>, <1.95,0,1.95> pigment { tiling 26 color_map { Map } scale 0.6 }
      finish { ambient 1 diffuse 0 } translate -4*x }
box { <-1.95,-0.1,-1.95>, <1.95,0,1.95> pigment { tiling 27 color_map { Map } scale 0.35 translate <-3,0,5> }
      finish { ambient 1 diffuse 0 } translate 0*x }
box { <-1.95,-0.1,-1.95>, <1.95,0,1.95> pigment { tiling 25 color_map { Map } scale 0.5 rotate y*10 }
      finish { ambient 1 diffuse 0 } translate 4*x }

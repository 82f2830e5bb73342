// prt-test: +W320 +H240
// tex_tiling: the 24 tiling patterns (POV-Ray 3.7's `tiling N`), seen from above, with a
// colour map that gives each tile type and its bevel its own colour
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,10,0> look_at <0,0,0> right x*12 up z*9 }
light_source { <0,30,0> rgb 1 }
#declare Map = color_map {
    [0.00 rgb <1,0.2,0.2>] [0.12 rgb <1,0.6,0.2>] [0.17 rgb <0.2,0.1,0.1>]
    [0.20 rgb <0.2,1,0.2>] [0.32 rgb <0.2,0.6,1>] [0.37 rgb <0.1,0.2,0.1>]
    [0.40 rgb <0.2,0.2,1>] [0.52 rgb <1,1,0.2>] [0.57 rgb <0.1,0.1,0.2>]
    [0.60 rgb <1,0.2,1>] [0.72 rgb <0.2,1,1>] [0.77 rgb <0.2,0.1,0.2>]
    [0.80 rgb <1,1,1>] [0.92 rgb <0.5,0.5,0.5>] [1.00 rgb <0,0,0>]
}
#declare N = 1;
#while (N <= 24)
    #declare X = mod(N - 1, 6);
    #declare Z = div(N - 1, 6);
    box { <-0.95,-0.1,-0.95>, <0.95,0,0.95>
        pigment { tiling N color_map { Map } scale 0.28 translate <0.13,0,0.07> }
        finish { ambient 1 diffuse 0 }
        translate <X*2 - 5, 0, 3 - Z*2> }
    #declare N = N + 1;
#end

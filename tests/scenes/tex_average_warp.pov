// prt-test: +W160 +H120
// tex_average_warp: warps on an average pigment move the point its pigments are evaluated at
// (POV-Ray's Warp_EPoint before Do_Average_Pigments); transforms as usual
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare A = pigment { average pigment_map {
    [1 gradient x color_map { [0 rgb <1,0,0>] [1 rgb <1,1,0>] }]
    [2 checker rgb <0,0,1>, rgb 1 scale 0.25] } }
box { <-1.6,-1.6,0>, <1.6,1.6,0.1>
      pigment { A warp { black_hole <0.3,0.2,0>, 1 strength 1.5 falloff 3 } }
      finish { ambient 0.6 } translate <-2,0,0> }
box { <-1.6,-1.6,0>, <1.6,1.6,0.1>
      pigment { A warp { turbulence <0.6,0.4,0> octaves 3 } scale 1.5 rotate z*15 }
      finish { ambient 0.6 } translate <2,0,0> }

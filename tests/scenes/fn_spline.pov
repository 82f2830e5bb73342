// prt-test: +W160 +H120
// fn_spline: spline functions (cubic and natural) in a pigment function and called at parse time to place spheres
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare Path = function { spline { cubic_spline -1, <-4,0,0> 0, <-3,-1,0> 1, <-1,1.5,0> 2, <1,-1,0> 3, <3,1,0> 4, <4,0,0> } }
#declare Ramp = function { spline { natural_spline 0, 0 0.3, 0.8 0.6, 0.2 1, 1 } }
box { <-4,-2,1>, <4,2,1.1> pigment { function { Ramp(abs(x) * 0.25).x } color_map { [0 rgb <0,0,0.4>] [1 rgb <1,0.8,0.3>] } } }
#declare I = 0;
#while (I <= 30)
  sphere { Path(I / 10), 0.2 pigment { rgb <1, I / 30, 0.2> } }
  #declare I = I + 1;
#end

// prt-test: +W160 +H120
// fn_pigment_map: a function pigment with a colour map, comparisons, select and built-ins
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare K = 3;
#declare Rings = function(a, b) { sin(sqrt(a*a + b*b) * K) * 0.5 + 0.5 }
plane { z, 1 pigment { function { Rings(x, y) } color_map { [0 rgb <0.1,0.1,0.4>] [0.5 rgb <1,0.8,0.2>] [1 rgb <0.8,0.1,0.1>] } } finish { ambient 0.3 } }
sphere { <-2.2,0,-1>, 1 pigment { function { select(x*y, 0.2, 0.9) + 0.05*floor(z*4) } color_map { [0 rgb 0] [1 rgb <0.2,1,0.3>] } } }
sphere { <0,0,-1>, 1 pigment { function { min(abs(x), abs(y)) * 4 + (x > 0.3 & y < 0) * 0.5 } color_map { [0 rgb <1,1,1>] [1 rgb <0,0,1>] } } }
sphere { <2.2,0,-1>, 1 pigment { function { mod(abs(x*5) + pow(y, 2), 1) * 0.999 } color_map { [0 rgb <1,0,1>] [1 rgb <1,1,0>] } } }

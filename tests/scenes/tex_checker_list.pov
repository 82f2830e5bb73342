// prt-test: +W160 +H120
// tex_checker_list: discrete patterns with colour and pigment lists (checker, hexagon, brick, square, triangular, cubic)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
sphere { <-2.2,1.1,0>, 1 texture { pigment { checker rgb <1,0,0>, rgb 1 scale 0.4 } } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { hexagon color rgb <1,0,0> color rgb <0,1,0> color rgb <0,0,1> rotate x*90 scale 0.3 } } }
sphere { <0,1.1,0>, 1 texture { pigment { brick rgb 0.5, rgb <0.8,0.3,0.1> brick_size <0.5,0.2,0.3> mortar 0.05 } } }
sphere { <0,-1.1,0>, 1 texture { pigment { square rgb <1,0,0>, rgb <0,1,0>, rgb <0,0,1>, rgb 1 rotate x*90 scale 0.4 } } }
sphere { <2.2,1.1,0>, 1 texture { pigment { triangular rgb <1,0,0>, rgb <0,1,0>, rgb <0,0,1>, rgb 1, rgb <1,1,0>, rgb <0,1,1> rotate x*90 scale 0.5 } } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { checker pigment { bozo scale 0.1 } pigment { cubic } scale 0.5 rotate <10,20,0> } } }

// prt-test: +W160 +H120
// tests: #version 3.7 with assumed_gamma 2.2 (colours taken as gamma-encoded), mid-grey gradient of discs
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 0, -5> look_at 0 }
light_source { <0, 0, -10> color rgb 1 }
background { rgb 0.5 }
#for (I, 0, 4)
  disc { <-2 + I, 0.6, 0>, -z, 0.45 pigment { rgb I / 4 } finish { ambient 1 diffuse 0 } }
  sphere { <-2 + I, -0.6, 0>, 0.45 pigment { rgb <1, 0.6, 0.2> * (0.2 + 0.2 * I) } }
#end

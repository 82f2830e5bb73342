// prt-test: +W160 +H120
// tests: orthographic camera (parallel rays: equal-size objects at different depths look equal), up/right set the view size, oblique view
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <4, 5, -6> look_at <0, 0.5, 0> up y*5 right x*5*4/3 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.7, 0.5> } }
#for (I, -2, 2)
  sphere { <I * 1.1, 0.45, I * 1.3>, 0.45 pigment { rgb <0.9, 0.3 + 0.1 * I, 0.2> } }
#end
box { <-2.5, 0, 1>, <-1.7, 1.5, 1.8> pigment { rgb <0.2, 0.5, 0.9> } }

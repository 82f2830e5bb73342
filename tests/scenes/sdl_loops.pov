// prt-test: +W160 +H120
// tests: SDL loops — nested #while with #declare counters, #for with step and a negative step, loop-computed colours and positions (a spiral)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare I = 0;
#while (I < 5)
  #declare J = 0;
  #while (J < 3)
    box { <-0.2, 0, -0.2>, <0.2, 0.2 + 0.15 * (I + J), 0.2>
      translate <-3 + I * 0.55, 0, 0.5 + J * 0.55> pigment { rgb <I / 4, J / 2, 1 - I / 4> } }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
#for (A, 0, 720, 30)
  sphere { <1.6 + cos(radians(A)) * (0.3 + A / 720), 0.15 + A / 600, sin(radians(A)) * (0.3 + A / 720)>, 0.13
    pigment { rgb <1, A / 720, 0.2> } }
#end
#for (K, 3, 0, -1)
  cylinder { <-2.5 + K * 0.6, 0, -1.8>, <-2.5 + K * 0.6, 0.3 + K * 0.3, -1.8>, 0.15 pigment { rgb <0.3, 0.8, 0.3> } }
#end

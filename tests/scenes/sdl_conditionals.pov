// prt-test: +W160 +H120
// tests: SDL conditionals — #if/#elseif/#else, #ifdef/#ifndef, #switch with #case, #range and #break, #undef, ternary ?: and logical & | !
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare Flag = 1;
#for (I, 0, 7)
  #switch (I)
    #case (0) #declare C = rgb <0.9, 0.3, 0.2>; #break
    #case (1) #case (2) #declare C = rgb <0.2, 0.6, 0.9>; #break
    #range (3, 5) #declare C = rgb <0.3, 0.85, 0.3>; #break
    #else #declare C = rgb <1, 0.85, 0.2>;
  #end
  #if (mod(I, 3) = 0) #declare H = 1.2; #elseif (mod(I, 3) = 1) #declare H = 0.8; #else #declare H = 0.4; #end
  box { <-0.25, 0, -0.25>, <0.25, H, 0.25> translate x * (I - 3.5) * 0.8 pigment { C } }
#end
#ifdef (Flag) sphere { <-1.5, 0.4, -1.5>, 0.4 pigment { rgb <0.8, 0.4, 0.9> } } #end
#undef Flag
#ifdef (Flag) sphere { <0, 0.4, -1.5>, 0.4 pigment { rgb 0 } } #end
#ifndef (Flag) sphere { <0, 0.4, -1.5>, 0.4 pigment { rgb <0.9, 0.9, 0.9> } } #end
#declare Big = (2 > 1 & !(3 < 2) | 0);
sphere { <1.5, (Big ? 0.5 : 2), -1.5>, (Big ? 0.5 : 0.1) pigment { rgb <0.2, 0.8, 0.8> } }

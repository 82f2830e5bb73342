// prt-test: +W160 +H120
// tests: polygon — convex (2D points), concave (star), a square with a square hole (two
//        sub-polygons, even-odd), one left open (POV closes it with a warning), 3D points
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -8> rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
polygon { 5, <0,0>, <1,0>, <1.2,0.8>, <0.3,1.1>, <0,0> pigment { rgb <1,0.5,0.2> } translate <-3,0.6,0> }
polygon { 11,
  #declare I = 0; #while (I < 10)
    #declare R = (mod(I, 2) = 0 ? 1 : 0.4);
    <R * sin(I * pi / 5), R * cos(I * pi / 5)>,
  #declare I = I + 1; #end
  <0, 1>
  pigment { rgb <0.3,1,0.4> } translate <0,1,0> }
polygon { 10, <0,0>, <1.6,0>, <1.6,1.6>, <0,1.6>, <0,0>,
              <0.4,0.4>, <1.2,0.4>, <1.2,1.2>, <0.4,1.2>, <0.4,0.4>
  pigment { rgb <0.4,0.6,1> } translate <1.3,-0.2,0> }
polygon { 4, <0,0,0>, <1,0,0.5>, <1,1,0.5>, <0,1,0>
  pigment { rgb <1,1,0.3> } translate <-2.5,-1.8,0> }
polygon { 6, <0,0,0>, <1.2,0,0>, <1.2,1,0>, <0.6,0.4,0>, <0,1,0>, <0,0,0>
  pigment { rgb <1,0.3,0.9> } rotate x*-30 translate <-0.4,-1.9,0> }

// prt-test: +W160 +H120
// tests: SDL macros (returning an object, returning a value, recursive macro, identifier argument passed by reference and modified), 1-D and 2-D arrays with initialisers, element assignment, dimension_size
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare Cols = array[4] { rgb <0.9, 0.3, 0.2>, rgb <0.2, 0.6, 0.9>, rgb <0.3, 0.85, 0.3>, rgb <1, 0.85, 0.2> }
#declare Grid = array[2][3] { { 0.3, 0.6, 0.9 }, { 1.2, 0.9, 0.6 } }
#declare Grid[1][1] = 1.5;
#macro Pillar(P, H, C) cylinder { P, P + y * H, 0.25 pigment { color C } } #end
#macro Half(X) (X / 2) #end
#macro Tower(P, R, N)
  sphere { P + y * R, R pigment { Cols[mod(N, 4)] } }
  #if (N > 0) Tower(P + y * 2 * R, R * 0.7, N - 1) #end
#end
#macro Bump(V) #declare V = V + 1; #end
#declare Count = 0;
#for (R, 0, dimension_size(Grid, 1) - 1)
  #for (C, 0, dimension_size(Grid, 2) - 1)
    Pillar(<-2.6 + C * 0.8, 0, R * 1.0>, Grid[R][C], Cols[R + C])
    Bump(Count)
  #end
#end
Tower(<1.6, 0, 0.3>, 0.5, 3)
// Count is 6 only if Bump modified the caller's variable
sphere { <-0.6 + Count * 0.2, Half(0.8), -1.6>, 0.4 pigment { Cols[3] } }

// prt-test: +W160 +H120
// tests: a flat mesh2 grid seen almost exactly edge-on (grazing rays over many shared edges),
//        and a second grid seen exactly edge-on (invisible in both renderers)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.02, -4> look_at <0, 0, 0> angle 50 }
light_source { <1, 5, -3> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
#declare N = 8;
#declare Grid = mesh2 {
  vertex_vectors { (N + 1) * (N + 1),
    #declare J = 0; #while (J <= N) #declare I = 0; #while (I <= N)
      <I / N * 4 - 2, 0, J / N * 4 - 2>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  face_indices { N * N * 2,
    #declare J = 0; #while (J < N) #declare I = 0; #while (I < N)
      #declare A = J * (N + 1) + I;
      <A, A + 1, A + N + 1>, <A + 1, A + N + 2, A + N + 1>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  pigment { rgb <1, 0.8, 0.3> }
  finish { ambient 0.3 }
}
object { Grid }
object { Grid rotate x*90 translate <0, 0.6, 1> }
object { Grid translate y*0.02 scale <0.4, 1, 1> translate <1.5, -0.5, 0> }

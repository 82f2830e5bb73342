// prt-test: +W160 +H120
// tests: mesh2 with normal_vectors (face indices index the normals) — a smooth sphere-like grid built with #while
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.4, 0> angle 40 }
light_source { <3, 6, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
#declare NU = 24;
#declare NV = 12;
mesh2 {
  vertex_vectors { (NU + 1) * (NV + 1),
    #declare J = 0; #while (J <= NV) #declare I = 0; #while (I <= NU)
      #declare Th = 2 * pi * I / NU; #declare Ph = pi * J / NV;
      <sin(Ph) * cos(Th), cos(Ph), sin(Ph) * sin(Th)>,
    #declare I = I + 1; #end #declare J = J + 1; #end
  }
  normal_vectors { (NU + 1) * (NV + 1),
    #declare J = 0; #while (J <= NV) #declare I = 0; #while (I <= NU)
      #declare Th = 2 * pi * I / NU; #declare Ph = pi * J / NV;
      <sin(Ph) * cos(Th), cos(Ph), sin(Ph) * sin(Th)>,
    #declare I = I + 1; #end #declare J = J + 1; #end
  }
  face_indices { NU * NV * 2,
    #declare J = 0; #while (J < NV) #declare I = 0; #while (I < NU)
      #declare A = J * (NU + 1) + I;
      <A, A + 1, A + NU + 1>, <A + 1, A + NU + 2, A + NU + 1>,
    #declare I = I + 1; #end #declare J = J + 1; #end
  }
  pigment { rgb <0.3, 0.6, 1> }
  finish { phong 0.8 phong_size 60 }
  scale <1.2, 0.9, 1>
}

// prt-test: +W160 +H120
// tests: mesh2 with normal_indices, texture_list with per-face textures, faces without a texture
//        taking the mesh's own, and one declared mesh placed twice (shared data)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.3, 0> angle 45 }
light_source { <2, 6, -4> rgb 1 }
plane { y, -0.01 pigment { rgb 0.7 } }
#declare Roof = mesh2 {
  vertex_vectors { 5, <-1,0,-1>, <1,0,-1>, <1,0,1>, <-1,0,1>, <0,1.2,0> }
  normal_vectors { 5, <-1,0.6,-1>, <1,0.6,-1>, <1,0.6,1>, <-1,0.6,1>, <0,1,0> }
  texture_list { 3,
    texture { pigment { rgb <1, 0.2, 0.1> } }
    texture { pigment { rgb <0.2, 1, 0.2> } finish { phong 0.5 } }
    texture { pigment { rgb <0.2, 0.3, 1> } }
  }
  face_indices { 4, <0,1,4>, 0, <1,2,4>, 1, <2,3,4>, 2, <3,0,4> }
  normal_indices { 4, <0,1,4>, <1,2,4>, <2,3,4>, <3,0,4> }
  pigment { rgb <1, 1, 0.3> }
}
object { Roof rotate y*20 translate <-1.3, 0, 0> }
object { Roof rotate y*-35 scale 0.8 translate <1.4, 0, 0.5> }

// prt-test: +W160 +H120 -A
// mesh uv coordinates for uv_mapping: mesh2 uv_vectors with uv_indices, mesh2 uv_vectors
// indexed like the vertices, mesh { triangle { ... uv_vectors ... } }, and a mesh without uv
// (uv <0, 0> everywhere, as POV-Ray renders it)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <-3, 4, -8> rgb 1 }
#declare Uv = texture { uv_mapping pigment { checker rgb <0.9, 0.2, 0.1> rgb <0.1, 0.3, 0.9> scale 0.25 }
                        finish { ambient 0.2 diffuse 0.8 } }
// a quad from two triangles, uv through uv_indices (corners in another order than the vertices)
mesh2 {
  vertex_vectors { 4, <-1,-1,0>, <1,-1,0>, <1,1,0>, <-1,1,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_indices { 2, <3,2,1>, <3,1,0> }
  texture { Uv }
  translate <-1.2, 1.1, 0>
}
// uv_vectors as many as the vertices: the face indices index them
mesh2 {
  vertex_vectors { 4, <-1,-1,0>, <1,-1,0>, <1,1,0>, <-1,1,0> }
  uv_vectors { 4, <0,0>, <2,0>, <2,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  texture { Uv }
  rotate z*20 translate <1.2, 1.1, 0>
}
// mesh { } triangles with their own uv_vectors (one without: uv <0,0>)
mesh {
  triangle { <-1,-1,0>, <1,-1,0>, <1,1,0> uv_vectors <0,0>, <1.5,0>, <1.5,1.5> }
  triangle { <-1,-1,0>, <1,1,0>, <-1,1,0> uv_vectors <0,0>, <1.5,1.5>, <0,1.5> }
  triangle { <1.1,-1,0>, <1.6,-1,0>, <1.6,1,0> }
  texture { Uv }
  translate <-1.4, -1.1, 0>
}
// smooth triangles keep their uv too
mesh {
  smooth_triangle { <-1,-1,0>, <-0.3,0,-1>, <1,-1,0>, <0.3,0,-1>, <0,1,0>, <0,0.3,-1> uv_vectors <0,0>, <2,0>, <1,2> }
  texture { Uv }
  translate <1.4, -1.1, 0>
}

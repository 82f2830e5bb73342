// prt-test: +W160 +H120 -A
// uv_mesh2: mesh2 with uv_vectors and uv_indices, and a mesh of triangles with uv_vectors, uv-mapped image maps
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0.5,-4> look_at <0,0,0> angle 55 }
light_source { <-5,10,-10> rgb 1 }
mesh2 {
  vertex_vectors { 4, <-1,-1,0>, <1,-1,0>, <1,1,0>, <-1,1,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_indices { 2, <0,1,2>, <0,2,3> }
  texture { uv_mapping pigment { image_map { png "../images/card.png" } } finish { ambient 0.5 } }
  rotate y*-25 translate <-1.1,0,0>
}
mesh {
  triangle { <-1,-1,0>, <1,-1,0>, <1,1,0> uv_vectors <0,0>, <2,0>, <2,2> }
  triangle { <-1,-1,0>, <1,1,0>, <-1,1,0> uv_vectors <0,0>, <2,2>, <0,2> }
  texture { uv_mapping pigment { image_map { png "../images/card.png" interpolate 2 } } finish { ambient 0.5 } }
  rotate y*25 translate <1.1,0,0>
}

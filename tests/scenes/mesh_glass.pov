// prt-test: +W160 +H120
// tests: a closed mesh (a cube made of 12 triangles) with a glass interior (ior 1.5) and
//        inside_vector, in front of a striped wall; refraction in and out through the mesh
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.2, -4> look_at <0, 0.5, 0> angle 45 }
light_source { <2, 5, -4> rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.7, 0.5> } }
box { <-3, 0, 2>, <-1, 3, 2.2> pigment { rgb <0.9, 0.2, 0.2> } }
box { <-1, 0, 2>, <1, 3, 2.2> pigment { rgb <0.2, 0.9, 0.2> } }
box { <1, 0, 2>, <3, 3, 2.2> pigment { rgb <0.2, 0.3, 0.9> } }
mesh2 {
  vertex_vectors { 8, <-1,-1,-1>, <1,-1,-1>, <1,1,-1>, <-1,1,-1>, <-1,-1,1>, <1,-1,1>, <1,1,1>, <-1,1,1> }
  face_indices { 12,
    <0,1,2>, <0,2,3>, <5,4,7>, <5,7,6>, <4,0,3>, <4,3,7>,
    <1,5,6>, <1,6,2>, <3,2,6>, <3,6,7>, <4,5,1>, <4,1,0> }
  inside_vector <0, 0, 1>
  pigment { rgbf <0.95, 1, 0.95, 0.9> }
  finish { phong 0.9 reflection 0.05 }
  interior { ior 1.5 }
  scale 0.6 rotate <10, 35, 0> translate <0, 0.75, 0>
}

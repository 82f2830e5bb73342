// prt-test: +W160 +H120
// tests: a closed mesh2 with inside_vector in CSG — a sphere minus a mesh cube, and a mesh cube
//        intersected with a sphere (the mesh reports all its crossings, and its inside counts them)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.3, 0> angle 45 }
light_source { <3, 6, -4> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
#declare Cube = mesh2 {
  vertex_vectors { 8, <-1,-1,-1>, <1,-1,-1>, <1,1,-1>, <-1,1,-1>, <-1,-1,1>, <1,-1,1>, <1,1,1>, <-1,1,1> }
  face_indices { 12,
    <0,1,2>, <0,2,3>, <5,4,7>, <5,7,6>, <4,0,3>, <4,3,7>,
    <1,5,6>, <1,6,2>, <3,2,6>, <3,6,7>, <4,5,1>, <4,1,0> }
  inside_vector <0.2, 0.3, 1>
}
difference {
  sphere { 0, 1 }
  object { Cube scale 0.6 rotate <20, 30, 0> translate <0.5, 0.5, -0.6> }
  pigment { rgb <1, 0.5, 0.2> }
  translate <-1.2, 0, 0>
}
intersection {
  object { Cube scale 0.8 rotate <10, -25, 0> }
  sphere { 0, 1.05 }
  pigment { rgb <0.3, 0.6, 1> }
  finish { phong 0.5 }
  translate <1.2, 0, 0.3>
}

// prt-test: +W160 +H120
// tests: mesh2 per-vertex textures (<a,b,c>, ta, tb, tc): the three shaded textures blended
//        with barycentric weights, as POV-Ray does; different finishes per vertex texture;
//        a transformed copy (the blend follows the object)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4> look_at <0, 0.2, 0> angle 50 }
light_source { <-2, 4, -5> rgb 1 }
background { rgb 0.15 }
#declare Fan = mesh2 {
  vertex_vectors { 5, <0,0,0>, <1,0,0>, <0.3,1,0>, <-0.8,0.6,0>, <-0.6,-0.7,0> }
  texture_list { 4,
    texture { pigment { rgb <1, 0.1, 0.1> } }
    texture { pigment { rgb <0.1, 1, 0.1> } finish { phong 0.8 } }
    texture { pigment { rgb <0.1, 0.2, 1> } }
    texture { pigment { rgb <1, 1, 0.2> } finish { ambient 0.4 } }
  }
  face_indices { 4, <0,1,2>, 0, 1, 2, <0,2,3>, 0, 2, 3, <0,3,4>, 3, 3, 1, <0,4,1>, 2 }
}
object { Fan translate <-1, 0, 0> }
object { Fan rotate <0, 30, 20> scale 0.9 translate <1.1, 0.1, 0.3> }

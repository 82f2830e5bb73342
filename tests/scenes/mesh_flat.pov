// prt-test: +W160 +H120
// tests: mesh { triangle } — a flat-shaded octahedron, transformed, phong highlight, shadow on a plane
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.6, -3> look_at <0, 0.2, 0> angle 45 }
light_source { <3, 5, -4> rgb 1 }
light_source { <-4, 3, -2> rgb 0.4 }
plane { y, -0.6 pigment { rgb 0.7 } }
// an octahedron as a flat mesh
mesh {
  triangle { <1,0,0>, <0,1,0>, <0,0,1> }
  triangle { <0,0,1>, <0,1,0>, <-1,0,0> }
  triangle { <-1,0,0>, <0,1,0>, <0,0,-1> }
  triangle { <0,0,-1>, <0,1,0>, <1,0,0> }
  triangle { <1,0,0>, <0,0,1>, <0,-1,0> }
  triangle { <0,0,1>, <-1,0,0>, <0,-1,0> }
  triangle { <-1,0,0>, <0,0,-1>, <0,-1,0> }
  triangle { <0,0,-1>, <1,0,0>, <0,-1,0> }
  pigment { rgb <1, 0.6, 0.2> }
  finish { phong 0.6 }
  rotate y*25
  translate <-0.3, 0, 0.3>
}

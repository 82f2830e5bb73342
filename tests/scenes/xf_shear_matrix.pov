// prt-test: +W160 +H120
// tests: matrix transform with shear, non-uniform scale of a sphere (highlight shape checks normals via the inverse transpose), matrix with translation row
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -5> color rgb 0.4 }
plane { y, 0 pigment { rgb 0.7 } }
sphere { 0, 1 scale <1, 0.4, 0.6> rotate z*30 translate <-2.2, 0.8, 0>
  pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.9 phong_size 40 } }
box { <-0.5, 0, -0.5>, <0.5, 1.4, 0.5>
  matrix < 1, 0, 0,
           0.6, 1, 0.2,
           0, 0, 1,
           0, 0, 0 >
  pigment { rgb <0.2, 0.6, 0.9> } }
sphere { 0, 0.7
  matrix < 1, 0.5, 0,
           0, 1, 0,
           0.4, 0, 0.8,
           2.2, 0.8, 0 >
  pigment { rgb <0.3, 0.85, 0.3> } finish { phong 0.9 phong_size 60 } }
cylinder { <0, 0, 0>, <0, 1, 0>, 0.3 scale <2, 0.5, 0.5> translate <0, 0.2, -1.7> pigment { rgb <1, 0.85, 0.2> } finish { specular 0.6 roughness 0.02 } }

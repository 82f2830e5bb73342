// prt-test: +W160 +H120
// tests: standalone triangle and smooth_triangle objects, smooth triangles inside a mesh {}
//        with a per-triangle texture, and a degenerate triangle (warned and dropped, as POV-Ray)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0.3, 0> }
light_source { <-2, 4, -6> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
triangle { <-2.5,-0.5,0>, <-0.8,-0.5,0.5>, <-1.7,1.3,0> pigment { rgb <1,0.4,0.3> } }
smooth_triangle { <-0.6,-0.5,0>, <-0.5,0,-1>, <0.9,-0.5,0>, <0.5,0,-1>, <0.15,1.2,0>, <0,1,-0.3>
  pigment { rgb <0.4,0.9,0.4> } finish { phong 0.7 } }
triangle { <0,0,0>, <1,1,1>, <2,2,2> }
#declare Blue = texture { pigment { rgb <0.3,0.4,1> } }
mesh {
  smooth_triangle { <1,-0.5,0>, <-1,0,-1>, <2.6,-0.5,0>, <1,0,-1>, <1.8,1.4,0>, <0,1,-1> }
  smooth_triangle { <1,-0.5,0>, <-1,0,-1>, <1.8,1.4,0>, <0,1,-1>, <1.2,0.9,0.8>, <-1,1,0>
    texture { Blue } }
  pigment { rgb <1,0.9,0.3> }
  finish { phong 0.5 }
}

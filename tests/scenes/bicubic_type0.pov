// prt-test: +W160 +H120 -A
// bicubic_patch type 0 (subdivided on the fly): flatness 0 with u_steps/v_steps, flatness > 0,
// the default steps (one piece), and the patch's shadow on a plane
#version 3.7;
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-6, 12, -8> color rgb 1 }
background { rgb <0.2, 0.25, 0.35> }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.5 } }
#declare Pts = array[16] {
   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,
   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0> }
#macro P() Pts[0], Pts[1], Pts[2], Pts[3], Pts[4], Pts[5], Pts[6], Pts[7], Pts[8], Pts[9],
   Pts[10], Pts[11], Pts[12], Pts[13], Pts[14], Pts[15] #end
bicubic_patch { type 0 u_steps 3 v_steps 3 P()
   pigment { rgb <1, 0.55, 0.3> } finish { phong 0.7 phong_size 30 }
   rotate -90*x translate <-4.5, -0.5, 1> }
bicubic_patch { type 0 flatness 0.1 u_steps 4 v_steps 2 P()
   pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.7 }
   rotate -90*x translate <-1.5, 0, -1> }
bicubic_patch { type 0 flatness 0.02 u_steps 5 v_steps 5 P()
   pigment { rgb <0.4, 0.5, 1> } finish { specular 0.6 roughness 0.02 }
   rotate -90*x rotate 30*y translate <1.5, 0.5, 1> }
bicubic_patch { type 0 P()
   pigment { rgb 1 } scale 0.5 rotate -90*x translate <3, -0.5, -2> }

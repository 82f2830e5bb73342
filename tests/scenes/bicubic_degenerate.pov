// prt-test: +W160 +H120 -A
// degenerate patches render without a crash: all 16 points equal (type 0 and 1), a patch
// collapsed to a line, one with a collapsed edge; patches in CSG (a patch has no inside: in an
// intersection it is never inside the other shapes, in a union it is a surface), clipped_by
#version 3.7;
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 45 }
light_source { <-5, 10, -10> color rgb 1 }
background { rgb <0.3, 0.3, 0.35> }
bicubic_patch { type 1 flatness 0.1 u_steps 3 v_steps 3 #for (i, 1, 16) <0, 1, 0> #end pigment { rgb 1 } }
bicubic_patch { type 0 flatness 0.1 u_steps 3 v_steps 3 #for (i, 1, 16) <1, 1, 0> #end pigment { rgb 1 } }
bicubic_patch { type 0 u_steps 2 v_steps 2 #for (i, 0, 15) <i/8, 0, 0> #end pigment { rgb 1 } }
#declare Cup = bicubic_patch { type 1 u_steps 3 v_steps 3
   <0, 0, 0>, <0, 0, 0>, <0, 0, 0>, <0, 0, 0>,
   <-1, 0.5, -1>, <-0.3, 0.5, -1.2>, <0.3, 0.5, -1.2>, <1, 0.5, -1>,
   <-1, 1.5, 0>, <-0.3, 1.6, 0>, <0.3, 1.6, 0>, <1, 1.5, 0>,
   <-1, 2, 1>, <-0.3, 2.2, 1>, <0.3, 2.2, 1>, <1, 2, 1> }
object { Cup pigment { rgb <1, 0.6, 0.2> } finish { phong 0.6 } translate <-2, -0.5, 0> }
union { object { Cup } sphere { <0, 1, 0>, 0.5 } pigment { rgb <0.3, 0.6, 1> } translate <2, -0.5, 0> }
intersection { object { Cup } sphere { <0, 1, 0>, 5 } pigment { rgb 1 } }
object { Cup pigment { rgb <0.4, 1, 0.4> } clipped_by { plane { x, 0.2 } } scale 0.6 translate <0, 0.8, -2> }

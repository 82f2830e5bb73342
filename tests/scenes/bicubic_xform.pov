// prt-test: +W160 +H120 -A
// bicubic patches under transforms: POV-Ray moves the control points themselves, so flatness
// is measured after non-uniform scales, rotations and the transforms of enclosing unions;
// one declared patch placed three times; inverse (a warning: a patch cannot be inverted)
#version 3.7;
camera { location <0, 2, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -10> color rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
#declare Pt = bicubic_patch { type 1 flatness 0.05 u_steps 5 v_steps 5
   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,
   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0>
   translate <-1.5, -1.5, 0> }
union { object { Pt pigment { rgb <1, 0.6, 0.3> } finish { phong 0.8 phong_size 40 } scale <1, 0.5, 1> rotate 20*y }
  translate <0, 0.5, 0> scale <0.6, 1.6, 1> translate <-3, 1, 0> }
object { Pt pigment { rgb <0.3, 0.9, 0.5> } finish { phong 0.8 } rotate <30, -40, 10> scale 0.6 translate <0, 1.8, 0> }
object { Pt inverse pigment { rgb <0.5, 0.6, 1> } finish { specular 0.5 } scale <0.5, 1.2, 0.3> rotate 70*x translate <3, 0.2, 0> }

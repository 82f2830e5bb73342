// prt-test: +W160 +H120 -A
// bicubic_patch type 1 (a pre-subdivided tree): flatness 0, 0.01, 0.5 and 2 (cracks between
// pieces of different depth show as POV-Ray shows them), unequal u_steps and v_steps
#version 3.7;
camera { location <0, 3, -10> look_at <0, 0.3, 0> angle 50 }
light_source { <6, 10, -8> color rgb 1 }
light_source { <-8, 4, -3> color rgb 0.4 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare Wave = bicubic_patch { type 1 u_steps 4 v_steps 4
   <0, 0, 0>, <1, 2, 0>, <2, -2, 0>, <3, 0, 0>,
   <0, 1, 1>, <1, -1, 1>, <2, 3, 1>, <3, 1, 1>,
   <0, -1, 2>, <1, 2, 2>, <2, 0, 2>, <3, -1, 2>,
   <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
   translate <-1.5, 0, -1.5> }
object { Wave pigment { rgb <1, 0.8, 0.3> } finish { phong 0.8 } scale 0.6 translate <-2.6, 1.2, 0> }
bicubic_patch { type 1 flatness 0.01 u_steps 6 v_steps 2
   <0, 0, 0>, <1, 2, 0>, <2, -2, 0>, <3, 0, 0>,
   <0, 1, 1>, <1, -1, 1>, <2, 3, 1>, <3, 1, 1>,
   <0, -1, 2>, <1, 2, 2>, <2, 0, 2>, <3, -1, 2>,
   <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
   translate <-1.5, 0, -1.5> scale 0.6 translate <0, 1.2, 0>
   pigment { rgb <0.3, 1, 0.6> } finish { phong 0.8 } }
bicubic_patch { type 1 flatness 0.5 u_steps 5 v_steps 5
   <0, 0, 0>, <1, 2, 0>, <2, -2, 0>, <3, 0, 0>,
   <0, 1, 1>, <1, -1, 1>, <2, 3, 1>, <3, 1, 1>,
   <0, -1, 2>, <1, 2, 2>, <2, 0, 2>, <3, -1, 2>,
   <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
   translate <-1.5, 0, -1.5> scale 0.6 translate <2.6, 1.2, 0>
   pigment { rgb <0.5, 0.6, 1> } finish { phong 0.8 } }
bicubic_patch { type 1 flatness 2 u_steps 3 v_steps 3
   <0, 0, 0>, <1, 2, 0>, <2, -2, 0>, <3, 0, 0>,
   <0, 1, 1>, <1, -1, 1>, <2, 3, 1>, <3, 1, 1>,
   <0, -1, 2>, <1, 2, 2>, <2, 0, 2>, <3, -1, 2>,
   <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
   translate <-1.5, 0, -1.5> scale <1.2, 0.4, 0.5> rotate 10*y translate <0, -1.6, 0>
   pigment { rgb <1, 0.4, 0.4> } finish { phong 0.5 } }

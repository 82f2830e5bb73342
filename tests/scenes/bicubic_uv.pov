// prt-test: +W160 +H120 -A
// uv_mapping of bicubic patches: the default unit square (texture u follows the second
// index), uv_vectors quadrilaterals, an image-free checker and a gradient
#version 3.7;
camera { location <0, 0, -8> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb 0.2 }
#macro Pts()
   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,
   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0>
#end
bicubic_patch { type 1 u_steps 3 v_steps 3 Pts()
   uv_mapping pigment { checker rgb <1, 0.2, 0.2> rgb 1 scale 0.25 }
   translate <-3.4, -3.2, 0> }
bicubic_patch { type 0 u_steps 3 v_steps 3 uv_vectors <0, 0>, <2, 0>, <2, 3>, <0.5, 1> Pts()
   texture { uv_mapping pigment { checker rgb <0.2, 0.3, 1> rgb 1 scale 0.5 } finish { phong 0.5 } }
   translate <0.4, -3.2, 0> }
bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4 uv_vectors <1, 0> <1, 1> <0, 1> <0, 0> Pts()
   uv_mapping pigment { gradient x color_map { [0 rgb <0, 0.6, 0>] [1 rgb <1, 1, 0.4>] } }
   scale 0.7 translate <-1, 0.6, -1> }

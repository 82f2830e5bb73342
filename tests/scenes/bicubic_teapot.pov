// prt-test: +W160 +H120 -A
// a teapot-like set of patches: a body of revolution made of 4 x 2 patches (with the shared
// edges a smooth surface needs), a lid whose top row collapses to a point, under transforms of
// a union, and a mirror-smooth finish
#version 3.7;
camera { location <0, 4, -7> look_at <0, 1, 0> angle 45 }
light_source { <-6, 10, -6> color rgb 1 }
light_source { <6, 3, -6> color rgb 0.3 }
background { rgb <0.25, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } finish { reflection 0.1 } }
#declare K = 0.5523;
// one quarter of a surface of revolution: profile radii R[0..3] at heights H[0..3]
#macro Quarter(R, H, Steps, Flat)
bicubic_patch { type 1 flatness Flat u_steps Steps v_steps Steps
   #for (i, 0, 3)
      <R[i], H[i], 0>, <R[i], H[i], K*R[i]>, <K*R[i], H[i], R[i]>, <0, H[i], R[i]>
   #end
}
#end
#macro Rev(R, H, Steps, Flat)
   #for (q, 0, 3) object { Quarter(R, H, Steps, Flat) rotate q*90*y } #end
#end
#declare RB1 = array[4] {1.0, 1.4, 1.5, 1.5}; #declare HB1 = array[4] {0, 0.05, 0.4, 0.9};
#declare RB2 = array[4] {1.5, 1.5, 1.3, 1.0};  #declare HB2 = array[4] {0.9, 1.4, 1.7, 1.8};
#declare RL = array[4] {1.0, 1.05, 0.3, 0};   #declare HL = array[4] {1.8, 2.3, 2.2, 2.5};
union {
   union { Rev(RB1, HB1, 3, 0) Rev(RB2, HB2, 3, 0)
      pigment { rgb <0.9, 0.5, 0.3> } finish { phong 0.8 phong_size 60 reflection 0.05 } }
   union { Rev(RL, HL, 4, 0.02) pigment { rgb <0.95, 0.9, 0.8> } finish { phong 0.9 } }
   scale <1, 0.9, 1> rotate 25*y translate <0, 0, 0.3>
}

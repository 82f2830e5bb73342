// prt-test: +W160 +H120 -A
// tests: two fogs in one scene (a constant and a ground fog, both applied), the second built from a declared fog
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.2, 0.6> }
#declare Mist = fog { fog_type 2 distance 2 color rgb <0.3, 0.9, 0.4> fog_alt 0.4 }
fog { distance 20 color rgb <0.9, 0.5, 0.4> }
fog { Mist fog_offset 0.3 }
sphere { <-2, 1, 0>, 1 pigment { rgb <1, 1, 1> } }
sphere { <2, 2.5, 4>, 1.5 pigment { rgb <0.9, 0.8, 0.1> } }
plane { y, 0 pigment { rgb <0.5, 0.4, 0.3> } }

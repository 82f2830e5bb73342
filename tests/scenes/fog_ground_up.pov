// prt-test: +W160 +H120 -A
// tests: ground fog with a rotated up vector (the layer tilts), colour with filter, a sky_sphere seen through it (rays that miss)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.5, 0.2>] [1 rgb <0.1, 0.2, 0.8>] } } }
fog { fog_type 2 distance 4 color rgbf <0.6, 0.9, 0.7, 0.5> fog_offset 1 fog_alt 0.5 up y rotate <0, 0, 30> }
sphere { <-2, 1, 0>, 1 pigment { rgb <1, 0.3, 0.1> } }
sphere { <2, 2, 3>, 1.2 pigment { rgb <0.9, 0.9, 0.9> } }
plane { y, 0 pigment { rgb <0.5, 0.4, 0.3> } }

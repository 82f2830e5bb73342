// prt-test: +W160 +H120 -A
// A uv-mapped, partly transparent sphere casting a filtered shadow: the shadow ray must
// evaluate the pigment at the hit's uv, as the camera ray does.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <0, 10, 0> rgb 1 }
plane { y, -1 pigment { rgb 1 } }
sphere { 0, 1
  texture { uv_mapping pigment { checker rgbt <1, 0.2, 0.2, 0.8> rgb <0.1, 0.1, 0.6> scale <0.125, 0.25, 1> } }
  no_image }
sphere { <2.2, 0, 1>, 0.8 texture { uv_mapping pigment { checker rgbt <0.2, 1, 0.2, 0.9> rgb 0 scale 0.1 } } }

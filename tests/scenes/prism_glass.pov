// prt-test: +W160 +H120 -A
// tests: prism with a glass interior (ior 1.5: refraction, reflection, total internal reflection) through a solid with a hole; lifted 0.02 off the floor (a base cap on the plane speckles in both renderers)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.45 } }
sphere { <0.3, 0.5, 2.5>, 0.5 pigment { rgb <0.9, 0.2, 0.2> } }
prism { 0, 1, 10,
  <-1.2,-0.8>, <1.2,-0.8>, <1.2,0.8>, <-1.2,0.8>, <-1.2,-0.8>, <-0.3,-0.3>, <0.3,-0.3>, <0.3,0.3>, <-0.3,0.3>, <-0.3,-0.3>
  rotate y*20 translate y*0.02
  pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { reflection 0.1 phong 0.8 }
  interior { ior 1.5 } }

// prt-test: +W160 +H120 -A
// blob: the old `component Strength, Radius, <Center>` syntax mixed with the new one
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at <0, 0, 0> angle 45 }
light_source { <-15, 30, -25> color rgb 1 }
light_source { <15, 30, -25> color rgb 0.5 }
background { color rgb 0.05 }
blob {
  threshold 0.6
  component 1.0, 1.0, <0.75, 0, 0>
  component 1.0, 1.0, <-0.375, 0.64952, 0>
  component 1.0, 1.0, <-0.375, -0.64952, 0>
  sphere { <0, 0, -0.5>, 0.7, 0.8 }
  pigment { color rgb <0.7, 0, 0.05> }
  finish { phong 1 }
  rotate 30*y
}

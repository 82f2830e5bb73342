// prt-test: +W160 +H120 -A
// tests: one rainbow (angle, width, distance, direction, a filtered colour_map) over the background and a plane in front of it
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 6, 0> angle 100 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.2, 0.35, 0.7> }
rainbow {
  angle 42 width 8 distance 1e7
  direction <0, -0.2, 1>
  color_map {
    [0.0 rgbf <0.8, 0.2, 1, 1>]
    [0.2 rgbf <0.3, 0.3, 1, 0.6>]
    [0.4 rgbf <0.2, 1, 0.3, 0.6>]
    [0.6 rgbf <1, 1, 0.2, 0.6>]
    [0.8 rgbf <1, 0.3, 0.2, 0.6>]
    [1.0 rgbf <1, 0.2, 0.2, 1>]
  }
}
plane { y, 0 pigment { rgb <0.3, 0.6, 0.2> } }

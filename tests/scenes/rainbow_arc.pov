// prt-test: +W160 +H120 -A
// tests: two rainbows: an arc (arc_angle, falloff_angle, a tilted up vector, transmit in the map) and a full ring with a short distance that fades over a near box
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 110 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.15, 0.3> }
rainbow {
  angle 40 width 10
  direction <0, 0, 1>
  up <0.3, 1, 0>
  arc_angle 150 falloff_angle 60
  color_map {
    [0.0 rgbt <1, 0, 0, 0.2>]
    [0.5 rgbt <0, 1, 0, 0.4>]
    [1.0 rgbt <0, 0, 1, 0.2>]
  }
}
rainbow {
  angle 20 width 6 distance 30
  direction <0.1, 0.1, 1>
  color_map { [0 rgb <1, 1, 0>] [1 rgb <1, 0, 1>] }
}
box { <-3, -3, 2>, <-1, -1, 3> pigment { rgb <0.8, 0.8, 0.8> } }
sphere { <2, 2, 10>, 3 pigment { rgb <0.6, 0.3, 0.2> } }

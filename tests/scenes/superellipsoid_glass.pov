// prt-test: +W160 +H120 -A
// superellipsoid interiors: glass rounded box and star (ior, refraction in and out, total internal reflection), fading glass, a mirror pillow, shadows through glass
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 3, -9> look_at <0, 0.3, 0> angle 45 }
light_source { <-6, 12, -10> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.8 } }
box { <-6, -1, 4>, <6, 4, 4.5> pigment { color rgb <0.8, 0.5, 0.3> } }
superellipsoid { <0.3, 0.3>
  pigment { color rgbf <0.95, 1, 0.95, 0.9> } finish { phong 0.8 reflection 0.05 }
  interior { ior 1.5 } rotate <0, 30, 0> translate <-2.6, 0, 0> }
superellipsoid { <2.4, 2.4>
  pigment { color rgbt <1, 1, 1, 0.95> } finish { phong 0.5 }
  interior { ior 1.33 fade_distance 0.8 fade_power 2 fade_color rgb <0.2, 0.4, 1> }
  rotate <-15, 20, 0> scale 1.2 translate <0, 0.2, 0> }
superellipsoid { <0.6, 0.15>
  pigment { color rgb 0.1 } finish { reflection 0.8 }
  rotate <-90, 0, 0> rotate <25, 0, 10> translate <2.7, 0, 0> }

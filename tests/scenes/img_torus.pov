// prt-test: +W160 +H120 -A
// img_torus: map_type 5 (torus) image map on a torus of major radius 1
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,3,-4> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
torus { 1, 0.45 pigment { image_map { png "../images/card.png" map_type 5 } } finish { ambient 0.4 } }

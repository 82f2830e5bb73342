// prt-test: +W160 +H120 -A
// uv_csg: uv_mapping on primitives inside transformed CSG (union, difference): needs the hit point in the primitive's own space (RtHit, H22)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,1,-6> look_at <0,0,0> angle 50 }
light_source { <-5,10,-10> rgb 1 }
union { sphere { 0, 1 } box { <1.5,-0.5,-0.5>, <2.5,0.5,0.5> } texture { uv_mapping pigment { image_map { png "../images/card.png" } } finish { ambient 0.4 } } rotate y*40 translate <-1.2,0,0> }
difference { sphere { 0, 1 } box { -0.5, 0.5 translate z*-1 } texture { uv_mapping pigment { checker rgb 1, rgb 0 scale 0.1 } } rotate x*30 translate <1.5,0,0> }

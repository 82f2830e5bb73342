// prt-test: +W160 +H120
// tex_layered: layered textures (several texture blocks, declared layered texture), material, transmit layers
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,-10> look_at <0,0,0> angle 40 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.1,0.1,0.15> }
#declare T = texture { pigment { rgb <0.2,0.2,0.8> } } texture { pigment { checker rgbt <1,1,1,1>, rgbt <1,0,0,0.2> scale 0.3 } }
#declare M = material { texture { pigment { rgb <0,0.8,0> } finish { phong 0.8 } } }
sphere { <-2.2,1.1,0>, 1 texture { T } }
sphere { <-2.2,-1.1,0>, 1 texture { pigment { bozo color_map { [0 rgb 0.5] [1 rgb 1] } scale 0.3 } } texture { pigment { gradient y color_map { [0 rgbt <1,0,0,0.3>] [0.5 rgbt 1] [1 rgbt <0,0,1,0.3>] } } normal { bumps 0.4 scale 0.2 } } }
sphere { <0,1.1,0>, 1 material { M } }
sphere { <0,-1.1,0>, 1 texture { pigment { granite } finish { ambient 0.3 } } texture { pigment { leopard color_map { [0 rgbf 1] [1 rgbf <1,0,0,0.5>] } scale 0.1 } } }
sphere { <2.2,1.1,0>, 1 texture { T scale 2 } }
sphere { <2.2,-1.1,0>, 1 texture { pigment { rgb 1 } normal { dents 1 scale 0.3 } } texture { pigment { checker rgbt 1, rgbt <0,0,0,0.5> scale 0.5 } finish { phong 1 } } }

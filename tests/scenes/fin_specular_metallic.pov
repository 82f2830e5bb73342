// prt-test: +W160 +H120
// tests: specular with roughness (0.2 .. 0.001), metallic (highlight tinted by the pigment) on specular and phong, metallic amount
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.45, -5.6> look_at <0, 0.45, 0> }
light_source { <-6, 6, -8> color rgb 1 }
light_source { <7, 1, -7> color rgb 0.5 }
background { rgb <0.05, 0.05, 0.1> }
#declare Ball = sphere { 0, 0.7 pigment { rgb <0.9, 0.7, 0.1> } }
object { Ball translate <-2.4, 1.3, 0> finish { specular 0.8 roughness 0.2 } }
object { Ball translate <-0.8, 1.3, 0> finish { specular 0.8 roughness 0.05 } }
object { Ball translate < 0.8, 1.3, 0> finish { specular 0.8 roughness 0.01 } }
object { Ball translate < 2.4, 1.3, 0> finish { specular 0.8 roughness 0.001 } }
object { Ball translate <-2.4, -0.4, 0> pigment { rgb <0.2, 0.4, 0.9> } finish { specular 1 roughness 0.02 metallic } }
object { Ball translate <-0.8, -0.4, 0> pigment { rgb <0.2, 0.4, 0.9> } finish { specular 1 roughness 0.02 metallic 0.5 } }
object { Ball translate < 0.8, -0.4, 0> pigment { rgb <0.2, 0.4, 0.9> } finish { phong 1 phong_size 30 metallic } }
object { Ball translate < 2.4, -0.4, 0> pigment { rgb <0.2, 0.4, 0.9> } finish { phong 1 phong_size 30 specular 0.5 roughness 0.05 } }

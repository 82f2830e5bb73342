// prt-test: +W160 +H120
// tests: refraction through interior ior — glass sphere (inverted image), thick glass slab, and a glass prism/cube seen so that total internal reflection occurs; ior 1.0 sphere shows no bending
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.5, 0.7, 0.9> }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }
box { <-4, 0, 2.5>, <-1.3, 3, 2.7> pigment { rgb <0.9, 0.2, 0.2> } }
box { <-1.3, 0, 2.5>, <1.3, 3, 2.7> pigment { rgb <0.2, 0.8, 0.2> } }
box { <1.3, 0, 2.5>, <4, 3, 2.7> pigment { rgb <0.2, 0.3, 0.9> } }
box { <-4, 1.5, 2.4>, <4, 1.7, 2.5> pigment { rgb 1 } }
#declare Glass = material {
  texture { pigment { rgbf <1, 1, 1, 0.95> } finish { phong 0.8 phong_size 80 reflection 0.05 } }
  interior { ior 1.5 }
}
sphere { <-2, 1.1, 0>, 0.8 material { Glass } }
// square-section glass rod with 45-degree faces: rays hitting the back faces reflect totally
box { <-0.55, -0.55, -0.55>, <0.55, 0.55, 0.55> rotate <0, 45, 0> rotate <20, 0, 0> translate <0, 1.1, 0> material { Glass } }
sphere { <2, 1.1, 0>, 0.7 pigment { rgbf <1, 1, 0.8, 0.9> } interior { ior 2.4 } finish { phong 0.5 } }
sphere { <1, 0.3, -1.5>, 0.3 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.0 } }

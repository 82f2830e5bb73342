// samples/showcase.pov — prt's showcase: CSG on quadrics, glass (refraction, total internal reflection), mirrors, several lights.
// Render: ./prt samples/showcase.pov    (writes showcase.png, 320x240 by default; try +W640 +H480 +A0.3)
// Plain colours only: no pattern pigments (they come with the textures issue).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0.8, 3.4, -10.5> look_at <0, 1.1, 0.6> angle 48 }

// --- lights: warm key, cool fill, a rim light behind, a coloured spot on the backdrop ---
light_source { <-6, 9, -7> color rgb <1.0, 0.93, 0.82> * 1.1 }
light_source { <7, 4, -6> color rgb <0.55, 0.65, 0.9> * 0.55 }
light_source { <2, 7, 6> color rgb <0.9, 0.8, 1.0> * 0.5 shadowless }
light_source { <0, 8, -2> color rgb <1.0, 0.45, 0.25> * 1.4
  spotlight point_at <0, 0, 5> radius 14 falloff 24 tightness 8 }

background { rgb <0.03, 0.03, 0.06> }

// --- stage: a dark reflective floor and a curved backdrop (the inside of a quadric cylinder) ---
plane { y, 0 pigment { rgb <0.08, 0.09, 0.12> } finish { ambient 0 diffuse 0.6 reflection { 0.12, 0.55 fresnel on } specular 0.3 roughness 0.02 } interior { ior 1.6 } }
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -49 inverse }   // outside x^2 + z^2 = 7^2: the inner wall faces us
  plane { z, -1 inverse } plane { y, 9 }
  translate z*1.5
  pigment { rgb <0.06, 0.09, 0.19> } finish { ambient 0.01 diffuse 0.9 }
}

// --- two mirror panels facing each other at the sides (nested reflections) ---
#declare Mirror = box { <-0.06, 0, -1.4>, <0.06, 3.4, 1.4>
  pigment { rgb 0.02 } finish { ambient 0 diffuse 0.02 reflection 0.93 specular 0.6 roughness 0.005 } }
object { Mirror rotate y*50 translate <-4.3, 0, 2.6> }
object { Mirror rotate y*-50 translate <4.3, 0, 2.6> }
// mirror frames
#declare Frame = difference {
  box { <-0.12, -0.1, -1.5>, <0.12, 3.5, 1.5> } box { <-0.2, 0.02, -1.38>, <0.2, 3.38, 1.38> }
  pigment { rgb <0.75, 0.55, 0.2> } finish { metallic specular 0.8 roughness 0.01 reflection 0.4 }
}
object { Frame rotate y*50 translate <-4.3, 0, 2.6> }
object { Frame rotate y*-50 translate <4.3, 0, 2.6> }

// --- centre: a drilled "rounded cube" (box ∩ sphere − three cylinders) in lacquered red ---
intersection {
  box { -0.75, 0.75 }
  sphere { 0, 1.0 }
  cylinder { -x * 2, x * 2, 0.42 inverse }
  cylinder { -y * 2, y * 2, 0.42 inverse }
  cylinder { -z * 2, z * 2, 0.42 inverse }
  rotate <0, 35, 0> translate <0.1, 0.75, 1.3>
  pigment { rgb <0.75, 0.06, 0.05> } finish { ambient 0.05 diffuse 0.7 phong 0.9 phong_size 90 reflection { 0.04, 0.3 fresnel on } } interior { ior 1.5 }
}

// --- glass: a large clear sphere (refraction), a glass cube tipped on its corner (TIR), a thin lens ---
#declare Glass = material {
  texture { pigment { rgbf <0.98, 0.99, 1.0, 0.97> }
            finish { ambient 0 diffuse 0 phong 0.9 phong_size 200 reflection { 0.03, 1 fresnel on } conserve_energy } }
  interior { ior 1.5 }
}
sphere { <-1.75, 0.85, -0.5>, 0.85 material { Glass } }
box { -0.5, 0.5 rotate <45, 0, 0> rotate <0, 0, 35.26> rotate y*20 translate <2.0, 0.866, -0.45>
  material { texture { pigment { rgbf <0.85, 0.95, 1.0, 0.95> }
                       finish { ambient 0 diffuse 0 phong 0.9 phong_size 200 reflection { 0.03, 1 fresnel on } conserve_energy } }
             interior { ior 1.6 fade_distance 1.5 fade_power 2 } } }
intersection {
  sphere { <0, 0, -1.6>, 1.8 } sphere { <0, 0, 1.6>, 1.8 }
  scale 0.45 rotate y*-30 translate <0.35, 0.42, -1.9>
  material { Glass }
}

// --- a gold torus holding a mirror ball ---
torus { 0.45, 0.09 translate <-3.0, 0.09, 1.0> pigment { rgb <0.95, 0.7, 0.25> } finish { ambient 0 diffuse 0.4 metallic specular 0.9 roughness 0.008 reflection { 0.55 metallic } } }
sphere { <-3.0, 0.55, 1.0>, 0.42 pigment { rgb 0.03 } finish { ambient 0 diffuse 0.05 reflection 0.92 phong 0.8 phong_size 300 } }

// --- quadric vase: a hyperboloid of one sheet, hollowed and clipped ---
difference {
  intersection { quadric { <1, -0.18, 1>, <0, 0, 0>, <0, 0, 0>, -0.09 } plane { y, 1.6 } plane { -y, 0 } }
  intersection { quadric { <1, -0.18, 1>, <0, 0, 0>, <0, 0, 0>, -0.06 } plane { y, 1.7 } plane { -y, -0.08 } }
  scale 0.9 translate <-1.25, 0, 2.4>
  pigment { rgb <0.15, 0.55, 0.35> } finish { ambient 0.05 diffuse 0.6 phong 0.7 phong_size 60 reflection 0.08 }
}
// a cone-and-cylinder obelisk, and a paraboloid dish on a stem
union {
  cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.16 }
  cone { <0, 1.5, 0>, 0.16, <0, 1.85, 0>, 0 }
  translate <3.1, 0, 1.3> pigment { rgb <0.85, 0.82, 0.75> } finish { phong 0.5 }
}
union {
  difference {
    intersection { quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 } plane { y, 0.36 } }
    intersection { quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, -0.05 } plane { y, 0.5 } }
  }
  cylinder { <0, -0.6, 0>, <0, 0.06, 0>, 0.05 }
  disc { <0, -0.599, 0>, y, 0.3 }
  scale 1.2 translate <2.55, 0.72, 3.3>
  pigment { rgb <0.2, 0.35, 0.85> } finish { phong 0.6 specular 0.3 reflection 0.1 }
}
// small spheres scattered with a loop (SDL)
#for (I, 0, 11)
  #declare A = radians(I * 30 + 10);
  sphere { <cos(A) * 3.2 * (0.85 + 0.15 * mod(I, 2)), 0.12, sin(A) * 1.3 - 1.2 - 0.4 * sin(A * 2)>, 0.12
    pigment { rgb <0.5 + 0.5 * cos(A), 0.5 + 0.5 * cos(A + 2.1), 0.5 + 0.5 * cos(A + 4.2)> }
    finish { phong 0.8 phong_size 80 reflection 0.15 } }
#end

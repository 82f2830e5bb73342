// samples/showcase.pov — prt's showcase: a cube environment map (skybox) mirrored by a chrome sphere, image-mapped and bump-mapped floor tiles, uv-mapped sphere and box, CSG on quadrics, glass, mirrors.
// Render: ./prt samples/showcase.pov    (writes showcase.png, 320x240 by default; try +W640 +H480 +A0.3,
//         and --texture-filter=mipmap to filter the minified floor tiles without anti-aliasing)
// Textures: samples/textures/*.png, made by samples/gen_textures.py (python3; shipped, so this
//           scene needs nothing else).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0.8, 3.4, -10.5> look_at <0, 1.1, 0.6> angle 48 }

// --- the environment: POV-Ray's skybox, a uv-mapped box with a 4x3 cube net, self-lit ---
box { -1, 1
  texture { uv_mapping pigment { image_map { png "textures/sky_cross.png" interpolate 2 } }
            finish { emission 1 ambient 0 diffuse 0 } }
  scale 300 hollow no_shadow }

// --- lights: the low sun of the sky map (behind, left), a cool fill from the front ---
light_source { <-36, 12, 48> color rgb <1.0, 0.8, 0.6> * 1.3 }
light_source { <7, 6, -9> color rgb <0.55, 0.65, 0.9> * 0.6 }
light_source { <-6, 9, -7> color rgb <1.0, 0.93, 0.82> * 0.45 shadowless }

// --- the stage: a round platform of image-mapped marble tiles with a bump map for the grout ---
cylinder { <0, -0.4, 0>, <0, 0, 0>, 7.5
  texture {
    pigment { image_map { png "textures/tiles.png" interpolate 2 } rotate x*90 scale 3 }
    normal { bump_map { png "textures/tiles_bump.png" interpolate 2 bump_size 1.2 } rotate x*90 scale 3 }
    finish { ambient 0.03 diffuse 0.7 specular 0.4 roughness 0.01 reflection { 0.02, 0.25 fresnel on } }
  }
  interior { ior 1.5 }
  translate z*1.5 }

// --- a chrome sphere: the cube environment map mirrored exactly as POV-Ray does ---
sphere { <-0.9, 1.25, 3.6>, 1.25
  pigment { rgb 0.02 } finish { ambient 0 diffuse 0.02 reflection 0.95 phong 0.9 phong_size 400 } }

// --- uv mapping: a banded planet on a sphere, a die on a box (POV's 4x3 box net) ---
sphere { 0, 0.8
  texture { uv_mapping pigment { image_map { png "textures/planet.png" interpolate 2 } }
            finish { ambient 0.02 diffuse 0.8 specular 0.3 roughness 0.05 } }
  rotate <-15, -60, 10> translate <2.6, 0.8, 3.2> }
box { -0.4, 0.4
  texture { uv_mapping pigment { image_map { png "textures/die.png" } }
            finish { ambient 0.05 diffuse 0.7 phong 0.6 phong_size 80 } }
  rotate <0, 28, 0> translate <2.75, 0.4, -0.9> }

// --- two mirror panels facing each other at the sides (nested reflections) ---
#declare Mirror = box { <-0.06, 0, -1.4>, <0.06, 3.4, 1.4>
  pigment { rgb 0.02 } finish { ambient 0 diffuse 0.02 reflection 0.93 specular 0.6 roughness 0.005 } }
object { Mirror rotate y*50 translate <-4.6, 0, 3.2> }
object { Mirror rotate y*-50 translate <4.6, 0, 3.2> }
#declare Frame = difference {
  box { <-0.12, -0.1, -1.5>, <0.12, 3.5, 1.5> } box { <-0.2, 0.02, -1.38>, <0.2, 3.38, 1.38> }
  pigment { rgb <0.75, 0.55, 0.2> } finish { metallic specular 0.8 roughness 0.01 reflection 0.4 }
}
object { Frame rotate y*50 translate <-4.6, 0, 3.2> }
object { Frame rotate y*-50 translate <4.6, 0, 3.2> }

// --- centre: a drilled "rounded cube" (box ∩ sphere − three cylinders) in lacquered red ---
intersection {
  box { -0.75, 0.75 }
  sphere { 0, 1.0 }
  cylinder { -x * 2, x * 2, 0.42 inverse }
  cylinder { -y * 2, y * 2, 0.42 inverse }
  cylinder { -z * 2, z * 2, 0.42 inverse }
  rotate <0, 35, 0> translate <0.6, 0.75, 1.1>
  pigment { rgb <0.75, 0.06, 0.05> } finish { ambient 0.05 diffuse 0.7 phong 0.9 phong_size 90 reflection { 0.04, 0.3 fresnel on } } interior { ior 1.5 }
}

// --- glass: a clear sphere (refraction), a glass cube tipped on its corner (TIR), a thin lens ---
#declare Glass = material {
  texture { pigment { rgbf <0.98, 0.99, 1.0, 0.97> }
            finish { ambient 0 diffuse 0 phong 0.9 phong_size 200 reflection { 0.03, 1 fresnel on } conserve_energy } }
  interior { ior 1.5 }
}
sphere { <-1.9, 0.85, -0.5>, 0.85 material { Glass } }
box { -0.5, 0.5 rotate <45, 0, 0> rotate <0, 0, 35.26> rotate y*20 translate <1.3, 0.866, -1.2>
  material { texture { pigment { rgbf <0.85, 0.95, 1.0, 0.95> }
                       finish { ambient 0 diffuse 0 phong 0.9 phong_size 200 reflection { 0.03, 1 fresnel on } conserve_energy } }
             interior { ior 1.6 fade_distance 1.5 fade_power 2 } } }
intersection {
  sphere { <0, 0, -1.6>, 1.8 } sphere { <0, 0, 1.6>, 1.8 }
  scale 0.45 rotate y*-30 translate <-0.2, 0.42, -2.3>
  material { Glass }
}

// --- a gold torus holding a mirror ball ---
torus { 0.45, 0.09 translate <-3.3, 0.09, 0.9> pigment { rgb <0.95, 0.7, 0.25> } finish { ambient 0 diffuse 0.4 metallic specular 0.9 roughness 0.008 reflection { 0.55 metallic } } }
sphere { <-3.3, 0.55, 0.9>, 0.42 pigment { rgb 0.03 } finish { ambient 0 diffuse 0.05 reflection 0.92 phong 0.8 phong_size 300 } }

// --- quadric vase: a hyperboloid of one sheet, hollowed and clipped ---
difference {
  intersection { quadric { <1, -0.18, 1>, <0, 0, 0>, <0, 0, 0>, -0.09 } plane { y, 1.6 } plane { -y, 0 } }
  intersection { quadric { <1, -0.18, 1>, <0, 0, 0>, <0, 0, 0>, -0.06 } plane { y, 1.7 } plane { -y, -0.08 } }
  scale 0.9 translate <-2.6, 0, 3.0>
  pigment { rgb <0.15, 0.55, 0.35> } finish { ambient 0.05 diffuse 0.6 phong 0.7 phong_size 60 reflection 0.08 }
}
// a cone-and-cylinder obelisk, and a paraboloid dish on a stem
union {
  cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.16 }
  cone { <0, 1.5, 0>, 0.16, <0, 1.85, 0>, 0 }
  translate <3.6, 0, 1.3> pigment { rgb <0.85, 0.82, 0.75> } finish { phong 0.5 }
}
union {
  difference {
    intersection { quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 } plane { y, 0.36 } }
    intersection { quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, -0.05 } plane { y, 0.5 } }
  }
  cylinder { <0, -0.6, 0>, <0, 0.06, 0>, 0.05 }
  disc { <0, -0.599, 0>, y, 0.3 }
  scale 1.2 translate <1.2, 0.72, 4.4>
  pigment { rgb <0.2, 0.35, 0.85> } finish { phong 0.6 specular 0.3 reflection 0.1 }
}
// small spheres scattered with a loop (SDL)
#for (I, 0, 11)
  #declare A = radians(I * 30 + 10);
  sphere { <cos(A) * 3.4 * (0.85 + 0.15 * mod(I, 2)), 0.12, sin(A) * 1.3 - 1.5 - 0.4 * sin(A * 2)>, 0.12
    pigment { rgb <0.5 + 0.5 * cos(A), 0.5 + 0.5 * cos(A + 2.1), 0.5 + 0.5 * cos(A + 4.2)> }
    finish { phong 0.8 phong_size 80 reflection 0.15 } }
#end

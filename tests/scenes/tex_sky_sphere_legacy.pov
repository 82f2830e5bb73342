// prt-test: +W160 +H120
// tex_sky_sphere_legacy: sky_sphere in a scene without #version 3.7 (POV-Ray's pre-3.7 sky_sphere blending), declared sky_sphere
global_settings { assumed_gamma 2.2 }
camera { location <0,1,-6> look_at <0,2,0> angle 60 }
light_source { <-5,10,-20> rgb 1 }
background { rgb <0.3,0.1,0.1> }
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <1,0.6,0.3>] [0.5 rgb <0.2,0.4,1>] [1 rgbf <0,0,0.3,0.5>] } }
  pigment { bozo turbulence 0.5 color_map { [0 rgbt <1,1,1,1>] [0.5 rgbt <1,1,1,1>] [1 rgbf <1,1,1,0.3>] } scale 0.3 }
}
sky_sphere { Sky rotate x*-10 }
sphere { <0,1,0>, 1 pigment { rgb 1 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }

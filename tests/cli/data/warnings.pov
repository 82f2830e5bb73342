// warnings.pov — modifiers without effect and objects out of reach (tests/cli/warnings.sh)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb 1 } sturm }
torus { 1, 0.2 sturm pigment { rgb 1 } }
triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> inverse pigment { rgb 1 } }
mesh { triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> } inverse }
mesh { triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> } inside_vector z inverse }
union { triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> } sphere { 0, 0.1 } inverse }
smooth_triangle { <-1, -1, 0>, z, <1, -1, 0>, z, <0, 1, 0>, z hollow }
sphere { 0, 1 hollow pigment { rgbt 1 } }
sphere { 0, 1 pigment { rgb 1 } interior { ior 1.5 } }
sphere { 0, 1 pigment { rgbt <1, 1, 1, 0.8> } interior { ior 1.5 } }
union { sphere { 0, 1 } box { 0, 1 } pigment { rgb 1 } interior { ior 1.3 fade_distance 2 } }
sphere { 0, 1 pigment { rgb 1 } finish { reflection { 0, 1 fresnel } } interior { ior 1.5 } }
sphere { 0, 1 pigment { rgb 1 } finish { reflection { 0, 1 fresnel } } interior { ior 1.5 fade_distance 1 } }
sphere { <0, 0, 1.6e7>, 5e6 pigment { rgb 1 } }
sphere { <0, 0, 1.2e7>, 5e6 pigment { rgb 1 } }
plane { z, 3e7 pigment { rgb 1 } }
union { sphere { 0, 1 } sphere { <3e7, 0, 0>, 1 } pigment { rgb 1 } }

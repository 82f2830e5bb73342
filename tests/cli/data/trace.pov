// trace.pov — the ray tree tests (tests/cli/trace.sh): a mirror ball on a floor, a glass ball
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 1, -5> look_at <0, 0.5, 0> }
light_source { <4, 6, -4> rgb 1 }
sphere { <-1, 0.5, 0>, 1
    pigment { rgb <1, 0.4, 0.3> }
    finish { phong 0.6 reflection 0.3 }
}
sphere { <1.4, 0.2, -0.5>, 0.7
    pigment { rgbt <1, 1, 1, 0.9> }
    finish { ambient 0 diffuse 0 }
    interior { ior 1.5 }
}
plane { y, -0.5 pigment { rgb 0.8 } }

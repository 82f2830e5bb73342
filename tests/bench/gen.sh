#!/bin/sh
# tests/bench/gen.sh — writes the benchmark scenes (.pov) into a directory (default tests/out/bench).
#
#   reflective.pov  100 reflective spheres (10 x 10) over a plane, two lights
#   glass.pov       25 glass spheres (ior 1.5, some hollow shells) over tiles, max_trace_level 10
#   loop100k.pov    a #while loop that places 100 000 small spheres (parse cost)
#   tiny.pov        one sphere and `#include "colors.inc"` (start-up cost)
# All use only foundation features (plain colours, quadric shapes, CSG, finishes, lights).
# Later issues add their scenes here: one function per scene, one line in `all`.

set -eu
dir=${1:-tests/out/bench}
mkdir -p "$dir"

gen_reflective() {
    cat <<'POV'
// bench: 100 reflective spheres over a plane
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 7, -14> look_at <0, 0, 0> angle 60 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <12, 10, -8> color rgb 0.4 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { rgb <0.6, 0.6, 0.55> } finish { reflection 0.2 } }
#declare I = 0;
#while (I < 100)
  sphere { <mod(I, 10) * 1.6 - 7.2, 0.6, div(I, 10) * 1.6 - 5>, 0.6
    pigment { rgb <0.3 + 0.07 * mod(I, 10), 0.3, 1 - 0.07 * div(I, 10)> }
    finish { reflection 0.6 phong 0.8 phong_size 60 } }
  #declare I = I + 1;
#end
POV
}

gen_glass() {
    cat <<'POV'
// bench: glass spheres, max_trace_level 10
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 5, -11> look_at <0, 0.6, 0> angle 55 }
light_source { <-8, 15, -10> color rgb 1 }
light_source { <10, 8, -6> color rgb 0.3 }
background { rgb <0.5, 0.6, 0.8> }
// floor tiles (a checkerboard made of boxes: no patterns in the foundation)
#declare X = -8;
#while (X < 8)
  #declare Z = -6;
  #while (Z < 8)
    box { <X, -0.1, Z>, <X + 1, 0, Z + 1>
      pigment { #if (mod(abs(X + Z), 2) = 0) rgb <0.9, 0.85, 0.7> #else rgb <0.2, 0.3, 0.5> #end } }
    #declare Z = Z + 1;
  #end
  #declare X = X + 1;
#end
#declare Glass = material {
  texture { pigment { rgbf <0.95, 1, 0.97, 0.95> } finish { phong 0.9 phong_size 120 reflection { 0.05, 1 fresnel on } conserve_energy } }
  interior { ior 1.5 fade_distance 4 fade_power 1 }
}
#declare I = 0;
#while (I < 25)
  #declare P = <mod(I, 5) * 2 - 4, 0.8, div(I, 5) * 2 - 3>;
  #if (mod(I, 3) = 0)
    difference { sphere { P, 0.8 } sphere { P, 0.7 } material { Glass } }
  #else
    sphere { P, 0.8 material { Glass } }
  #end
  #declare I = I + 1;
#end
POV
}

gen_loop100k() {
    cat <<'POV'
// bench: a #while loop that places 100 000 small spheres (50 x 40 x 50 grid)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <30, 40, -60> look_at <0, 0, 0> angle 50 }
light_source { <-50, 100, -80> color rgb 1 }
background { rgb <0.2, 0.2, 0.3> }
#declare I = 0;
#while (I < 100000)
  sphere { <mod(I, 50) - 24.5, mod(div(I, 50), 40) - 19.5, div(I, 2000) - 24.5>, 0.3
    pigment { rgb <mod(I, 50) / 50, mod(div(I, 50), 40) / 40, div(I, 2000) / 50> } }
  #declare I = I + 1;
#end
POV
}

gen_tiny() {
    cat <<'POV'
// bench: start-up cost — a tiny scene that includes colors.inc
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at 0 }
light_source { <5, 5, -5> color White }
sphere { 0, 1 pigment { color Red } }
POV
}

for s in reflective glass loop100k tiny; do
    "gen_$s" >"$dir/$s.pov"
done
echo "$dir"

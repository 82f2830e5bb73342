#!/bin/sh
# modifiers.sh — object modifiers measured against POV-Ray: object-level uv_mapping (the textures
# after it are uv-mapped, one before it is an error), layering over or of a texture_map (errors).
. "${srcdir:-.}/tests/cli/lib.sh"

head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare T1 = texture { pigment { rgb 1 } }
#declare T2 = texture { pigment { rgb x } }
#declare C = pigment { checker rgb 1 rgb 0 scale 0.1 }'
scene() { printf '%s\n%s\n' "$head" "$2" > "$1.pov"; }

# object-level uv_mapping renders as texture { uv_mapping ... } (byte-identical in POV-Ray too)
scene tex 'sphere { 0, 1 texture { uv_mapping pigment { C } } }'
scene obj 'sphere { 0, 1 uv_mapping pigment { C } }'
scene objtex 'sphere { 0, 1 uv_mapping texture { pigment { C } } }'
scene decl '#declare S = sphere { 0, 1 uv_mapping }
object { S pigment { C } }'
scene plain 'sphere { 0, 1 pigment { C } }'
for s in tex obj objtex decl plain; do
    run +W64 +H48 -q -o $s.ppm $s.pov
    expect_status 0 "render $s"
done
for s in obj objtex decl; do
    if cmp -s tex.ppm $s.ppm; then ok; else bad "$s: not the uv-mapped render"; fi
done
if cmp -s tex.ppm plain.ppm; then bad "uv_mapping changed nothing"; else ok; fi

# errors, with POV-Ray's meaning
scene e1 'sphere { 0, 1 pigment { C } uv_mapping }'
run +W8 +H6 -q e1.pov
expect_status 1 "uv_mapping after a pigment"
if head -n 1 err.txt | grep -qx 'e1.pov:8:29: error: uv_mapping must be given before the texture'; then ok; else
    bad "uv_mapping after a pigment: $(head -n 1 err.txt)"; fi
scene e2 'sphere { 0, 1 texture { T1 } texture { gradient x texture_map { [0 T1] [1 T2] } } }'
run +W8 +H6 -q e2.pov
if head -n 1 err.txt | grep -qx 'e2.pov:8:30: error: cannot layer a patterned texture over another'; then ok; else
    bad "map over a texture: $(head -n 1 err.txt)"; fi
scene e3 'sphere { 0, 1 texture { gradient x texture_map { [0 T1] [1 T2] } } texture { T1 } }'
run +W8 +H6 -q e3.pov
if head -n 1 err.txt | grep -qx 'e3.pov:8:68: error: cannot layer over a patterned texture'; then ok; else
    bad "texture over a map: $(head -n 1 err.txt)"; fi
scene e4 'box { 0, 1 texture { gradient x texture_map { [0 T1] [1 T2] } } finish { ambient 0.6 } }'
run +W8 +H6 -q e4.pov
if head -n 1 err.txt | grep -qx 'e4.pov:8:65: error: cannot layer over a patterned texture'; then ok; else
    bad "finish over a map: $(head -n 1 err.txt)"; fi
finish

#!/bin/sh
# rainbow_errors.sh — rainbow {} input errors and warnings: exact located texts, exit status, no
# image on an error (H44). POV-Ray 3.7 stops on an unknown keyword, an arc_angle or
# falloff_angle outside 0..360, an arc_angle below the falloff_angle, a zero direction or up
# vector and an up vector along the direction; prt also stops on a negative distance and warns
# where a rainbow does nothing, or where POV-Ray 3.7 mangles a rainbow identifier.
. "${srcdir:-.}/tests/cli/lib.sh"

hdr='camera { location <0, 1, -5> look_at <0, 1, 0> } light_source { <2, 5, -5> rgb 1 } sphere { <0, 1, 0>, 1 pigment { rgb 1 } }'
cm='color_map { [0 rgb x] [1 rgb z] }'

scene_case unknown_kw 1 "unknown_kw.pov:2:40: error: unexpected 'phong' in rainbow" \
    "rainbow { direction z angle 40 width 5 phong 1 $cm }"
scene_case arc_range 1 "arc_range.pov:2:50: error: rainbow arc_angle 400 is out of range: use 0 to 360 degrees" \
    "rainbow { direction z angle 40 width 5 arc_angle 400 $cm }"
scene_case falloff_range 1 "falloff_range.pov:2:54: error: rainbow falloff_angle -1 is out of range: use 0 to 360 degrees" \
    "rainbow { direction z angle 40 width 5 falloff_angle -1 $cm }"
scene_case arc_small 1 "arc_small.pov:2:1: error: rainbow arc_angle 90 is smaller than its falloff_angle 120" \
    "rainbow { direction z angle 40 width 5 arc_angle 90 falloff_angle 120 $cm }"
scene_case no_direction 1 "no_direction.pov:2:1: error: rainbow direction is <0, 0, 0>: it must point at the rainbow's centre" \
    "rainbow { angle 40 width 5 $cm }"
scene_case zero_up 1 "zero_up.pov:2:1: error: rainbow up vector is <0, 0, 0>: it must have a direction" \
    "rainbow { direction z up 0 angle 40 width 5 $cm }"
scene_case parallel 1 "parallel.pov:2:1: error: rainbow up and direction vectors are parallel" \
    "rainbow { direction -y angle 40 width 5 $cm }"
scene_case negative 1 "negative.pov:2:1: error: rainbow distance -4 is negative: it must be greater than 0" \
    "rainbow { direction z angle 40 width 5 distance -4 $cm }"
scene_case not_a_rainbow 1 "not_a_rainbow.pov:2:40: error: expected a rainbow identifier, not object" \
    "#declare S = sphere { 0, 1 } rainbow { S direction z angle 40 width 5 $cm }"
scene_case bad_map 1 "bad_map.pov:2:52: error: expected a [ ] entry in color_map" \
    "rainbow { direction z angle 40 width 5 color_map { 1 } }"
scene_case no_map 0 "no_map.pov:2:1: warning: rainbow without a color_map has no effect" \
    "rainbow { direction z angle 40 width 5 }"
scene_case no_width 0 "no_width.pov:2:1: warning: rainbow without a width has no effect" \
    "rainbow { direction z angle 40 $cm }"
scene_case ident 0 "ident.pov:2:99: warning: POV-Ray 3.7 converts a rainbow identifier's angle and width to radians once more: this rainbow is drawn as POV-Ray draws it (barely)" \
    "#declare R = rainbow { direction z angle 40 width 5 $cm } rainbow { R }"

# a declared rainbow that is only used as a value: no message; two rainbows and a jitter
scene_case declared 0 "" \
    "#declare R = rainbow { direction z angle 40 width 5 $cm } #declare A = array[1] { R } rainbow { direction z angle 30 width 5 jitter 0.05 $cm } rainbow { direction y angle 30 width 5 up z arc_angle 120 $cm }"

finish

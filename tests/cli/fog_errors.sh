#!/bin/sh
# fog_errors.sh — fog {} input errors and warnings: exact located texts, exit status, no image on
# an error (H31). POV-Ray 3.7 stops on an unknown keyword and warns on a bare distance, an
# unknown fog_type and a translate; prt also stops where POV-Ray would render garbage (a
# negative distance, a zero up vector) and warns where a fog silently does nothing.
. "${srcdir:-.}/tests/cli/lib.sh"

hdr='camera { location <0, 1, -5> look_at <0, 1, 0> } light_source { <2, 5, -5> rgb 1 } sphere { <0, 1, 0>, 1 pigment { rgb 1 } }'

scene_case unknown_kw 1 "unknown_kw.pov:2:26: error: unexpected 'phong' in fog" \
    'fog { distance 4 rgb 0.8 phong 1 }'
scene_case negative 1 "negative.pov:2:1: error: fog distance -4 is negative: it must be greater than 0" \
    'fog { distance -4 rgb 0.8 }'
scene_case zero_up 1 "zero_up.pov:2:1: error: fog up vector is <0, 0, 0>: it must have a direction" \
    'fog { fog_type 2 fog_alt 1 distance 4 rgb 0.8 up 0 }'
scene_case not_a_fog 1 "not_a_fog.pov:2:36: error: expected a fog identifier, not object" \
    '#declare S = sphere { 0, 1 } fog { S distance 4 }'
scene_case bad_type 0 "bad_type.pov:2:16: warning: unknown fog_type 3 (1 constant, 2 ground): rendered as constant fog" \
    'fog { fog_type 3 distance 4 rgb 0.8 }'
scene_case bare_float 0 "bare_float.pov:2:7: warning: should use the distance keyword" \
    'fog { 4 rgb 0.8 }'
scene_case translate 0 "translate.pov:2:26: warning: a fog's up vector can't be translated: translate ignored" \
    'fog { distance 4 rgb 0.8 translate y }'
scene_case no_distance 0 "no_distance.pov:2:1: warning: fog without a distance has no effect" \
    'fog { rgb 0.8 }'
scene_case ground_no_alt 0 "ground_no_alt.pov:2:1: warning: ground fog without fog_alt (0): no fog above fog_offset" \
    'fog { fog_type 2 distance 4 rgb 0.8 }'

# a declared fog is a value: used twice, modified by the second use, no message
scene_case declared 0 "" \
    '#declare F = fog { distance 4 rgb 0.8 } fog { F } fog { F fog_type 2 fog_alt 0.5 }'

finish

#!/bin/sh
# bicubic_errors.sh — bicubic_patch { } input errors and warnings with their exact located texts
# (missing or undefined type, wrong control point counts, bad points and uv_vectors; POV-Ray
# 3.7's warnings for old types and the old float syntax, prt's for inverse, clipped_by and very
# deep steps), and degenerate patches that must render without a crash.
. "${srcdir:-.}/tests/cli/lib.sh"

hdr='camera { location <1.5,1.5,-5> look_at <1.5,1.5,0> } light_source { <1,4,-3> rgb 1 }'
P15='<0,0,0>,<1,0,0>,<2,0,0>,<3,0,0>,<0,1,0>,<1,1,0>,<2,1,0>,<3,1,0>,<0,2,0>,<1,2,0>,<2,2,0>,<3,2,0>,<0,3,0>,<1,3,0>,<2,3,0>'
P16="$P15,<3,3,0>"

# ---- the whole text of one error (message, source line, carets) ----
hdr_scene notype "bicubic_patch { u_steps 2 $P16 }"
run notype.pov +W8 +H6 -q -o notype.png
expect_status 1 notype
want="notype.pov:2:1: error: bicubic_patch needs a type (type 0 or type 1)
  bicubic_patch { u_steps 2 $P16 }
  ^~~~~~~~~~~~~"
expect_err "$want" notype

# ---- type ----
fails type_neg '2:17: error: undefined bicubic patch type -1 (use type 0 or type 1)' \
    "bicubic_patch { type -1 $P16 }"
fails type_neg_old '2:17: error: undefined bicubic patch type -2 (use type 0 or type 1)' \
    "bicubic_patch { -2 3 3 $P16 }"
renders type_3 "2:17: warning: Patch type no longer supported. Using type 1." \
    "bicubic_patch { type 3 flatness 0.1 $P16 pigment { rgb 1 } }"
renders old_syntax "2:17: warning: Should use keywords for bicubic parameters." \
    "bicubic_patch { 1 3 3 $P16 pigment { rgb 1 } }"

# ---- control points ----
fails pts_15 '2:144: error: bicubic_patch needs 16 control points, but 15 are given' \
    "bicubic_patch { type 1 $P15 pigment { rgb 1 } }"
fails pts_0 '2:24: error: bicubic_patch needs 16 control points, but 0 are given' \
    'bicubic_patch { type 1 pigment { rgb 1 } }'
fails pts_1 '2:1: error: bicubic_patch needs 16 control points, but 1 is given' \
    'bicubic_patch { type 1 <0,0,0> }'
fails pts_17 '2:152: error: bicubic_patch takes 16 control points; this is a 17th' \
    "bicubic_patch { type 1 $P16,<4,4,4> }"
fails pts_string '2:24: error: bicubic_patch control point 1 must be a vector, not a string' \
    'bicubic_patch { type 1 "a" }'
fails pts_color '2:145: error: expected a vector, not a color' \
    "bicubic_patch { type 1 $P15, rgb 1 }"

# ---- uv_vectors ----
fails uv_3d '2:53: error: bicubic_patch: uv_vectors needs 4 2-D vectors, not a 3-D one' \
    "bicubic_patch { type 0 uv_vectors <0,0>,<1,0>,<1,1> $P16 }"
fails uv_string '2:41: error: bicubic_patch: uv_vectors needs 4 2-D vectors, not a string' \
    'bicubic_patch { type 0 uv_vectors <0,0> "a" }'

# ---- modifiers with no effect on a patch, very deep steps ----
renders inverse '2:170: warning: cannot invert a patch object: inverse has no effect on a bicubic_patch (it has no inside)' \
    "bicubic_patch { type 1 $P16 pigment { rgb 1 } inverse }"
renders clipped '2:1: warning: clipped_by has no effect on a bicubic_patch (POV-Ray 3.7 renders the whole patch)' \
    "bicubic_patch { type 1 $P16 pigment { rgb 1 } clipped_by { plane { x, 1 } } }"
renders deep '2:1: warning: bicubic_patch: u_steps/v_steps above 9 are rendered as 9' \
    "bicubic_patch { type 0 u_steps 12 v_steps 2 $P16 pigment { rgb 1 } }"

# ---- degenerate patches render without a crash (and without warnings) ----
renders all_equal '' \
    'bicubic_patch { type 1 flatness 0.1 u_steps 3 v_steps 3 #for (i, 1, 16) <1, 1, 0> #end pigment { rgb 1 } }'
renders all_equal0 '' \
    'bicubic_patch { type 0 u_steps 4 v_steps 4 #for (i, 1, 16) <1, 1, 0> #end pigment { rgb 1 } }'
renders line '' \
    'bicubic_patch { type 0 flatness 0.5 u_steps 2 v_steps 2 #for (i, 0, 15) <i/5, 1, 0> #end pigment { rgb 1 } }'
renders default_steps '' "bicubic_patch { type 0 $P16 pigment { rgb 1 } }"

# ---- --dump-graph shows the parameters and the number of flat pieces ----
hdr_scene dump "bicubic_patch { type 1 flatness 0.25 u_steps 2 v_steps 3 $P16 }"
run --dump-graph dump.pov
if grep -q '^ *bicubic_patch type 1 flatness 0.25 u_steps 2 v_steps 3 pieces 1 <0, 0, 0>' out.txt; then ok; else
    bad "--dump-graph: $(grep -i bicubic out.txt)"; fi
finish

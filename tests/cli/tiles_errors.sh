#!/bin/sh
# tiles_errors.sh — texture { tiles { TEXTURE tile2 TEXTURE } }: the exact texts of its errors
# (no first texture, no tile2, no texture after tile2 — POV-Ray 3.7 crashes there —, a stray
# item) and a good one rendering.
. "${srcdir:-.}/tests/cli/lib.sh"

# tiles_error BODY 'message' COLUMN CARETS (the caret line after its indent): t.pov with a texture T and plane { y, 0 texture { tiles { BODY } } }
tiles_error() {
    printf '#version 3.7;\n#declare T = texture { pigment { rgb 1 } }\nplane { y, 0 texture { tiles { %s } } }\n' "$1" > t.pov
    run t.pov +W8 +H6 -F -q
    expect_status 1 "tiles { $1 }"
    pad=$(printf '%*s' $(($3 + 1)) '')
    want="t.pov:3:$3: error: $2
  plane { y, 0 texture { tiles { $1 } } }
$pad$4"
    expect_err "$want" "tiles { $1 }"
}

tiles_error 'tile2 texture { T }' 'tiles needs a texture first (tiles { texture {...} tile2 texture {...} })' 24 \
    '^~~~~~~~~~~~~~~~~~~~~~~~~~~~~'
tiles_error 'texture { T }' 'expected tile2 and the second texture in tiles' 24 \
    '^~~~~~~~~~~~~~~~~~~~~~~'
tiles_error 'texture { T } tile2' 'tiles needs a texture after tile2' 46 \
    '^~~~~'
tiles_error 'texture { T } tile2 texture { T } 5' 'unexpected expression in tiles' 66 \
    '^'

printf '#version 3.7;\n#declare T = texture { pigment { rgb 1 } }\nplane { y, 0 texture { tiles { texture { T } tile2 T texture { pigment { rgbt <1, 0, 0, 0.5> } } } scale 2 } }\n' > ok.pov
run ok.pov +W8 +H6 -F
expect_status 0 "a good tiles texture"
if [ -s err.txt ] && grep -q 'error\|warning' err.txt; then bad "good tiles: $(cat err.txt)"; else ok; fi
finish

#!/bin/sh
# blob_errors.sh — blob { }: the exact texts of its errors (no component, degenerate cylinder,
# a foreign item in a component, a component after the modifiers) and warnings (zero strength,
# zero radius, component textures), and degenerate blobs that must render without crashing.
. "${srcdir:-.}/tests/cli/lib.sh"

# scene BODY: b.pov with a camera, a light and BODY on line 3
scene() {
    printf '#version 3.7;\ncamera { location -5*z look_at 0 } light_source { <5, 5, -5> rgb 1 }\n%s\n' \
        "$1" > b.pov
}

# carets COLUMN LENGTH: the marker line under a quoted source line (indented by 2)
carets() {
    printf '%*s^' $(($1 + 1)) ''
    i=1
    while [ $i -lt $2 ]; do printf '~'; i=$((i + 1)); done
}

# scene_error BODY 'message' COLUMN LENGTH (with -q: the message alone, no summary line)
scene_error() {
    scene "$1"
    run b.pov +W8 +H6 -F -q
    expect_status 1 "$1"
    want="b.pov:3:$3: error: $2
  $1
$(carets $3 $4)"
    expect_err "$want" "$1"
    expect_no_file b.png "$1"
}

# scene_warning BODY 'message' COLUMN LENGTH: renders, and the first warning is exactly that
scene_warning() {
    scene "$1"
    run b.pov +W8 +H6 -o b.png
    expect_status 0 "$1"
    grep -A2 ': warning: ' err.txt | head -n 3 > got.txt
    want="b.pov:3:$3: warning: $2
  $1
$(carets $3 $4)"
    if [ "$(cat got.txt)" = "$want" ]; then ok; else
        bad "$1: warning differs"
        echo "  expected: $want"
        echo "  got:      $(cat got.txt)"
    fi
    expect_file b.png "$1"
}

scene_error 'blob { threshold 0.5 pigment { rgb 1 } }' \
    'blob needs at least one component (sphere, cylinder or component)' 1 40
scene_error 'blob { cylinder { <1, 2, 3>, <1, 2, 3>, 1, 1 } }' \
    'degenerate cylinder component in blob: its end points are the same' 30 9
scene_error 'blob { sphere { 0, 1, 1 open } }' \
    "'open' cannot be used in a blob sphere component" 25 4
scene_error 'blob { cylinder { 0, y, 1, 1 hollow } }' \
    "'hollow' cannot be used in a blob cylinder component" 30 6
scene_error 'blob { sphere { 0, 1, 1 } pigment { rgb 1 } sphere { x, 1, 1 } }' \
    "'sphere' is not a modifier of blob" 45 18
scene_error 'blob { sphere { 0, 1 } }' \
    'expected a float before the end of the block' 22 1

scene_warning 'blob { threshold 0.5 sphere { 0, 1, 0 } sphere { x, 1, 1 } pigment { rgb 1 } }' \
    'blob component of strength 0 has no effect' 22 18
scene_warning 'blob { component 1, 0, x sphere { 0, 1, 1 } pigment { rgb 1 } }' \
    'blob component of radius 0 has no effect' 8 9
scene_warning 'blob { sphere { 0, 1, 1 pigment { rgb x } } sphere { x, 1, 1 texture { pigment { rgb y } } } }' \
    "blob component textures are not supported yet: the blob's own texture is used" 25 17

# --dump-graph: the components as read (old syntax, an ellipsoid, a cylinder's frame), sturm
printf '#version 3.7;\nblob { threshold 0.6 component 2, 1.5, <1, 2, 3> sphere { 0, 1, strength -1 scale <2, 1, 1> } cylinder { 0, 2*x, 0.5, 1 translate y } sturm pigment { rgb 1 } }\n' > d.pov
run --dump-graph d.pov
expect_status 0 "dump-graph"
want='blob threshold 0.6 [ sphere <1, 2, 3> radius 1.5 strength 2; sphere <0, 0, 0> radius 1 strength -1 xf [ 2 0 0 0; 0 1 0 0; 0 0 1 0 ]; cylinder len 2 radius 0.5 strength 1 xf [ 0 0 1 0; 0 1 0 1; -1 0 0 0 ] ] sturm'
if [ "$(grep '^blob' out.txt)" = "$want" ]; then ok; else
    bad "dump-graph: $(grep '^blob' out.txt)"; fi
if [ -s err.txt ]; then bad "dump-graph: messages: $(cat err.txt)"; else ok; fi

# degenerate blobs render (nothing, or something) and never crash
for body in \
    'blob { sphere { 0, 0, 1 } pigment { rgb 1 } }' \
    'blob { sphere { 0, 1, 0 } cylinder { 0, x, 1, 0 } pigment { rgb 1 } }' \
    'blob { threshold 0.5 sphere { 0, 1, -1 } pigment { rgb 1 } }' \
    'blob { threshold 0 sphere { 0, 1, 1 } pigment { rgb 1 } }' \
    'blob { threshold -1 sphere { 0, 1, -1 } cylinder { 0, x, 1, -2 } pigment { rgb 1 } }' \
    'blob { threshold 0.5 sphere { 0, 1e-6, 1 } cylinder { 0, 1e-9*x, 1, 1 } pigment { rgb 1 } }' \
    'blob { threshold 0.5 sphere { 0, 1, 1 scale <1, 0, 1> } sturm hierarchy off pigment { rgb 1 } }' \
    'blob { threshold 1e30 sphere { 0, 1, 1 } cylinder { -x, x, 1, 1e-300 } pigment { rgb 1 } }'
do
    scene "$body"
    run b.pov +W16 +H12 -q -o b.png
    expect_status 0 "degenerate: $body"
    expect_file b.png "degenerate: $body"
done

finish

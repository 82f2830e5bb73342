#!/bin/sh
# lathe_errors.sh — lathe and sor input: POV-Ray 3.7's point-count and point rules with their
# exact messages (located), the accepted forms (spline keywords, open, sturm) and degenerate
# outlines that must render without crashing.
. "${srcdir:-.}/tests/cli/lib.sh"

cam='camera { location <0,1,-4> look_at <0,0.5,0> } light_source { <2,3,-4> rgb 1 }'

# err NAME 'L:C: message' BODY: the scene (camera line, then BODY on line 2) fails with exit
# status 1 and that message as the first line of stderr
err() {
    printf '%s\n%s\n' "$cam" "$3" > "$1.pov"
    run "$1.pov" +W8 +H6 -q
    expect_status 1 "$1"
    want="$1.pov:$2"
    if [ "$(head -n 1 err.txt)" = "$want" ]; then ok; else
        bad "$1: first line of stderr"
        echo "  expected: $want"
        echo "  got:      $(head -n 1 err.txt)"
    fi
    expect_no_file "$1.png" "$1"
}

# good NAME BODY: renders (exit 0, an image, no crash) with nothing on stderr
good() {
    printf '%s\n%s\n' "$cam" "$2" > "$1.pov"
    run "$1.pov" +W24 +H18 -q -o "$1.png"
    expect_status 0 "$1"
    expect_file "$1.png" "$1"
    if [ -s err.txt ]; then bad "$1: stderr: $(cat err.txt)"; else ok; fi
}

# ---- point counts ----
err lin1 '2:9: error: Lathe with linear splines must have at least two points.' \
    'lathe { 1, <1,0> }'
err quad2 '2:26: error: Lathe with quadratic splines must have at least three points.' \
    'lathe { quadratic_spline 2, <1,0>, <1,1> }'
err cub3 '2:22: error: Lathe with cubic splines must have at least four points.' \
    'lathe { cubic_spline 3, <1,0>, <1,1>, <1,2> }'
err bez5 '2:23: error: Lathe with Bezier splines must have four points per segment.' \
    'lathe { bezier_spline 5, <1,0>, <1,1>, <1,2>, <1,3>, <1,4> }'
err bez0 '2:23: error: Lathe with Bezier splines must have four points per segment.' \
    'lathe { bezier_spline 0 }'
err linneg '2:9: error: Lathe with linear splines must have at least two points.' \
    'lathe { -3, <1,0>, <1,1> }'
err sor3 '2:7: error: Surface of revolution must have at least four points.' \
    'sor { 3, <1,0>, <1,1>, <1,2> }'

# ---- points ----
err lathe_negx '2:19: error: Incorrect point in lathe.' \
    'lathe { 3, <1,0>, <-1,1>, <1,2> }'
err sor_negx '2:10: error: Incorrect point in surface of revolution.' \
    'sor { 4, <-1,0>, <1,1>, <1,2>, <1,3> }'
err sor_down '2:24: error: Incorrect point in surface of revolution.' \
    'sor { 4, <1,0>, <1,1>, <1,1>, <1,3> }'
err sor_flat '2:1: error: Incorrect point in surface of revolution.' \
    'sor { 4, <1,0>, <1,1>, <1,2>, <1,1> }'
err lathe_short '2:25: error: expected a vector before the end of the block' \
    'lathe { 3, <1,0>, <1,1> }'
err lathe_uv3 '2:12: error: UV_Vector expected but vector or color expression found.' \
    'lathe { 2, <1,0,5>, <1,1> }'
err sor_uvcolor '2:31: error: UV_Vector expected but vector or color expression found.' \
    'sor { 4, <1,0>, <1,1>, <1,2>, rgb <1,1,1> }'
err sor_open_late "2:53: error: 'open' is not a modifier of sor" \
    'sor { 4, <1,0>, <1,1>, <1,2>, <1,3> pigment {rgb 1} open }'

# ---- accepted: end points with x < 0, sturm, open, every spline keyword ----
good lathe_ends 'lathe { 3, <-0.5,0>, <1,1>, <-0.2,2> pigment { rgb 1 } }'
good lathe_cub_ends 'lathe { cubic_spline 4, <-1,0>, <1,0.5>, <1,1.5>, <-1,2> sturm pigment { rgb 1 } }'
good lathe_quad 'lathe { quadratic_spline 3, <-1,0>, <1,0>, <0.5,1> pigment { rgb 1 } }'
good lathe_bez 'lathe { bezier_spline 4, <0,0>, <1,0>, <1,1>, <0,1> sturm pigment { rgb 1 } }'
good sor_first_high 'sor { 4, <1,3>, <1,1>, <1,2>, <1,3> pigment { rgb 1 } }'
good sor_open_sturm 'sor { 4, <1,0>, <1,1>, <1,2>, <1,3> open sturm pigment { rgb 1 } sturm }'
good lathe_float_point 'lathe { 3, 0, <1,0.5>, 1 pigment { rgb 1 } }'
good lathe_trunc 'lathe { 2.9, <1,0>, <1,1> pigment { rgb 1 } }'

# ---- degenerate outlines: never a crash ----
good lathe_negative 'lathe { 2, <-1,0>, <-1,1> pigment { rgb 1 } }'
good lathe_axis 'lathe { 3, <0,0>, <0,1>, <0,2> pigment { rgb 1 } }'
good lathe_repeat 'lathe { 4, <1,0>, <1,0>, <1,0>, <0.5,1> pigment { rgb 1 } }'
good lathe_point 'lathe { cubic_spline 4, <1,1>, <1,1>, <1,1>, <1,1> pigment { rgb 1 } }'
good lathe_flat 'lathe { 2, <0,0.5>, <2,0.5> pigment { rgb 1 } }'
good lathe_huge 'lathe { 3, <0,0>, <1e150,1e-150>, <0,1e150> pigment { rgb 1 } }'
good lathe_tiny 'lathe { cubic_spline 5, <0,0>, <1e-9,0>, <1e-9,1e-9>, <0,1e-9>, <0,0> pigment { rgb 1 } scale 1e8 }'
good sor_axis 'sor { 4, <0,0>, <0,1>, <0,2>, <0,3> pigment { rgb 1 } }'
good sor_huge 'sor { 4, <1e150,0>, <1e150,1>, <0,2>, <1,1e150> pigment { rgb 1 } }'
good sor_csg 'intersection { sor { 5, <0,0>, <1,0>, <0.2,1>, <1,1.5>, <0,2> } lathe { 2, <0,0.5>, <2,0.5> } pigment { rgb 1 } }'

# ---- --dump-graph: spline type, segment count, the points as given, open and sturm ----
printf '%s\n' 'lathe { quadratic_spline 4, <0,0>, <1,0>, <0.5,1>, <0,2> sturm }' \
    'sor { 4, <0,0>, <1,1>, <0.5,2>, <0,3> open }' 'lathe { bezier_spline 4, <0,0>, <1,0>, <1,1>, <0,1> }' \
    > dump.pov
run --dump-graph dump.pov
expect_status 0 "dump-graph"
for want in 'lathe quadratic_spline segments 2 [ <0,0> <1,0> <0.5,1> <0,2> ] sturm' \
        'sor segments 1 [ <0,0> <1,1> <0.5,2> <0,3> ] open' \
        'lathe bezier_spline segments 1 [ <0,0> <1,0> <1,1> <0,1> ]'; do
    if grep -qxF -- "$want" out.txt; then ok; else bad "dump-graph: no line '$want' in: $(cat out.txt)"; fi
done

finish

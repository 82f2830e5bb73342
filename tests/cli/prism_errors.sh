#!/bin/sh
# prism_errors.sh — prism { } input errors and warnings with their exact located texts (POV-Ray
# 3.7's messages for counts and unclosed outlines, prt's for bad points and heights), and
# degenerate prisms (zero height, collinear or coincident points, conic apex) that must render
# without a crash.
. "${srcdir:-.}/tests/cli/lib.sh"

hdr='camera { location <0,3,-4> look_at 0 } light_source { <1,4,-3> rgb 1 }'

# ---- counts (POV-Ray's texts) ----
fails lin_few '2:15: error: Prism with linear splines must have at least three points.' \
    'prism { 0, 1, 2, <0,0>, <1,0> }'
fails lin_negative '2:15: error: Prism with linear splines must have at least three points.' \
    'prism { 0, 1, -4, <0,0>, <1,0>, <1,1>, <0,0> }'
fails quad_few '2:32: error: Prism with quadratic splines must have at least five points.' \
    'prism { quadratic_spline 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,0> }'
fails cubic_few '2:28: error: Prism with cubic splines must have at least six points.' \
    'prism { cubic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,0>, <1,0> }'
fails bez_count '2:29: error: Prism with Bezier splines must have four points per segment.' \
    'prism { bezier_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> }'
fails bez_zero '2:29: error: Prism with Bezier splines must have four points per segment.' \
    'prism { bezier_spline 0, 1, 0 }'
fails huge_count '2:15: error: prism: invalid number of points 1e+12' \
    'prism { 0, 1, 1e12, <0,0>, <1,0>, <1,1>, <0,0> }'
fails short '2:1: error: prism: 5 points announced but only 4 given' \
    'prism { 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,0> }'

# ---- unclosed outlines: linear ones are closed, spline ones ignored (POV-Ray 3.7) ----
renders lin_unclosed '2:1: warning: Linear prism not closed. Closing it.' \
    'prism { 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,1> pigment { rgb 1 } }'
renders lin_second_unclosed '2:1: warning: Linear prism not closed. Closing it.' \
    'prism { 0, 1, 6, <0,0>, <1,0>, <1,1>, <0,0>, <2,2>, <3,2> pigment { rgb 1 } }'
renders bez_unclosed '2:1: warning: Prism not closed. Ignoring it.' \
    'prism { bezier_spline 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,1> pigment { rgb 1 } }'
# quadratic and cubic: POV-Ray warns, then its segment walk runs out of points
fails quad_unclosed '2:1: error: Too few points in prism.' \
    'prism { quadratic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,2> }'
hdr_scene quad_unclosed_w 'prism { quadratic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,2> }'
run quad_unclosed_w.pov +W8 +H6 -o quad_unclosed_w.png
expect_line 'quad_unclosed_w.pov:2:1: warning: Prism not closed. Ignoring it.' quad_unclosed_w
fails cubic_unclosed '2:1: error: Too few points in prism.' \
    'prism { cubic_spline 0, 1, 6, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,2>, <3,3> }'
fails cubic_coincident '2:1: error: Too few points in prism.' \
    'prism { cubic_spline 0, 1, 6, 0, 0, 0, 0, 0, 0 }'

# ---- bad points and heights ----
fails point_3d '2:18: error: prism point 1: expected a 2-D vector <x, z>, not a 3-component vector' \
    'prism { 0, 1, 4, <0,0,5>, <1,0>, <1,1>, <0,0> }'
fails point_string '2:18: error: prism point 1: expected a 2-D vector <x, z>, not a string' \
    'prism { 0, 1, 4, "a", <1,0>, <1,1>, <0,0> }'
fails point_nan '2:32: error: prism point 3 is not finite (NaN or infinity)' \
    'prism { 0, 1, 4, <0,0>, <1,0>, <sqrt(-1),1>, <0,0> }'
fails height_inf '2:12: error: prism height is not finite (NaN or infinity)' \
    'prism { 0, 1/0, 4, <0,0>, <1,0>, <1,1>, <0,0> }'
fails open_late "2:63: error: 'open' is not a modifier of prism" \
    'prism { 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,0> pigment { rgb 1 } open }'

# ---- degenerate but valid: renders, no crash, no warning ----
renders zero_height '' 'prism { 0.5, 0.5, 4, <0,0>, <1,0>, <1,1>, <0,0> pigment { rgb 1 } }'
renders collinear '' 'prism { 0, 1, 4, <0,0>, <1,0>, <2,0>, <0,0> pigment { rgb 1 } }'
renders coincident '' 'prism { linear_spline 0, 1, 4, 0, 0, 0, 0 pigment { rgb 1 } }'
renders conic_apex '' 'prism { conic_sweep 0, 0, 4, <0,0>, <1,0>, <1,1>, <0,0> pigment { rgb 1 } }'
renders conic_negative '' 'prism { conic_sweep -1, 1, 4, <0,0>, <1,0>, <1,1>, <0,0> pigment { rgb 1 } }'
renders float_points '' 'prism { 0, 1, 4, 0, <1,0>, <1,1>, 0 sturm pigment { rgb 1 } }'
renders heights_swapped '' 'prism { cubic_spline 1, -1, 8, <0,-1>, <-1,0>, <0,-1.3>, <1,0>, <0,0.6>, <-1,0>, <0,-1.3>, <1,0> sturm pigment { rgb 1 } }'
renders tiny '' 'prism { 0, 1e-9, 4, <0,0>, <1e-9,0>, <1e-9,1e-9>, <0,0> pigment { rgb 1 } scale 1e9 }'

finish

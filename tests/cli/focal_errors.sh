#!/bin/sh
# focal_errors.sh — focal blur's messages, exact texts: blur_samples below 1, too large, minimum
# above maximum; confidence and variance out of range (warnings, the value kept); no warning
# for a valid focal blur camera (old and new syntax); a focal blur render is the same bytes with
# 1 and 3 threads (H43, render/focal_blur.c).
. "${srcdir:-.}/tests/cli/lib.sh"

# scene_warn NAME 'scene text' 'exact warning line': renders (exit 0), that first line on
# stderr, no other warning; '' for none at all
scene_warn() {
    printf '%s\nsphere { z*5, 1 }\n' "$2" > "$1.pov"
    run "$1.pov" +W16 +H12 -o "$1.png"
    expect_status 0 "$1"
    if [ -n "$3" ] && [ "$(head -n 1 err.txt)" != "$3" ]; then
        bad "$1: first line differs"
        echo "  expected: $3"
        echo "  got:      $(head -n 1 err.txt)"
    else ok; fi
    if [ "$(grep -c 'warning\|error' err.txt)" -eq "$([ -n "$3" ] && echo 1 || echo 0)" ]; then ok; else
        bad "$1: other messages: $(grep 'warning\|error' err.txt)"; fi
    expect_file "$1.png" "$1" 16 12
}

first_line_error zero 'camera { aperture 1 blur_samples 0 }' \
    'zero.pov:1:34: error: blur_samples must be at least 1'
first_line_error frac 'camera { aperture 1 blur_samples 0.5 }' \
    'frac.pov:1:34: error: blur_samples must be at least 1'
first_line_error neg_old '#version 3.1;
camera { aperture 1 blur_samples -3 }' \
    'neg_old.pov:2:34: error: blur_samples must be at least 1'
first_line_error huge 'camera { aperture 1 blur_samples 1e7 }' \
    'huge.pov:1:34: error: blur_samples 1e+07 is too large (at most 999999)'
first_line_error huge_max 'camera { aperture 1 blur_samples 4, 2e6 }' \
    'huge_max.pov:1:37: error: blur_samples 2e+06 is too large (at most 999999)'
first_line_error minmax 'camera { aperture 1 blur_samples 20, 10 }' \
    'minmax.pov:1:38: error: blur_samples minimum 20 is larger than the maximum 10'

scene_warn conf 'camera { aperture 0.2 blur_samples 4 confidence 1 }' \
    'conf.pov:1:49: warning: confidence 1 is not between 0 and 1 (exclusive): keeping 0.9'
scene_warn var 'camera { aperture 0.2 blur_samples 4 variance 0.5 variance -1 }' \
    'var.pov:1:60: warning: variance -1 is not between 0 and 1: keeping 0.5'
scene_warn fine 'camera { location -z*2 aperture 0.2 blur_samples 2, 9 focal_point z*5 confidence 0.5 variance 0 }' ''
scene_warn fine_old '#version 3.1;
camera { location -z*2 focal_point z*5 aperture 0.2 blur_samples 9 }' ''

# the same bytes whatever the thread count (prt's lens jitter is seeded per sample position)
printf '#version 3.7;\ncamera { location <0,1,-4> look_at <0,0.5,0> aperture 0.5 blur_samples 5, 19 focal_point 0 }\n' > mt.pov
printf 'light_source { <2,4,-3> rgb 1 }\nplane { y, 0 pigment { checker rgb 1, rgb 0 } }\nsphere { <1,0.5,2>, 0.5 pigment { rgb x } }\n' >> mt.pov
run mt.pov +W48 +H36 +A0.1 +WT1 -o mt1.png -q
expect_status 0 "focal blur, 1 thread"
run mt.pov +W48 +H36 +A0.1 +WT3 -o mt3.png -q
expect_status 0 "focal blur, 3 threads"
if cmp -s mt1.png mt3.png; then ok; else bad "focal blur: 1 and 3 threads differ"; fi

finish

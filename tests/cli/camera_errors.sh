#!/bin/sh
# camera_errors.sh — the camera types' messages, exact texts: a bad cylinder type, negative
# spherical angles, spherical before #version 3.5, the perspective 180-degree limit (other
# types take any angle), mesh_camera not supported yet, the legacy cylinder warning; and the
# fisheye corners (no camera ray) through --trace-pixel and a render with +UA.
. "${srcdir:-.}/tests/cli/lib.sh"

first_line_error cyl5 'camera { cylinder 5 }' \
    'cyl5.pov:1:19: error: cylinder camera type must be 1, 2, 3 or 4'
first_line_error cyl0 'camera { cylinder 0.5 location 0 }' \
    'cyl0.pov:1:19: error: cylinder camera type must be 1, 2, 3 or 4'
first_line_error sph_h 'camera { spherical angle -10 }' \
    'sph_h.pov:1:26: error: camera horizontal angle must not be negative'
first_line_error sph_v 'camera { spherical angle 10, -10 }' \
    'sph_v.pov:1:30: error: camera vertical angle must not be negative'
first_line_error sph_old '#version 3.1;
camera { spherical }' \
    'sph_old.pov:2:10: error: the spherical camera needs #version 3.5 or later'
first_line_error neg 'camera { fisheye angle -5 }' \
    'neg.pov:1:18: error: camera angle must not be negative'
first_line_error persp 'camera { angle 180 }' \
    'persp.pov:1:10: error: camera angle must be smaller than 180 degrees'
first_line_error persp_old '#version 3.1;
camera { angle 190 }' \
    'persp_old.pov:2:10: error: camera angle must be smaller than 180 degrees'
first_line_error late 'camera { location <0,0,-5> fisheye }' \
    "late.pov:1:28: error: the camera type ('fisheye') must come before the other camera items"
first_line_error mesh 'camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } } }' \
    "mesh.pov:1:10: error: 'mesh_camera' camera is not supported yet"

# the other types take angles of 180 and more (#version 3.7 and 3.1)
for cam in 'fisheye angle 360' 'ultra_wide_angle angle 270' 'panoramic angle 200' \
           'cylinder 1 angle 360' 'cylinder 4 angle 180' 'spherical angle 360 180' 'omnimax angle 400'; do
    for v in 3.7 3.1; do
        case "$v $cam" in "3.1 spherical"*) continue ;; esac
        printf '#version %s;\ncamera { %s }\nsphere { 0, 1 }\n' "$v" "$cam" > wide.pov
        run wide.pov +W16 +H12 -o wide.png
        expect_status 0 "$cam (#version $v)"
        if [ -s err.txt ] && grep -q 'error\|warning' err.txt; then bad "$cam: $(cat err.txt)"; else ok; fi
    done
done

# #version < 3.5: an invalid cylinder type is a warning, the type unchanged
printf '#version 3.1;\ncamera { cylinder 2 cylinder 9 }\nsphere { 0, 1 }\n' > cyl9.pov
run cyl9.pov +W16 +H12 -o cyl9.png
expect_status 0 "legacy cylinder 9"
if [ "$(head -n 1 err.txt)" = "cyl9.pov:2:30: warning: cylinder camera type 9 is not 1 to 4: the camera type is unchanged" ]; then ok; else
    bad "legacy cylinder 9: $(head -n 1 err.txt)"; fi
run cyl9.pov --dump-graph
if grep -q '^camera cylinder 2 ' out.txt; then ok; else bad "legacy cylinder 9: $(grep '^camera' out.txt)"; fi

# a fisheye corner has no camera ray: --trace-pixel works, the pixel is transparent with +UA
printf '#version 3.7;\ncamera { fisheye angle 180 }\nbackground { rgb 1 }\nsphere { z*5, 1 }\n' > fish.pov
run --trace-pixel 0,0 +W16 +H12 fish.pov
expect_status 0 "--trace-pixel of a fisheye corner"
if [ "$(tail -n 1 out.txt)" = "no camera ray: the camera has none through this point (black, transmit 1)" ]; then ok; else
    bad "--trace-pixel of a fisheye corner: $(cat out.txt)"; fi
run --trace-pixel 8,6 +W16 +H12 fish.pov
expect_status 0 "--trace-pixel of the fisheye centre"
run fish.pov +W16 +H12 +UA -o fish.png -q
expect_status 0 "fisheye +UA"
expect_file fish.png "fisheye +UA" 16 12
if command -v oiiotool >/dev/null 2>&1; then
    # the corner black and fully transparent, the centre opaque
    alpha() {
        oiiotool fish.png --cut "1x1+$1+$2" --ch A -d uint8 -o a.png >/dev/null 2>&1 &&
            oiiotool --stats a.png 2>/dev/null | sed -n 's/.*Stats Max: *\([0-9]*\).*/\1/p'
    }
    if [ "$(alpha 0 0)" = 0 ] && [ "$(pixel fish.png 0 0)" = "0 0 0" ]; then ok; else
        bad "fisheye corner: alpha $(alpha 0 0), rgb $(pixel fish.png 0 0)"; fi
    if [ "$(alpha 8 6)" = 255 ]; then ok; else bad "fisheye centre: alpha $(alpha 8 6)"; fi
fi

finish

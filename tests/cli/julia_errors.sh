#!/bin/sh
# julia_errors.sh — julia_fractal { }: the exact texts of its errors (missing or bad parameter,
# a function quaternions do not take, a zero slice, a bad pwr, too many iterations), and the
# clamps and defaults POV-Ray applies (max_iteration >= 1, precision >= 1) and its undoing of
# inverse in the block, in --dump-graph.
. "${srcdir:-.}/tests/cli/lib.sh"

# scene ITEMS: writes s.pov with a julia_fractal whose items are ITEMS
scene() {
    printf '#version 3.7;\njulia_fractal { %s pigment { rgb 1 } }\n' "$1" > s.pov
}

# scene_error ITEMS 'message' COLUMN CARETS
scene_error() {
    scene "$1"
    run s.pov +W8 +H6 -F -q
    expect_status 1 "julia_fractal { $1 }"
    want="s.pov:2:$3: error: $2
  julia_fractal { $1 pigment { rgb 1 } }
$4"
    expect_err "$want" "julia_fractal { $1 }"
    expect_no_file s.png "julia_fractal { $1 }"
}

scene_error '' 'julia_fractal needs parameter <x, y, z, t> (a 4-D vector)' 18 \
    '                   ^~~~~~~~~~~~~~~~~'
scene_error '"a"' 'julia_fractal parameter <x, y, z, t> must be a 4-D vector, not a string' 17 \
    '                  ^~~'
scene_error '<1, 0, 0, 0> quaternion sin' 'Illegal function: quaternion only supports sqr and cube' 41 \
    '                                          ^~~'
scene_error '<1, 0, 0, 0> reciprocal' 'Illegal function: quaternion only supports sqr and cube' 30 \
    '                               ^~~~~~~~~~'
scene_error '<1, 0, 0, 0> pwr(1, 2)' 'Illegal function: quaternion only supports sqr and cube' 30 \
    '                               ^~~~~~~~~'
scene_error '<1, 0, 0, 0> hypercomplex pwr(2)' 'pwr in julia_fractal takes two floats, pwr(X, Y)' 43 \
    '                                            ^~~~~~'
scene_error '<1, 0, 0, 0> slice <0, 0, 0, 0>, 0' 'Slice vector is zero.' 36 \
    '                                     ^~~~~~~~~~~~'
scene_error '<1, 0, 0, 0> slice <1, 0, 0, 0>, 0' 'Slice t component is zero.' 36 \
    '                                     ^~~~~~~~~~~~'
scene_error '<1, 0, 0, 0> max_iteration 1e6' "julia_fractal max_iteration 1e+06 is more than prt's limit 100000" 44 \
    '                                             ^~~'

# POV-Ray's clamps and defaults; hypercomplex takes every function; the last one given counts
scene '<0.5, 0, 0, 0> hypercomplex sin max_iteration -3 precision 0.2 atanh'
run --dump-graph s.pov
expect_status 0 "julia_fractal clamps"
if grep -q '^ *julia_fractal c <0.5, 0, 0, 0> hypercomplex atanh max_iteration 1 precision 1 slice <0, 0, 0, 1>, 0 radius2 16 exit2 16' out.txt; then ok; else
    bad "--dump-graph clamps: $(grep -i julia out.txt)"; fi
scene '0.25 slice <0, 0, 3, 4>, 2'
run --dump-graph s.pov
if grep -q '^ *julia_fractal c <0.25, 0.25, 0.25, 0.25> quaternion sqr max_iteration 20 precision 20 slice <0, 0, 0.6, 0.8>, 2 radius2 2.25 exit2 2.25' out.txt; then ok; else
    bad "--dump-graph defaults: $(grep -i julia out.txt)"; fi
# inverse inside the block is undone (POV-Ray's set-up after the modifiers); on a copy it holds
printf 'julia_fractal { 0.1 inverse }\n#declare J = julia_fractal { 0.1 }\nobject { J inverse }\n' > s.pov
run --dump-graph s.pov
if [ "$(grep -c '^ *julia_fractal .* inverse$' out.txt)" = 1 ] && [ "$(grep -c '^ *julia_fractal' out.txt)" = 2 ]; then ok; else
    bad "--dump-graph inverse: $(grep -i julia out.txt)"; fi
finish

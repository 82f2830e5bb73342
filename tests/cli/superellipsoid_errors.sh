#!/bin/sh
# superellipsoid_errors.sh — superellipsoid { <E, N> }: the exact texts of its errors (missing,
# 3-D, colour, string exponents) and of the warning for exponents <= 0, which still render.
. "${srcdir:-.}/tests/cli/lib.sh"

# scene VALUE: writes s.pov with a superellipsoid whose first item is VALUE
scene() {
    printf '#version 3.7;\nsuperellipsoid { %s pigment { rgb 1 } }\n' "$1" > s.pov
}

# scene_error VALUE 'message' COLUMN CARETS (with -q: the message alone, no summary line)
scene_error() {
    scene "$1"
    run s.pov +W8 +H6 -F -q
    expect_status 1 "superellipsoid { $1 }"
    want="s.pov:2:$3: error: $2
  superellipsoid { $1 pigment { rgb 1 } }
$4"
    expect_err "$want" "superellipsoid { $1 }"
    expect_no_file s.png "superellipsoid { $1 }"
}

scene_error '' 'superellipsoid needs its exponents <E, N> first' 19 \
    '                    ^~~~~~~~~~~~~~~~~'
scene_error '<0.5, 0.5, 0.5>' 'superellipsoid exponents must be a 2-D vector <E, N>, not a 3-D one' 18 \
    '                   ^~~~~~~~~~~~~~~'
scene_error 'rgb 1' 'superellipsoid exponents must be a 2-D vector <E, N>, not a color' 18 \
    '                   ^~~~~'
scene_error '"a"' 'superellipsoid exponents must be a 2-D vector <E, N>, not a string' 18 \
    '                   ^~~'

# exponents <= 0: a warning, and the shape is rendered (as POV-Ray renders it)
scene '<0, 0.5>'
run s.pov +W8 +H6 -o s.png
expect_status 0 "superellipsoid { <0, 0.5> }"
grep -A2 ': warning: ' err.txt > got.txt
want='s.pov:2:18: warning: superellipsoid exponents should be greater than 0 (<0, 0.5>): rendered as POV-Ray does
  superellipsoid { <0, 0.5> pigment { rgb 1 } }
                   ^~~~~~~~'
if [ "$(cat got.txt)" = "$want" ]; then ok; else
    bad "warning for <0, 0.5> differs"; echo "  got: $(cat got.txt)"; fi
expect_file s.png "superellipsoid { <0, 0.5> }"
scene '<0.5, -1>'
run s.pov +W8 +H6 -F -q
expect_status 0 "superellipsoid { <0.5, -1> } -q"
if [ -s err.txt ]; then bad "-q: $(cat err.txt)"; else ok; fi

# one float gives both exponents; good exponents warn about nothing
scene '0.3'
run s.pov +W8 +H6 -F
expect_status 0 "superellipsoid { 0.3 }"
if grep -q warning err.txt; then bad "superellipsoid { 0.3 } warns: $(cat err.txt)"; else ok; fi
run --dump-graph s.pov
if grep -q '^ *superellipsoid e 0.3 n 0.3' out.txt; then ok; else
    bad "--dump-graph: $(grep -i super out.txt)"; fi
finish

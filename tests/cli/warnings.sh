#!/bin/sh
# warnings.sh — located warnings for modifiers that have no effect on their object (sturm on a
# non-torus, inverse or hollow on a patch object, an interior on an opaque object) and for
# objects beyond POV-Ray's 1e7 distance limit: exact texts, none for the objects that are fine,
# none with -q, the same with --trace-pixel.
. "${srcdir:-.}/tests/cli/lib.sh"

cp "$DATA/warnings.pov" "$DATA/sphere.pov" .
run +W8 +H6 -F warnings.pov
expect_status 0 "warnings"
grep ': warning: ' err.txt > got.txt
if diff -u "$DATA/warnings.txt" got.txt >diff.txt; then ok; else
    bad "the warnings differ from warnings.txt"; cat diff.txt; fi
# each one shows its source line and a caret
if [ "$(grep -c '^  *^' err.txt)" = "$(wc -l < got.txt)" ]; then ok; else bad "a warning without its caret"; fi
# the same warnings before a ray tree
run --trace-pixel 4,3 +W8 +H6 warnings.pov
expect_status 0 "--trace-pixel warnings"
grep ': warning: ' err.txt > got.txt
if diff -u "$DATA/warnings.txt" got.txt >/dev/null; then ok; else bad "--trace-pixel: other warnings"; fi
# -q silences them
run +W8 +H6 -F -q warnings.pov
expect_status 0 "warnings -q"
if [ -s err.txt ]; then bad "-q: $(cat err.txt)"; else ok; fi
# a plain scene has none
run +W8 +H6 -F sphere.pov
if grep -q warning err.txt; then bad "sphere.pov warns: $(cat err.txt)"; else ok; fi
finish

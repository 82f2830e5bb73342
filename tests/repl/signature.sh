#!/bin/sh
# signature.sh — prt --signature: the legend (exact text), raw ids in EXR, and the image against
# POV-Ray's render of a scene whose objects carry their signature colours as flat emission.
. "${srcdir:-.}/tests/repl/lib.sh"

"$PRT" --signature sig.png sig_flat.pov +W160 +H120 >out.txt 2>err.txt
rc=$?
expect_status 0 "--signature"
expect_out 'signature of sig_flat.pov, 160x120, written to sig.png
colour     id  object          location                       pixels
#000000     0  background      -                              960
#e6194b     1  plane           sig_flat.pov:7:1               12427
#3cb44b     2  sphere          sig_flat.pov:8:1               787
#ffe119     3  box             sig_flat.pov:9:1               1187
#0082c8     4  cylinder        sig_flat.pov:10:1              984
#f58230     5  difference      sig_flat.pov:11:1              682
#911eb4     6  torus           sig_flat.pov:16:1              1125
#46f0f0     7  cone            sig_flat.pov:17:1              665
#f032e6     8  union           sig_flat.pov:18:1              383' "--signature legend"
expect_err '' "--signature: no messages"

"$PRT" --signature=ids.exr sig_flat.pov +W32 +H24 >out.txt 2>err.txt
rc=$?
expect_status 0 "--signature=ids.exr"
if head -1 out.txt | grep -q 'raw ids: 0 = background, k = object k'; then ok; else bad "exr legend"; fi
if command -v oiiotool >/dev/null 2>&1; then
    # the centre pixel sees the box (object 3)
    oiiotool ids.exr --cut 1x1+16+14 -o ids1.exr 2>/dev/null
    v=$(oiiotool --stats ids1.exr 2>/dev/null | sed -n 's/.*Stats Max: *\([0-9.]*\).*/\1/p' | head -1)
    case $v in 3|3.0*) ok ;; *) bad "exr id at the centre is '$v', expected 3" ;; esac
fi

"$PRT" --signature >out.txt 2>err.txt
rc=$?
expect_status 2 "--signature without a file"
expect_err 'prt: --signature needs a file name' "--signature without a file"
"$PRT" --signature s.png >out.txt 2>err.txt
rc=$?
expect_status 2 "--signature without a scene"
expect_err "prt: no scene file given (try 'prt --help')" "--signature without a scene (cli_parse_args)"
"$PRT" --signature s.png --signature-format=tiff sig_flat.pov >out.txt 2>err.txt
rc=$?
expect_status 2 "bad --signature-format"
expect_err "prt: --signature-format must be png or exr, not 'tiff'" "bad --signature-format"

# against POV-Ray: the flat-colour render is the signature (no pixel differs)
if command -v povray >/dev/null 2>&1 && command -v idiff >/dev/null 2>&1; then
    "$PRT" --signature sig.png sig_flat.pov +W320 +H240 >/dev/null 2>&1
    povray +Isig_flat.pov +Opov.png +W320 +H240 -D -V -A >/dev/null 2>&1
    if idiff -fail 0.004 -failpercent 0.1 pov.png sig.png >idiff.txt 2>&1; then ok
    else bad "signature differs from POV-Ray's flat render"; cat idiff.txt; fi
fi

# prt compare --signature: prt's geometry written back flat for POV-Ray
if command -v povray >/dev/null 2>&1; then
    "$PRT" compare --signature sig_flat.pov +W160 +H120 >out.txt 2>err.txt
    rc=$?
    expect_status 0 "compare --signature"
    expect_out 'signature: 0 of 19200 pixels differ (0.000 %), 0 away from object edges (0.000 %)
result PASS' "compare --signature"
    # a povray that moves the first sphere: the comparison fails and names the objects
    cp "$DATA/shift_povray.sh" . && chmod +x shift_povray.sh
    "$PRT" compare --signature sig_flat.pov +W160 +H120 --povray ./shift_povray.sh >out.txt 2>err.txt
    rc=$?
    expect_status 1 "compare --signature against a shifted sphere"
    if grep -q '^  object 2 sphere sig_flat.pov:8:1: prt 787 pixels, povray' out.txt &&
       grep -q '^result FAIL' out.txt; then ok; else bad "shifted sphere not reported"; cat out.txt; fi
fi

finish

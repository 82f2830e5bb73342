#!/bin/sh
# errors.sh — failed runs: scene errors exit 1 and never leave a (half-written) image or a
# temporary, an old image survives a failed render, write errors, interrupts, the dump modes.
. "${srcdir:-.}/tests/cli/lib.sh"

cp "$DATA/broken.pov" "$DATA/syntax.pov" "$DATA/sphere.pov" .

# a scene error: exit status 1, a file:line:col message, no image, no temporary
run broken.pov +W16 +H12
expect_status 1 "scene error"
if grep -q '^broken\.pov:[0-9]*:[0-9]*: error: ' err.txt; then ok; else
    bad "scene error: no 'broken.pov:L:C: error:' message in: $(cat err.txt)"; fi
if [ "$(tail -n 1 err.txt)" = "prt: 1 error(s), nothing rendered" ]; then ok; else
    bad "scene error: last line '$(tail -n 1 err.txt)'"; fi
expect_no_file broken.png "scene error"
no_temporaries "scene error"
run syntax.pov +W16 +H12 -q
expect_status 1 "syntax error"
if grep -q '^syntax\.pov:[0-9]*:[0-9]*: error: ' err.txt; then ok; else
    bad "syntax error: no message with -q: $(cat err.txt)"; fi
expect_no_file syntax.png "syntax error"

# an existing image is left untouched when the render fails
printf 'old contents' > broken.png
run broken.pov +W16 +H12 -q
expect_status 1 "scene error over an old image"
if [ "$(cat broken.png)" = "old contents" ]; then ok; else bad "old image was overwritten"; fi
no_temporaries "scene error over an old image"

# write errors: exit status 1, the reason, no temporary
run sphere.pov +W16 +H12 -q -o nodir/x.png
expect_status 1 "missing output directory"
expect_err "prt: cannot write 'nodir/x.png': No such file or directory" "missing output directory"
run sphere.pov +W16 +H12 -q -o x.unknownformat
expect_status 0 "unknown extension gets .png"
expect_file x.unknownformat.png "unknown extension gets .png"
if [ "$(id -u)" != 0 ]; then
    mkdir ro && chmod 555 ro
    run sphere.pov +W16 +H12 -q -o ro/x.png
    expect_status 1 "read-only directory"
    expect_err "prt: cannot write 'ro/x.png': Permission denied" "read-only directory"
    chmod 755 ro
fi
no_temporaries "write errors"

# an interrupt during the render: exit status 130, no image, no temporary
"$PRT" sphere.pov +W3000 +H3000 +A0.0 +R4 -q -o big.png >out.txt 2>err.txt &
pid=$!
sleep 1
kill -INT $pid 2>/dev/null
wait $pid
rc=$?
if [ $rc -eq 130 ]; then
    ok
    expect_err "prt: interrupted" "interrupt"
    expect_no_file big.png "interrupt"
elif [ $rc -eq 0 ]; then
    ok   # finished before the signal came: then the image must be complete
    expect_file big.png "interrupt after the end"
else
    bad "interrupt: exit status $rc"
fi
rm -f big.png
no_temporaries "interrupt"

# the dump modes write to stdout and exit 0, or 1 on errors
for m in --dump-tokens --dump-ast --dump-graph; do
    run sphere.pov $m
    expect_status 0 "$m"
    if [ -s out.txt ]; then ok; else bad "$m: nothing on stdout"; fi
    expect_no_file sphere.png "$m renders nothing"
done
run syntax.pov --dump-ast
expect_status 1 "--dump-ast of a syntax error"
run nosuch.pov --dump-tokens
expect_status 1 "--dump-tokens of a missing file"
expect_err "prt: cannot read scene file 'nosuch.pov': No such file or directory" "--dump-tokens of a missing file"

finish

#!/bin/sh
# compare.sh — prt compare: the exact output format scripts parse, --keep, --diff, PASS/FAIL
# and its exit status, and the renderer-failure path (exit status 2 with the output shown).
. "${srcdir:-.}/tests/cli/lib.sh"
if ! command -v povray >/dev/null 2>&1; then
    echo "SKIP: povray is not installed"
    exit 77
fi
need_oiiotool

cp "$DATA/sphere.pov" "$DATA/broken.pov" .

run compare sphere.pov +W64 +H48 --keep kept --diff heat.png
case $rc in 0|1) ok ;; *) bad "compare: exit status $rc"; cat err.txt ;; esac
if [ "$(wc -l < out.txt)" -eq 6 ]; then ok; else bad "compare: $(wc -l < out.txt) lines, expected 6"; cat out.txt; fi
line() { sed -n "$1p" out.txt; }
num='[0-9][0-9]*\.[0-9]'
if line 1 | grep -q -e "^psnr $num\{2\} dB\$" -e '^psnr inf dB$'; then ok; else bad "psnr line: '$(line 1)'"; fi
if line 2 | grep -q "^rms $num\{4\}\$"; then ok; else bad "rms line: '$(line 2)'"; fi
if line 3 | grep -q "^max $num\{4\}\$"; then ok; else bad "max line: '$(line 3)'"; fi
if line 4 | grep -q "^off $num\{4\} ([0-9]* of 3072 pixels > 0\.04)\$"; then ok; else bad "off line: '$(line 4)'"; fi
if line 5 | grep -q "^time povray $num\{3\} s  prt $num\{3\} s  ratio $num\{3\}\$"; then ok; else
    bad "time line: '$(line 5)'"; fi
if line 6 | grep -q -e '^result PASS$' -e '^result FAIL$'; then ok; else bad "result line: '$(line 6)'"; fi
if [ $rc -eq 0 ] && [ "$(line 6)" = "result PASS" ]; then ok
elif [ $rc -eq 1 ] && [ "$(line 6)" = "result FAIL" ]; then ok
else bad "exit status $rc does not go with '$(line 6)'"; fi
expect_image kept/povray.png "64x48 3 png" "--keep povray.png"
expect_image kept/prt.png "64x48 3 png" "--keep prt.png"
expect_image heat.png "64x48 3 png" "--diff"
expect_no_file sphere.png "compare writes no scene.png"

# the thresholds decide: an impossible PSNR fails unless the images are identical
run compare sphere.pov +W32 +H24 --min-psnr 1000000
if [ "$(sed -n 1p out.txt)" = "psnr inf dB" ]; then want=0; res=PASS; else want=1; res=FAIL; fi
expect_status $want "--min-psnr 1000000"
if [ "$(sed -n 6p out.txt)" = "result $res" ]; then ok; else bad "--min-psnr: '$(sed -n 6p out.txt)'"; fi
# ... and a PSNR of minus infinity with any fraction off passes
run compare sphere.pov +W32 +H24 --min-psnr -1000 --max-off 1
expect_status 0 "--min-psnr -1000 --max-off 1"
if [ "$(sed -n 6p out.txt)" = "result PASS" ]; then ok; else bad "lenient thresholds: '$(sed -n 6p out.txt)'"; fi

# a scene error: POV-Ray fails first; exit status 2 and its output is shown
run compare broken.pov +W32 +H24
expect_status 2 "compare of a broken scene"
if grep -q '^prt: povray failed (exit status 1)$' err.txt; then ok; else bad "broken scene: $(cat err.txt)"; fi
if grep -q '^---- povray output ----$' err.txt; then ok; else bad "broken scene: povray's output not shown"; fi
if [ -s out.txt ]; then bad "broken scene: metrics printed"; else ok; fi

# no POV-Ray program
run compare sphere.pov +W32 +H24 --povray /nonexistent/povray
expect_status 2 "--povray missing"
if grep -q "^cannot run '/nonexistent/povray': No such file or directory\$" err.txt; then ok; else
    bad "--povray missing: $(cat err.txt)"; fi

# nothing is left in the temporary directory (a private one: other tests run compare meanwhile)
mkdir -p "$WORK/tmp"
(TMPDIR=$WORK/tmp; export TMPDIR; run compare sphere.pov +W16 +H12)
if [ -z "$(ls -A "$WORK/tmp")" ]; then ok; else bad "compare left a temporary directory: $(ls -A "$WORK/tmp")"; fi

finish

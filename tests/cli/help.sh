#!/bin/sh
# help.sh — --help, -h, the POV-Ray help switches and --version: text on stdout, exit status 0.
. "${srcdir:-.}/tests/cli/lib.sh"

for a in --help -h +H -? ; do
    run $a
    expect_status 0 "prt $a"
    if head -n 1 out.txt | grep -q '^Usage: prt \[OPTION\]\.\.\. SCENE\.pov'; then ok; else
        bad "prt $a: no usage line"; fi
    if [ -s err.txt ]; then bad "prt $a: wrote to stderr"; else ok; fi
done
# every option the help promises is named in it
for w in +I +O +W +H +A +AM +R +J +L +D +FN +UA +WT +V --output --width --height --threads \
         --quiet --stats --dump-tokens --dump-ast --dump-graph --include-dir --version \
         --diff --min-psnr --max-off --keep --povray --trace-pixel --json --texture-filter \
         +K +KFI +KFF +KI +KF +SF +EF +KC Clock= Initial_Frame= Final_Frame= Initial_Clock= \
         Final_Clock= Subset_Start_Frame= Subset_End_Frame= Cyclic_Animation= Frame_Step=; do
    if grep -q -e "$w" out.txt; then ok; else bad "--help does not mention $w"; fi
done
# help wins over a scene and other options, wherever it stands
run "$DATA/sphere.pov" +W10 --help
expect_status 0 "--help after a scene"
if grep -q '^Usage: prt' out.txt; then ok; else bad "--help after a scene: no usage"; fi
expect_no_file sphere.png "--help renders nothing"

run --version
expect_status 0 "--version"
if grep -q '^prt [0-9][0-9.]* (POV-Ray 3.7 scene language)$' out.txt; then ok; else
    bad "--version: got '$(cat out.txt)'"; fi

finish

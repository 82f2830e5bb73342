#!/bin/sh
# output.sh — where the image goes and in which format: POV-Ray's naming rules, -o/+O with
# several formats, +F types, +UA, -F, partial renders, include paths, the summary.
. "${srcdir:-.}/tests/cli/lib.sh"
need_oiiotool

S=$DATA/sphere.pov

# prt scene.pov writes scene.png in the current directory (not beside the scene)
run "$S" +W32 +H24
expect_status 0 "default output"
expect_image sphere.png "32x24 3 png" "default output"
# the summary, like POV-Ray's statistics, on stderr
for w in "Parse Time:" "Build Time:" "Trace Time:" "Total Time:" "Camera Rays:" "Shadow Rays:" \
         "Total Rays:" "Image Resolution 32 x 24, written to sphere.png"; do
    if grep -q "$w" err.txt; then ok; else bad "summary has no '$w'"; fi
done
if grep -q "Left Out:" err.txt; then bad "summary says Left Out: without --stats"; else ok; fi
if [ -s out.txt ]; then bad "render wrote to stdout"; else ok; fi
rm -f sphere.png

# --stats adds what was left out; -q prints nothing at all
run "$S" +W32 +H24 --stats
if grep -q "^Left Out: " err.txt; then ok; else bad "--stats: no Left Out line"; fi
run "$S" +W32 +H24 -q
expect_status 0 "-q"
if [ -s err.txt ]; then bad "-q: stderr not empty: $(cat err.txt)"; else ok; fi
run "$S" +W32 +H24 --quiet
if [ -s err.txt ]; then bad "--quiet: stderr not empty"; else ok; fi
rm -f sphere.png

# the scene named with +I, and without its .pov extension
run "+I$S" +W16 +H12 -q
expect_image sphere.png "16x12 3 png" "+I"
rm -f sphere.png
run "${S%.pov}" +W16 +H12 -q
expect_image sphere.png "16x12 3 png" "scene without .pov"
rm -f sphere.png

# formats by extension: -o, --output, +O
run "$S" +W16 +H12 -q -o a.png;          expect_image a.png "16x12 3 png" "-o a.png"
run "$S" +W16 +H12 -q --output b.tga;    expect_image b.tga "16x12 3 targa" "--output b.tga"
run "$S" +W16 +H12 -q --output=c.ppm;    expect_image c.ppm "16x12 3 pnm" "--output=c.ppm"
run "$S" +W16 +H12 -q +Od.exr;           expect_image d.exr "16x12 3 openexr" "+Od.exr"
run "$S" +W16 +H12 -q -o e.tif;          expect_image e.tif "16x12 3 tiff" "-o e.tif"
# options may come before the scene; GNU -W/-H take a separate value
run -W 20 -H 10 -q -o f.png "$S";        expect_image f.png "20x10 3 png" "-W 20 -H 10"
run --width=22 --height=11 -q -o g.png "$S"; expect_image g.png "22x11 3 png" "--width="
# +F types, and POV-Ray's extension rules: +O without an extension gets the type's;
# a name whose extension is another type's gets the type's appended
run "$S" +W16 +H12 -q +FT;               expect_image sphere.tga "16x12 3 targa" "+FT"
run "$S" +W16 +H12 -q +FP;               expect_image sphere.ppm "16x12 3 pnm" "+FP"
run "$S" +W16 +H12 -q +FE;               expect_image sphere.exr "16x12 3 openexr" "+FE"
run "$S" +W16 +H12 -q +FN8;              expect_image sphere.png "16x12 3 png" "+FN8"
run "$S" +W16 +H12 -q +Onoext;           expect_image noext.png "16x12 3 png" "+Onoext"
run "$S" +W16 +H12 -q +FT +Onoext2;      expect_image noext2.tga "16x12 3 targa" "+FT +Onoext2"
run "$S" +W16 +H12 -q +FT +Omixed.png;   expect_image mixed.png.tga "16x12 3 targa" "+FT +Omixed.png"
run "$S" +W16 +H12 -q +FN +Osame.png;    expect_image same.png "16x12 3 png" "+FN +Osame.png"
# +O naming a directory: the default name inside it
mkdir -p outdir
run "$S" +W16 +H12 -q +Ooutdir/;         expect_image outdir/sphere.png "16x12 3 png" "+Odir/"
run "$S" +W16 +H12 -q -o outdir +FT;     expect_image outdir/sphere.tga "16x12 3 targa" "-o dir"
# -F with a type turns file output off (POV-Ray: the type is for later)
run "$S" +W16 +H12 -q -o off.tga -FT;    expect_no_file off.tga "-FT"

# alpha: RGBA with +UA (PNG, TGA, EXR), RGB without; formats without alpha drop it
run "$S" +W16 +H12 -q +UA -o alpha.png;  expect_image alpha.png "16x12 4 png" "+UA png"
run "$S" +W16 +H12 -q +UA -o alpha.tga;  expect_image alpha.tga "16x12 4 targa" "+UA tga"
run "$S" +W16 +H12 -q +UA -o alpha.exr;  expect_image alpha.exr "16x12 4 openexr" "+UA exr"
run "$S" +W16 +H12 -q +UA -o alpha.ppm;  expect_image alpha.ppm "16x12 3 pnm" "+UA ppm"
run "$S" +W16 +H12 -q +UA -UA -o noalpha.png; expect_image noalpha.png "16x12 3 png" "-UA"

# -F: no file at all
rm -f sphere.png
run "$S" +W16 +H12 -q -F
expect_status 0 "-F"
expect_no_file sphere.png "-F"

# accepted and ignored: display, quality, streams, bounding, pause, verbose off (+KI +KF
# without frames: one image; animations are tests/cli/animation.sh)
run "$S" +W16 +H12 -q +D -D +Q9 +GA -GS +GAlog.txt +MB25 -P -X +V -V +KI0 +KF1 \
    -c +WL0 +MV3.7 +AG2.5 -o ign.png
expect_status 0 "ignored options"
expect_image ign.png "16x12 3 png" "ignored options"
# +HI (include header) is accepted with a warning
run "$S" +W16 +H12 -q +HIheader.inc -o hi.png
expect_status 0 "+HI"
expect_err "prt: warning: option '+HIheader.inc' (include header) is not supported, ignored" "+HI"
# the POV-Ray anti-aliasing and thread options are taken
run "$S" +W16 +H12 -q +A0.1 +AM2 +R2 +J0.5 +WT2 -o aa.png
expect_status 0 "+A +AM +R +J +WT"
expect_image aa.png "16x12 3 png" "+A +AM +R +J +WT"
run "$S" +W16 +H12 -q -A -J --threads 1 -o noaa.png
expect_image noaa.png "16x12 3 png" "-A -J --threads"

# partial render: the full image size, only the region traced, the rest black
run "$S" +W40 +H40 -q +SR11 +ER20 +SC0.25 +EC0.5 -o part.png
expect_image part.png "40x40 3 png" "partial render"
px=$(pixel part.png 2 2)
if [ "$px" = "0 0 0" ]; then ok; else bad "partial render: outside pixel is '$px'"; fi

# include paths: +L, -I, --include-dir, Library_Path=, $POVINC; missing: a scene error
U=$DATA/uses_include.pov
for inc in "+L$DATA/incdir" "--include-dir=$DATA/incdir" "Library_Path=$DATA/incdir"; do
    run "$U" +W8 +H6 -q "$inc" -o inc.png
    expect_status 0 "include path $inc"
    rm -f inc.png
done
run "$U" +W8 +H6 -q -I "$DATA/incdir" -o inc.png
expect_status 0 "include path -I DIR"
POVINC=$DATA/incdir "$PRT" "$U" +W8 +H6 -q -o inc.png >out.txt 2>err.txt
rc=$?
expect_status 0 "include path POVINC"
rm -f inc.png
run "$U" +W8 +H6 -q -o inc.png
expect_status 1 "include file not found"
expect_no_file inc.png "include file not found"

finish

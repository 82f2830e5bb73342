#!/bin/sh
# trace.sh — prt --trace-pixel: the exact text of small ray trees (golden files), valid JSON with
# the same tree, the traced colour equal to the rendered pixel, usage errors.
. "${srcdir:-.}/tests/cli/lib.sh"

cp "$DATA/trace.pov" "$DATA/sphere.pov" .
# golden text: a mirror ball pixel (reflected ray to the background) and a floor pixel in the
# ball's shadow (shadow ray blocked), with source locations
for p in 20,22 10,34; do
    run --trace-pixel $p +W64 +H48 trace.pov
    expect_status 0 "--trace-pixel $p"
    f=$(echo $p | tr , _)
    if diff -u "$DATA/trace_$f.txt" out.txt >diff.txt; then ok; else
        bad "--trace-pixel $p: the tree differs from trace_$f.txt"; cat diff.txt; fi
    if [ -s err.txt ]; then bad "--trace-pixel $p: wrote to stderr: $(cat err.txt)"; else ok; fi
done

# JSON: valid, the same tree as the text, and (for a few pixels) the colour the render writes
if command -v python3 >/dev/null 2>&1; then
    run --trace-pixel 20,22 +W64 +H48 --json trace.pov
    expect_status 0 "--json"
    if python3 -m json.tool out.txt >/dev/null 2>&1; then ok; else bad "--json: not valid JSON"; fi
    got=$(python3 -c '
import json, sys
d = json.load(open("out.txt"))
r = d["ray"]
ev = r["events"]
print(d["pixel"], d["image"], r["kind"], r["level"], r["hit"]["object"], r["hit"]["location"],
      [e["term"] if "term" in e else e["ray"]["kind"] + ":" + e["ray"]["end"] for e in ev])')
    want="[20, 22] [64, 48] camera 1 sphere trace.pov:6:1 ['pigment', 'ambient', 'shadow:clear', 'diffuse', 'phong', 'reflected:miss', 'reflection']"
    if [ "$got" = "$want" ]; then ok; else bad "--json tree: got $got"; fi
    run +W64 +H48 -o image.ppm -q trace.pov
    expect_status 0 "render"
    for p in 20,22 10,34 46,30 40,26 2,2 33,20; do
        run --trace-pixel $p +W64 +H48 --json trace.pov
        same=$(python3 -c '
import json, sys
x, y = map(int, sys.argv[1].split(","))
d = json.load(open("out.txt"))
data = open("image.ppm", "rb").read()
parts = data.split(b"\n", 3)
w = int(parts[1].split()[0])
i = (y * w + x) * 3
print("same" if list(parts[3][i:i + 3]) == d["written"] else "%s vs %s" % (list(parts[3][i:i + 3]), d["written"]))' $p)
        if [ "$same" = same ]; then ok; else bad "--trace-pixel $p: traced colour $same in the image"; fi
    done
    # .trace in the REPL prints the same tree
    printf '#include "trace.pov"\n.trace 20 22\n' | "$PRT" -i +W64 +H48 >repl.txt 2>err.txt
    if diff -u "$DATA/trace_20_22.txt" repl.txt >diff.txt; then ok; else
        bad ".trace 20 22 differs from --trace-pixel 20,22"; cat diff.txt err.txt; fi
    printf '#include "trace.pov"\n.trace 20 22 json\n' | "$PRT" -i +W64 +H48 >repl.json 2>err.txt
    if python3 -m json.tool repl.json >/dev/null 2>&1; then ok; else bad ".trace json: not valid JSON"; fi
else
    echo "SKIP: python3 not found (JSON checks)"
fi

# usage errors
usage_error "prt: --trace-pixel 64,10 is outside the 64x48 image" --trace-pixel 64,10 +W64 +H48 sphere.pov
usage_error "prt: bad pixel '3' for option '--trace-pixel' (expected X,Y, e.g. 160,120)" --trace-pixel 3 sphere.pov
usage_error "prt: bad pixel '-1,2' for option '--trace-pixel' (expected X,Y, e.g. 160,120)" --trace-pixel=-1,2 sphere.pov
usage_error "prt: option '--json' is only for --trace-pixel" --json sphere.pov
usage_error "prt: option '--trace-pixel' needs a value" --trace-pixel
usage_error "prt: bad value 'trilinear' for option '--texture-filter' (mipmap or none)" --texture-filter=trilinear sphere.pov
# a scene error: located message, exit status 1
printf 'sphere { 0, 1 pigment { rgb 1 }\n' > open.pov
run --trace-pixel 1,1 open.pov
expect_status 1 "scene error"
finish

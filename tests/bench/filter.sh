#!/bin/sh
# tests/bench/filter.sh — does texture filtering pay? prt --texture-filter=mipmap without anti-aliasing against POV-Ray +A0.3, both measured against a converged reference.
#
# The scene (written to $out/floor.pov; its texture, a 512x512 checker of 8x8 squares, made by
# oiiotool) is a tiled image_map on a lit plane running to the horizon: the minified texture
# aliases into moire unless it is filtered. The reference is POV-Ray at --ref-scale times the
# size with every pixel supersampled (+A0.0 +AM1 +R<ref-depth> +J1.0), averaged down in linear
# light with a box filter (oiiotool); it is cached in $out and remade only when missing.
# Each configuration renders --runs times (median) under /usr/bin/time:
#   wall  elapsed seconds of the whole process     cpu  user + system seconds of the whole process
#   rms, psnr, off  error against the reference (idiff; off = % of pixels off by > 0.04)
# The claim checked: prt mipmap -A has lower rms than povray +A0.3, in less time (both wall and
# cpu: on a busy machine trust cpu). It is a measurement, not a test: the exit status is 0
# unless a renderer could not run. Numbers are kept in docs/FILTERING.md.
#
# Options: --prt PATH  --povray PATH  --size WxH (1024x768)  --threads N (all cores)
#          --runs N (3)  --out DIR (tests/out/bench-filter)  --ref-scale N (3)  --ref-depth N (3)
#          --unlit (an emissive floor instead of the lit one)

set -u
prt=./prt
povray=${POVRAY:-povray}
size=1024x768
threads=$(nproc 2>/dev/null || echo 1)
runs=3
out=tests/out/bench-filter
refscale=3
refdepth=3
lit=1

while [ $# -gt 0 ]; do
    case $1 in
        --prt) prt=$2; shift 2 ;;
        --povray) povray=$2; shift 2 ;;
        --size) size=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --runs) runs=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        --ref-scale) refscale=$2; shift 2 ;;
        --ref-depth) refdepth=$2; shift 2 ;;
        --unlit) lit=0; shift ;;
        -h|--help) sed -n '2,/^$/s/^# \{0,1\}//p' "$0"; exit 0 ;;
        *) echo "filter.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done

W=${size%x*}
H=${size#*x}
timebin=/usr/bin/time
for tool in oiiotool idiff "$timebin"; do
    command -v "$tool" >/dev/null 2>&1 || { echo "filter.sh: $tool not found" >&2; exit 2; }
done
case $prt in /*) ;; *) prt=$(pwd)/$prt ;; esac
[ -x "$prt" ] || { echo "filter.sh: $prt not found" >&2; exit 2; }
command -v "$povray" >/dev/null 2>&1 || { echo "filter.sh: povray not found" >&2; exit 2; }
mkdir -p "$out" || exit 2
cd "$out" || exit 2

# ---- the texture and the scene ---------------------------------------------------------------
[ -f checker.png ] || oiiotool --pattern checker:width=64:height=64:color1=0,0,0:color2=1,1,1 \
    512x512 3 -d uint8 -o checker.png || exit 2
if [ $lit = 1 ]; then
    lights='light_source { <-2, 3, 4> rgb <1, 0.95, 0.9> }
light_source { <3, 1, 2> rgb <0.3, 0.35, 0.45> }'
    finish='finish { ambient 0.1 diffuse 0.8 specular 0.2 roughness 0.02 }'
    scene=floor.pov
else
    lights=''
    finish='finish { ambient 1 diffuse 0 }'
    scene=floor_unlit.pov
fi
cat > "$scene.new" <<EOS
// $scene — tests/bench/filter.sh: a tiled, minified image map on a floor to the horizon.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, 0.125> sky z look_at <0, 1.25, 0.09375> angle 60 }
$lights
background { rgb <0.5, 0.6, 0.8> }
plane { z, 0
  pigment { image_map { png "checker.png" interpolate 2 } }
  $finish }
EOS
if cmp -s "$scene.new" "$scene"; then rm -f "$scene.new"; else mv "$scene.new" "$scene"; fi
base=${scene%.pov}

# ---- the reference -----------------------------------------------------------------------------
ref=$base-ref-${W}x$H-s$refscale-r$refdepth.png
if [ ! -f "$ref" ] || [ "$scene" -nt "$ref" ]; then
    echo "filter.sh: rendering the reference ($((W * refscale))x$((H * refscale)), +R$refdepth, every pixel supersampled)..." >&2
    "$povray" +I"$scene" +O"$base-refbig.png" +W$((W * refscale)) +H$((H * refscale)) -D -V \
        +A0.0 +AM1 +R"$refdepth" +J1.0 +WT"$threads" >/dev/null 2>&1 || { echo "filter.sh: povray failed on the reference" >&2; exit 2; }
    oiiotool "$base-refbig.png" --colorconvert sRGB linear --resize:filter=box ${W}x$H \
        --colorconvert linear sRGB -d uint8 -o "$ref" || exit 2
    rm -f "$base-refbig.png"
fi

# ---- the runs ----------------------------------------------------------------------------------
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

# run NAME COMMAND...: renders $runs times to $base-NAME.png, prints "wall cpu rms psnr off"
run() {
    name=$1; shift
    : > "$base-$name.times"
    i=0
    while [ $i -lt "$runs" ]; do
        if ! "$timebin" -f '%e %U %S' -o "$base-$name.time1" "$@" >"$base-$name.log" 2>&1; then
            echo "filter.sh: $name failed (see $out/$base-$name.log)" >&2
            return 1
        fi
        cat "$base-$name.time1" >> "$base-$name.times"
        i=$((i + 1))
    done
    wall=$(awk '{ print $1 }' "$base-$name.times" | median)
    cpu=$(awk '{ print $2 + $3 }' "$base-$name.times" | median)
    d=$(idiff -fail 0.04 -failpercent 100 -warn 0.04 "$ref" "$base-$name.png" 2>&1)
    rms=$(printf '%s\n' "$d" | awk '/RMS error/ { print $4 }')
    psnr=$(printf '%s\n' "$d" | awk '/Peak SNR/ { print $4 }')
    off=$(printf '%s\n' "$d" | awk '/pixels .* over 0.04/ { gsub(/[()%]/, "", $3); print $3; exit }')
    printf '%s %s %s %s %s\n' "$wall" "$cpu" "${rms:-0}" "${psnr:-inf}" "${off:-0}"
}

pov() { run "$1" "$povray" +I"$scene" +O"$base-$1.png" +W"$W" +H"$H" -D -V +WT"$threads" "$2"; }
prtr() { n=$1; shift; run "$n" "$prt" +W"$W" +H"$H" -D --threads "$threads" "$@" -o "$base-$n.png" "$scene"; }

status=0
echo "filter.sh: $scene at ${W}x$H, $threads thread(s), median of $runs run(s); reference $ref" >&2
line() { printf '| %s | %s | %s | %s | %s | %s | %s | %s %% |\n' "$1" "$2" "$3" $4; }
{
    printf '| renderer | anti-aliasing | texture filter | wall s | cpu s | rms | psnr dB | off > 0.04 |\n'
    printf '|---|---|---|---|---|---|---|---|\n'
    r=$(pov pov_a03 +A0.3) && line povray +A0.3 - "$r" || status=2
    r=$(pov pov_noaa -A) && line povray -A - "$r" || status=2
    r=$(prtr prt_mip -A --texture-filter=mipmap) && line prt -A mipmap "$r" || status=2
    r=$(prtr prt_noaa -A) && line prt -A - "$r" || status=2
    r=$(prtr prt_a03 +A0.3) && line prt +A0.3 - "$r" || status=2
} > "$base-results.md"
cat "$base-results.md"
exit $status

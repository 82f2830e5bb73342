#!/bin/sh
# tests/corpus.sh — `make corpus`: prt vs POV-Ray on POV-Ray's own sample scenes that use only foundation features.
#
# Selection rule (from the census, ../shared/corpus/census.tsv, one row per sample scene):
#   1. tier is T1;
#   2. every entry of its `groups` column is one of the foundation groups
#        geometry-quadric csg finish interior lights environment
#        lang-conditional lang-loop lang-macro lang-array lang-string lang-switch
#      plus lang-animation when the scene has no .ini (clock is then 0 in both renderers);
#      anything else — patterns, warps-turbulence, image-texture, bump-map, mesh, lang-function,
#      lang-spline, lang-random, lang-fileio, lang-trace-inside, other-geometry* — rules it out;
#   3. the scene text (and the local includes the census lists) does not use sky_sphere (the
#      `environment` group covers background and sky_sphere; sky_sphere needs patterns to matter).
# With the POV-Ray 3.7.0.10 census this selects 8 scenes (`corpus.sh --list` prints them):
#   advanced/sombrero.pov incdemo/colors.pov incdemo/finish.pov incdemo/shapes_old.pov
#   incdemo/strings.pov incdemo/sundial.pov language/macros/local.pov lights/parallel_lights.pov
# If no census file is found the script falls back to that list.
#
# Each scene is copied (with its local includes) into tests/out/corpus/work/ and rendered from
# its own directory by `prt compare` at 320x240, no anti-aliasing, one thread, with the census
# `ini` column's .ini (if any) before those options. It prints one table row per scene and the
# totals. Exit status 0 when every scene passes, 1 otherwise.
#
# Options: --prt PATH  --census FILE  --examples DIR  --out DIR  --size WxH  --threads N
#          --min-psnr DB  --max-off F  --only SUBSTRING  --list (print the selection and stop)
#          --tier T1|T2  (every scene of that tier, whatever features it uses: the whole
#                         compatibility corpus, not only the foundation's share of it)

set -u

prt=./prt
census=${CENSUS:-}
examples=/usr/share/doc/povray/examples
out=tests/out/corpus
size=320x240
threads=1
min_psnr=35
max_off=0.01
only=
tier_all=
list_only=0

while [ $# -gt 0 ]; do
    case $1 in
        --prt) prt=$2; shift 2 ;;
        --census) census=$2; shift 2 ;;
        --examples) examples=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        --size) size=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --min-psnr) min_psnr=$2; shift 2 ;;
        --max-off) max_off=$2; shift 2 ;;
        --only) only=$2; shift 2 ;;
        --list) list_only=1; shift ;;
        --tier) tier_all=$2; shift 2 ;;
        -h|--help) sed -n '2,/^$/s/^# \{0,1\}//p' "$0"; exit 0 ;;
        *) echo "corpus.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done

ALLOWED="geometry-quadric csg finish interior lights environment lang-conditional lang-loop lang-macro lang-array lang-string lang-switch"
FALLBACK="advanced/sombrero.pov incdemo/colors.pov incdemo/finish.pov incdemo/shapes_old.pov
incdemo/strings.pov incdemo/sundial.pov language/macros/local.pov lights/parallel_lights.pov"

here=$(cd "$(dirname "$0")" && pwd)
if [ -z "$census" ]; then
    for c in "$here/corpus/census.tsv" "$here/../../shared/corpus/census.tsv" /work/shared/corpus/census.tsv; do
        if [ -f "$c" ]; then census=$c; break; fi
    done
fi

# select: prints "path|ini|includes|census povray seconds" (no tabs: read would merge empty fields) per chosen scene
select_scenes() {
    if [ -n "$census" ] && [ -f "$census" ]; then
        awk -F'\t' -v allowed="$ALLOWED" -v tier_all="$tier_all" '
            BEGIN { n = split(allowed, a, " "); for (i = 1; i <= n; i++) ok[a[i]] = 1 }
            NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
            tier_all != "" { if ($col["tier"] == tier_all) print $col["path"] "|" $col["ini"] "|" $col["includes"] "|" $col["povray_wall_s"]; next }
            $col["tier"] != "T1" { next }
            {
                g = $col["groups"]; ini = $col["ini"]; bad = 0
                m = split(g, gs, ",")
                for (i = 1; i <= m; i++) {
                    if (gs[i] in ok) continue
                    if (gs[i] == "lang-animation" && ini == "") continue
                    bad = 1
                }
                if (!bad) print $col["path"] "|" ini "|" $col["includes"] "|" $col["povray_wall_s"]
            }' "$census"
    else
        echo "corpus.sh: no census found, using the built-in list" >&2
        for p in $FALLBACK; do printf '%s|||\n' "$p"; done
    fi | while IFS='|' read -r path ini incs secs; do
        # rule 3: no sky_sphere in the scene or its local includes
        files="$examples/$path"
        for inc in $(printf '%s' "$incs" | tr ',' ' '); do
            case $inc in */*) files="$files $examples/$inc" ;; esac
        done
        # shellcheck disable=SC2086
        if [ -z "$tier_all" ] && [ -f "$examples/$path" ] && grep -q 'sky_sphere' $files 2>/dev/null; then continue; fi
        if [ -n "$only" ]; then case $path in *"$only"*) ;; *) continue ;; esac; fi
        printf '%s|%s|%s|%s\n' "$path" "$ini" "$incs" "$secs"
    done
}

selection=$(select_scenes)
if [ "$list_only" = 1 ]; then
    printf '%s\n' "$selection" | cut -d'|' -f1
    exit 0
fi

if ! command -v povray >/dev/null 2>&1; then echo "corpus.sh: povray is not installed" >&2; exit 77; fi
case $prt in /*) ;; *) prt=$(pwd)/$prt ;; esac
if [ ! -x "$prt" ]; then echo "corpus.sh: $prt: not found (build prt first)" >&2; exit 2; fi
if [ ! -d "$examples" ]; then echo "corpus.sh: $examples: no such directory (apt-get install povray-examples)" >&2; exit 2; fi

mkdir -p "$out/work" || exit 2
out=$(cd "$out" && pwd)
w=${size%x*}; h=${size#*x}

printf '%-34s %9s %8s %9s %9s %7s  %s\n' scene "psnr dB" off "povray s" "prt s" ratio result
printf '%-34s %9s %8s %9s %9s %7s  %s\n' ---------------------------------- --------- -------- --------- --------- ------- ------
table=$(mktemp)
printf '%s\n' "$selection" | while IFS='|' read -r path ini incs secs; do
    [ -n "$path" ] || continue
    name=$(printf '%s' "$path" | sed 's|/|_|g; s|\.pov$||')
    dir=$(dirname "$path")
    # a private copy: the examples tree is read-only and some scenes write files beside them
    mkdir -p "$out/work/$dir"
    cp "$examples/$path" "$out/work/$dir/"
    for inc in $(printf '%s' "$incs" | tr ',' ' '); do
        case $inc in */*) mkdir -p "$out/work/$(dirname "$inc")"; cp "$examples/$inc" "$out/work/$inc" 2>/dev/null ;; esac
    done
    iniarg=
    if [ -n "$ini" ]; then cp "$examples/$ini" "$out/work/$ini" 2>/dev/null; iniarg="$out/work/$ini"; fi
    keep="$out/$name"
    mkdir -p "$keep"
    # shellcheck disable=SC2086
    res=$(cd "$out/work/$dir" && "$prt" compare "$(basename "$path")" $iniarg +W"$w" +H"$h" -A +WT"$threads" \
          +L"$examples/$dir" --min-psnr "$min_psnr" --max-off "$max_off" \
          --diff "$keep/diff.png" --keep "$keep" 2>"$keep/stderr")
    rc=$?
    printf '%s\n' "$res" >"$keep/compare.txt"
    psnr=$(printf '%s\n' "$res" | sed -n 's/^psnr[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
    off=$(printf '%s\n' "$res" | sed -n 's/^off[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
    tpov=$(printf '%s\n' "$res" | sed -n 's/^time povray[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
    tprt=$(printf '%s\n' "$res" | sed -n 's/^time .* prt[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
    ratio=$(printf '%s\n' "$res" | sed -n 's/^time .* ratio[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
    verdict=$(printf '%s\n' "$res" | sed -n 's/^result[[:space:]]*//p' | tail -n 1)
    case $rc in
        0) [ "$verdict" = PASS ] || verdict=FAIL ;;
        1) verdict=FAIL ;;
        *) verdict=ERROR ;;
    esac
    printf '%-34s %9s %8s %9s %9s %7s  %s\n' "$path" "${psnr:--}" "${off:--}" "${tpov:--}" "${tprt:--}" "${ratio:--}" "$verdict"
    printf '%s\t%s\t%s\t%s\n' "$verdict" "${tpov:-0}" "${tprt:-0}" "$path" >>"$table"
done

awk -F'\t' '
    { n++; c[$1]++; tp += $2; tr += $3; if ($1 != "PASS") bad = bad " " $4 }
    END {
        printf "\n%d scenes: %d PASS, %d FAIL, %d ERROR", n, c["PASS"], c["FAIL"], c["ERROR"]
        if (tp > 0) printf "; povray %.2f s, prt %.2f s, ratio %.3f", tp, tr, tr / tp
        printf "\n"
        if (bad != "") printf "not passing:%s\n", bad
        exit (n > 0 && c["PASS"] == n) ? 0 : 1
    }' "$table"
status=$?
rm -f "$table"
exit $status

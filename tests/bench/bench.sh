#!/bin/sh
# tests/bench/bench.sh — `make bench`: prt and POV-Ray side by side on the generated benchmark scenes.
#
# For every scene (tests/bench/gen.sh writes them) and thread count, each renderer renders the
# scene --runs times at the same size and thread count, no anti-aliasing, under /usr/bin/time.
# Reported per renderer (medians over the runs):
#   wall      elapsed seconds of the whole process (start-up included), from /usr/bin/time
#   cpu       user + system CPU seconds of the whole process, from /usr/bin/time (the number
#             to trust on a busy machine, where wall times include waiting for a core)
#   parse     POV-Ray "Parse Time (...seconds)"        prt "Parse Time:  X s"
#   build     POV-Ray "Bounding Time"                  prt "Build Time:  X s"
#   trace     POV-Ray "Trace Time"                     prt "Trace Time:  X s"
#   peak MB   maximum resident set size, from /usr/bin/time
#   Mrays/cpu-s  millions of rays, shadow rays included, per CPU-second of the whole process
#             (the same definition for both; start-up and parse are in the CPU time): POV-Ray
#             "Rays:" + "Shadow Ray Tests:", prt "Total Rays:"
# and the ratios prt/POV-Ray, with the issue's targets beside them (trace <= 0.5x on every scene,
# parse of loop100k <= 0.1x, wall of tiny <= 0.1x; for the generated meshes mesh100k and mesh1m
# (tests/bench/gen_mesh.sh, meshes issue): parse+build <= 0.2x, trace <= 0.33x, peak <= 0.5x —
# prt builds each mesh's BVH while parsing, so its build time is inside its parse time). It is a measurement, not a test: the exit
# status is 0 unless a renderer could not run at all. Run it on an otherwise idle machine.
#
# Options: --prt PATH  --povray PATH  --runs N (3)  --threads "1 2" (1)  --size WxH (640x480)
#          --out DIR (tests/out/bench)  --keep-logs
#          --scenes "reflective glass loop100k tiny mesh100k mesh1m"

set -u

prt=./prt
povray=${POVRAY:-povray}
runs=3
threads=1
size=640x480
out=tests/out/bench
scenes="reflective glass loop100k tiny mesh100k mesh1m"

while [ $# -gt 0 ]; do
    case $1 in
        --prt) prt=$2; shift 2 ;;
        --povray) povray=$2; shift 2 ;;
        --runs) runs=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --size) size=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        --scenes) scenes=$2; shift 2 ;;
        --keep-logs) shift ;;   # logs are always kept in $out/logs
        -h|--help) sed -n '2,/^$/s/^# \{0,1\}//p' "$0"; exit 0 ;;
        *) echo "bench.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done

here=$(cd "$(dirname "$0")" && pwd)
timebin=/usr/bin/time
if [ ! -x "$timebin" ]; then
    echo "bench.sh: $timebin not found (apt-get install time)" >&2
    exit 2
fi
case $prt in /*) ;; *) prt=$(pwd)/$prt ;; esac
have_prt=1; have_pov=1
[ -x "$prt" ] || { echo "bench.sh: $prt not found: prt columns will be empty" >&2; have_prt=0; }
command -v "$povray" >/dev/null 2>&1 || { echo "bench.sh: povray not found: POV-Ray columns will be empty" >&2; have_pov=0; }
[ $have_prt = 1 ] || [ $have_pov = 1 ] || exit 2

sh "$here/gen.sh" "$out" >/dev/null || exit 2
mesh_specs=
for s in $scenes; do
    case $s in
        mesh100k) mesh_specs="$mesh_specs mesh100k:100000" ;;
        mesh1m) mesh_specs="$mesh_specs mesh1m:1000000" ;;
    esac
done
if [ -n "$mesh_specs" ]; then
    # shellcheck disable=SC2086
    sh "$here/gen_mesh.sh" "$out" $mesh_specs >/dev/null || exit 2
fi
out=$(cd "$out" && pwd)
mkdir -p "$out/logs"
w=${size%x*}; h=${size#*x}
results="$out/results.tsv"
: >"$results"

# extract WHO LOG TIMEFILE: prints "wall rss_kb parse build trace rays cpu" (- for unknown);
# cpu is the process's user + system seconds
extract() {
    awk -v who="$1" -v tf="$3" '
        function secs(line,   m) {
            # POV-Ray: "... (0.547 seconds)"; prt: "Parse Time:   0.012 s"
            if (match(line, /\([0-9.]+ seconds\)/)) return substr(line, RSTART + 1, RLENGTH - 10) + 0
            if (match(line, /:[ \t]*[0-9.]+[ \t]*s/)) { m = substr(line, RSTART + 1, RLENGTH - 2); gsub(/[ \t]/, "", m); return m + 0 }
            return "-"
        }
        function num_after_colon(line,   s) {
            s = line; sub(/^[^:]*:[ \t]*/, "", s); sub(/[^0-9].*$/, "", s); return s
        }
        BEGIN { parse = build = trace = "-"; rays = 0 }
        { line = $0 }
        line ~ /Parse Time/    { parse = secs(line) }
        line ~ /Bounding Time/ || line ~ /Build Time/ { build = secs(line) }
        line ~ /Trace Time/    { trace = secs(line) }
        who == "povray" && line ~ /^Rays:/             { rays += num_after_colon(line) }
        who == "povray" && line ~ /^Shadow Ray Tests:/ { rays += num_after_colon(line) }
        who == "prt" && line ~ /^Total Rays:/          { rays = num_after_colon(line) }
        END {
            wall = "-"; rss = "-"; cpu = "-"
            if ((getline tl < tf) > 0) { split(tl, f, " "); wall = f[1]; rss = f[2]; cpu = f[3] + f[4] }
            printf "%s %s %s %s %s %s %s\n", wall, rss, parse, build, trace, (rays > 0 ? rays : "-"), cpu
        }' "$2"
}

echo "bench: ${w}x${h}, no AA, threads: $threads, $runs run(s) each; logs in $out/logs" >&2
ncpu=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
load=$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo 0)
busy=$(awk -v l="$load" -v n="$ncpu" 'BEGIN { print (l + 0 > n * 0.5) ? 1 : 0 }')
[ "$busy" = 1 ] && echo "bench: warning: load average $load on $ncpu CPUs: wall and trace times include waiting; compare the cpu column" >&2
for t in $threads; do
    for s in $scenes; do
        for who in povray prt; do
            if [ $who = prt ] && [ $have_prt = 0 ]; then continue; fi
            if [ $who = povray ] && [ $have_pov = 0 ]; then continue; fi
            r=1
            while [ $r -le "$runs" ]; do
                log="$out/logs/$s.t$t.$who.$r.log"
                tf="$out/logs/$s.t$t.$who.$r.time"
                png="$out/$s.$who.png"
                printf '  %-10s threads %s  %-6s run %s\n' "$s" "$t" "$who" "$r" >&2
                if [ $who = povray ]; then
                    (cd "$out" && "$timebin" -f '%e %M %U %S' -o "$tf" "$povray" +I"$s.pov" +O"$png" \
                        +W"$w" +H"$h" -A +WT"$t" -D -V +L/usr/share/povray-3.7/include) >"$log" 2>&1
                else
                    (cd "$out" && "$timebin" -f '%e %M %U %S' -o "$tf" "$prt" "$s.pov" +O"$png" \
                        +W"$w" +H"$h" -A +WT"$t" -D) >"$log" 2>&1
                fi
                rc=$?
                if [ $rc -ne 0 ]; then
                    echo "bench.sh: $who failed on $s (status $rc), see $log" >&2
                    printf '%s\t%s\t%s\t%s\tERR\n' "$s" "$t" "$who" "$r" >>"$results"
                else
                    printf '%s\t%s\t%s\t%s\t%s\n' "$s" "$t" "$who" "$r" "$(extract $who "$log" "$tf")" >>"$results"
                fi
                r=$((r + 1))
            done
        done
    done
done

# Table: medians per (scene, threads, renderer), then the ratio row with the targets.
awk -F'\t' -v scenes="$scenes" -v threads="$threads" '
    function median(list,   n, a, i, j, tmp) {
        n = split(list, a, " ")
        if (n == 0) return "-"
        for (i = 2; i <= n; i++) { tmp = a[i] + 0; for (j = i - 1; j >= 1 && a[j] + 0 > tmp; j--) a[j + 1] = a[j]; a[j + 1] = tmp }
        return (n % 2) ? a[(n + 1) / 2] + 0 : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    function fmt(v, d) { return (v == "-" || v == "") ? "-" : sprintf("%.*f", d, v) }
    function ratio(a, b) { return (a == "-" || b == "-" || b + 0 == 0) ? "-" : sprintf("%.3fx", a / b) }
    function rawratio(a, b) { return (a == "-" || b == "-" || b + 0 == 0) ? "-" : a / b }
    function verdict(r, lim) { return (r == "-") ? "n/a" : ((r + 0 <= lim) ? "met" : "not met") }
    $5 == "ERR" { err[$1, $2, $3] = 1; next }
    {
        split($5, v, " ")
        k = $1 SUBSEP $2 SUBSEP $3
        for (i = 1; i <= 7; i++) if (v[i] != "-") col[k, i] = col[k, i] " " v[i]
        seen[k] = 1
    }
    END {
        hdr = sprintf("%-11s %3s  %-11s %8s %8s %8s %8s %8s %8s %11s   %s", "scene", "thr", "", "wall s", "cpu s", "parse s", "build s", "trace s", "peak MB", "Mrays/cpu-s", "target (prt/POV-Ray)")
        print hdr; gsub(/./, "-", hdr); print hdr
        ns = split(scenes, S, " "); nt = split(threads, T, " ")
        for (ti = 1; ti <= nt; ti++) for (si = 1; si <= ns; si++) {
            s = S[si]; t = T[ti]
            for (wi = 1; wi <= 2; wi++) {
                who = (wi == 1) ? "povray" : "prt"; k = s SUBSEP t SUBSEP who
                for (i = 1; i <= 7; i++) m[who, i] = (seen[k] && col[k, i] != "") ? median(col[k, i]) : "-"
                mr[who] = (m[who, 6] != "-" && m[who, 7] != "-" && m[who, 7] > 0) ? m[who, 6] / m[who, 7] / 1e6 : "-"
                mem = (m[who, 2] != "-") ? m[who, 2] / 1024 : "-"
                status = err[k] ? "  (a run failed)" : ""
                printf "%-11s %3s  %-11s %8s %8s %8s %8s %8s %8s %11s%s\n", (wi == 1 ? s : ""), (wi == 1 ? t : ""), who,
                    fmt(m[who, 1], 2), fmt(m[who, 7], 2), fmt(m[who, 3], 3), fmt(m[who, 4], 3), fmt(m[who, 5], 3), fmt(mem, 1), fmt(mr[who], 2), status
            }
            rw = ratio(m["prt", 1], m["povray", 1]); rc = ratio(m["prt", 7], m["povray", 7]); rp = ratio(m["prt", 3], m["povray", 3])
            rb = ratio(m["prt", 4], m["povray", 4]); rt = ratio(m["prt", 5], m["povray", 5])
            rm = ratio(m["prt", 2], m["povray", 2])
            rr = (mr["prt"] != "-" && mr["povray"] != "-" && mr["povray"] > 0) ? sprintf("%.2fx", mr["prt"] / mr["povray"]) : "-"
            # verdicts from the unrounded ratios
            tgt = "trace <= 0.5x: " verdict(rawratio(m["prt", 5], m["povray", 5]), 0.5)
            if (s == "loop100k") tgt = tgt "; parse <= 0.1x: " verdict(rawratio(m["prt", 3], m["povray", 3]), 0.1)
            if (s == "tiny") tgt = "wall <= 0.1x: " verdict(rawratio(m["prt", 1], m["povray", 1]), 0.1) "; " tgt
            if (s ~ /^mesh/) {
                pbp = (m["prt", 3] != "-") ? m["prt", 3] + (m["prt", 4] != "-" ? m["prt", 4] : 0) : "-"
                pbv = (m["povray", 3] != "-") ? m["povray", 3] + (m["povray", 4] != "-" ? m["povray", 4] : 0) : "-"
                tgt = "parse+build " ratio(pbp, pbv) " <= 0.2x: " verdict(rawratio(pbp, pbv), 0.2) \
                      "; trace <= 0.33x: " verdict(rawratio(m["prt", 5], m["povray", 5]), 0.33) \
                      "; peak <= 0.5x: " verdict(rawratio(m["prt", 2], m["povray", 2]), 0.5)
            }
            printf "%-11s %3s  %-11s %8s %8s %8s %8s %8s %8s %11s   %s\n", "", "", "prt/povray", rw, rc, rp, rb, rt, rm, rr, tgt
        }
    }' "$results"
[ "$busy" = 1 ] && echo "warning: the machine was busy (load $load on $ncpu CPUs): wall and trace times include waiting for a CPU; cpu s and Mrays/cpu-s are the fairer numbers"
echo "(per-run numbers: $results)"
exit 0

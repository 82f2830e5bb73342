#!/bin/sh
# tests/render_test.sh — automake test driver for one render-regression scene: prt vs live POV-Ray.
#
# Usage: render_test.sh path/to/scene.pov        (automake calls it through POV_LOG_COMPILER)
#
# The scene's header says how to render it and, rarely, how loosely to judge it:
#   // prt-test: +W160 +H120 +A0.3             POV-style options, given to both renderers
#   // prt-test-tolerance: min-psnr 30 — why   optional override; a written reason is required
# Keys for the override: min-psnr <dB>, max-off <fraction>. Defaults: 35 dB, 0.01.
#
# Runs `prt compare <scene> <options> --min-psnr P --max-off F --diff <name>.diff.png --keep <dir>`
# and prints its metrics. Exit: 0 pass, 1 fail (also a renderer error), 77 skip (no povray),
# 99 hard error (no prt binary, malformed header).
#
# Environment: PRT (prt binary; default ./prt, then the one beside this script's parent dir),
# POVRAY (povray binary; default from PATH), RENDER_TEST_OUT (where renders and diffs are kept;
# default tests/out under the current directory).

set -u

scene=${1:?usage: render_test.sh scene.pov}
if [ ! -f "$scene" ]; then
    echo "render_test: $scene: no such file" >&2
    exit 99
fi
name=$(basename "$scene" .pov)

# --- POV-Ray present? (the oracle; without it there is nothing to compare against) ---
povray=${POVRAY:-$(command -v povray 2>/dev/null || true)}
if [ -z "$povray" ] || [ ! -x "$povray" ]; then
    echo "SKIP: $name: povray is not installed"
    exit 77
fi

# --- prt binary ---
prt=${PRT:-}
if [ -z "$prt" ]; then
    for cand in ./prt "$(dirname "$0")/../prt"; do
        if [ -x "$cand" ]; then prt=$cand; break; fi
    done
fi
if [ -z "$prt" ] || [ ! -x "$prt" ]; then
    echo "ERROR: $name: prt binary not found (build it first, or set PRT)" >&2
    exit 99
fi

# --- header: options and optional tolerance override ---
opts=$(sed -n 's|^//[[:space:]]*prt-test:[[:space:]]*||p' "$scene" | head -n 1)
if ! grep -q '^//[[:space:]]*prt-test:' "$scene"; then
    echo "ERROR: $name: no '// prt-test: <options>' header line" >&2
    exit 99
fi

min_psnr=35
max_off=0.01
tol=$(sed -n 's|^//[[:space:]]*prt-test-tolerance:[[:space:]]*||p' "$scene" | head -n 1)
if [ -n "$tol" ]; then
    # The reason follows an em dash or a double hyphen; it is mandatory.
    case $tol in
        *—*)  spec=${tol%%—*};  reason=${tol#*—} ;;
        *--*) spec=${tol%%--*}; reason=${tol#*--} ;;
        *)    spec=$tol;        reason= ;;
    esac
    reason=$(printf '%s' "$reason" | sed 's/^[[:space:]]*//')
    if [ -z "$reason" ]; then
        echo "ERROR: $name: prt-test-tolerance needs a reason ('... — why')" >&2
        exit 99
    fi
    # shellcheck disable=SC2086  # the spec is meant to split into words
    set -- $spec
    while [ $# -gt 0 ]; do
        case $1 in
            min-psnr) [ $# -ge 2 ] || { echo "ERROR: $name: min-psnr needs a value" >&2; exit 99; }
                      min_psnr=$2; shift 2 ;;
            max-off)  [ $# -ge 2 ] || { echo "ERROR: $name: max-off needs a value" >&2; exit 99; }
                      max_off=$2; shift 2 ;;
            *) echo "ERROR: $name: unknown tolerance key '$1'" >&2; exit 99 ;;
        esac
    done
    echo "note: tolerance override min-psnr $min_psnr max-off $max_off: $reason"
fi

# --- run the comparison ---
out=${RENDER_TEST_OUT:-tests/out}
keep="$out/$name"
mkdir -p "$keep" || exit 99
diff="$out/$name.diff.png"

echo "scene: $scene"
echo "options: $opts"
echo "command: $prt compare $scene $opts --min-psnr $min_psnr --max-off $max_off --diff $diff --keep $keep"
# shellcheck disable=SC2086  # options are meant to split into words
compare() {
    result=$("$prt" compare "$scene" $opts --min-psnr "$min_psnr" --max-off "$max_off" \
             --diff "$diff" --keep "$keep" 2>"$keep/compare.stderr")
    rc=$?
}
compare
# POV-Ray 3.7 gives up when its render threads start slowly on a loaded machine ("Timed out
# waiting for worker thread startup"): that is povray not running, not a difference, so the
# comparison is made once more (the metrics and thresholds are unchanged)
if [ "$rc" -ne 0 ] && grep -q 'Timed out waiting for worker thread startup' "$keep/compare.stderr"; then
    echo "note: povray timed out starting its threads; comparing once more"
    compare
fi
printf '%s\n' "$result"
if [ -s "$keep/compare.stderr" ]; then
    echo "--- stderr ---"
    cat "$keep/compare.stderr"
fi

# Read the verdict from the output too, so an exit status and a printed result that disagree are
# caught rather than trusted.
verdict=$(printf '%s\n' "$result" | sed -n 's/^result[[:space:]]*//p' | tail -n 1)
psnr=$(printf '%s\n' "$result" | sed -n 's/^psnr[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)
off=$(printf '%s\n' "$result" | sed -n 's/^off[[:space:]]*\([^[:space:]]*\).*/\1/p' | tail -n 1)

case $rc in
    0)
        if [ "$verdict" = PASS ]; then
            echo "PASS: $name psnr ${psnr:-?} dB off ${off:-?} (limits $min_psnr dB, $max_off)"
            exit 0
        fi
        echo "FAIL: $name: prt compare exited 0 but printed 'result ${verdict:-<none>}'"
        exit 1 ;;
    1)
        echo "FAIL: $name psnr ${psnr:-?} dB off ${off:-?} (limits $min_psnr dB, $max_off); diff: $diff"
        exit 1 ;;
    2)
        echo "FAIL: $name: renderer error (see stderr above; renders kept in $keep)"
        exit 1 ;;
    *)
        echo "FAIL: $name: prt compare exited with status $rc"
        exit 1 ;;
esac

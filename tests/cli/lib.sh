# lib.sh — shared by tests/cli/*.sh: find ./prt and the data, run it, check status and exact text.
# Each test script sources this, calls the check functions, then `finish` (prints
# "N passed, N failed" and exits 0 or 1). Scripts run in a fresh scratch directory.
# tests/repl/lib.sh builds on it (it sets LIB_DATA to its own data folder first).
set -u

srcdir=${srcdir:-.}
case $srcdir in /*) ;; *) srcdir=$(pwd)/$srcdir ;; esac
PRT=${PRT:-$(pwd)/prt}
case $PRT in /*) ;; *) PRT=$(pwd)/$PRT ;; esac
DATA=${LIB_DATA:-$srcdir/tests/cli/data}
if [ ! -x "$PRT" ]; then
    echo "ERROR: prt binary not found at $PRT (build it first, or set PRT)" >&2
    exit 99
fi
if [ ! -d "$DATA" ]; then
    echo "ERROR: test data not found at $DATA" >&2
    exit 99
fi

t_pass=0
t_fail=0
t_name=$(basename "$0" .sh)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/prt-$t_name.XXXXXX") || exit 99
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 99

ok() { t_pass=$((t_pass + 1)); }
bad() { t_fail=$((t_fail + 1)); echo "FAIL: $*"; }

# run ARGS...: runs prt, leaves its status in $rc, stdout in out.txt, stderr in err.txt
run() {
    "$PRT" "$@" >out.txt 2>err.txt
    rc=$?
}

# expect_status WANT DESC
expect_status() {
    if [ "$rc" -eq "$1" ]; then ok; else bad "$2: exit status $rc, expected $1"; cat err.txt; fi
}

# expect_err TEXT DESC: stderr is exactly TEXT
expect_err() {
    if [ "$(cat err.txt)" = "$1" ]; then ok; else
        bad "$2: stderr differs"
        echo "  expected: $1"
        echo "  got:      $(cat err.txt)"
    fi
}

# usage_error 'exact message' ARGS...: exit status 2 and exactly that one line on stderr
usage_error() {
    msg=$1
    shift
    run "$@"
    expect_status 2 "prt $*"
    expect_err "$msg" "prt $*"
    if [ -s out.txt ]; then bad "prt $*: wrote to stdout"; else ok; fi
}

# expect_file PATH DESC [WIDTH HEIGHT]: PATH exists (and is an image of that size)
expect_file() {
    if [ ! -f "$1" ]; then bad "$2: $1 was not written"; return; fi
    ok
    if [ $# -ge 4 ] && command -v oiiotool >/dev/null 2>&1; then
        size=$(oiiotool --info "$1" 2>/dev/null | sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\),.*/\1x\2/p')
        if [ "$size" = "$3x$4" ]; then ok; else bad "$2: $1 is '$size', expected $3x$4"; fi
    fi
}

# expect_no_file PATH DESC
expect_no_file() {
    if [ -e "$1" ]; then bad "$2: $1 exists"; else ok; fi
}

# no_temporaries DESC: nothing but the given names (and the logs) in the scratch directory
no_temporaries() {
    left=$(ls -A | grep -v -e '^out.txt$' -e '^err.txt$' | grep '^\.' || true)
    if [ -z "$left" ]; then ok; else bad "$1: temporary files left: $left"; fi
}

finish() {
    echo "$t_name: $t_pass passed, $t_fail failed"
    [ "$t_fail" -eq 0 ]
    exit $?
}

# img_info FILE: "WIDTHxHEIGHT CHANNELS FORMAT" (e.g. "64x48 3 png"), from oiiotool
img_info() {
    oiiotool --info "$1" 2>/dev/null |
        sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\), *\([0-9]*\) channel, [a-z0-9]* \([a-z]*\).*/\1x\2 \3 \4/p'
}

# expect_image FILE 'WxH CH FORMAT' DESC
expect_image() {
    if [ ! -f "$1" ]; then bad "$3: $1 was not written"; return; fi
    got=$(img_info "$1")
    if [ "$got" = "$2" ]; then ok; else bad "$3: $1 is '$got', expected '$2'"; fi
}

# pixel FILE X Y: "R G B" of one pixel in 0..255 (first three channels)
pixel() {
    oiiotool "$1" --cut "1x1+$2+$3" --ch R,G,B -d uint8 -o "$WORK/.pixel.png" >/dev/null 2>&1 &&
        oiiotool --stats "$WORK/.pixel.png" 2>/dev/null |
        sed -n 's/.*Stats Max: *\([0-9]*\) \([0-9]*\) \([0-9]*\).*/\1 \2 \3/p'
    rm -f "$WORK/.pixel.png"
}

# need_oiiotool: the image checks need OpenImageIO's tools
need_oiiotool() {
    if ! command -v oiiotool >/dev/null 2>&1; then
        echo "SKIP: oiiotool is not installed"
        exit 77
    fi
}

# ---- located-message checks shared by the *_errors.sh scripts ----

# hdr_scene NAME BODY: NAME.pov is the script's $hdr line, then BODY on line 2
hdr_scene() { printf '%s\n%s\n' "$hdr" "$2" >"$1.pov"; }

# expect_line TEXT DESC: one line of stderr is exactly TEXT
expect_line() {
    if grep -qxF -- "$1" err.txt; then ok; else
        bad "$2: no line '$1' in:"; sed 's/^/    /' err.txt; fi
}

# fails NAME 'message' BODY: exit status 1 with that located error (and no image)
fails() {
    hdr_scene "$1" "$3"
    run "$1.pov" +W8 +H6 -q -o "$1.png"
    expect_status 1 "$1"
    expect_line "$1.pov:$2" "$1"
    expect_no_file "$1.png" "$1"
}

# renders NAME 'warning or empty' BODY: exit status 0, an image, and the warning if given
renders() {
    hdr_scene "$1" "$3"
    run "$1.pov" +W8 +H6 -o "$1.png"
    expect_status 0 "$1"
    expect_file "$1.png" "$1"
    if [ -n "$2" ]; then expect_line "$1.pov:$2" "$1"
    elif grep -q 'warning' err.txt; then bad "$1: unexpected warning: $(grep warning err.txt)"
    else ok; fi
}

# scene_case NAME STATUS 'FIRST MESSAGE' BODY: $hdr then BODY; exit status STATUS; the first
# line of stderr is FIRST MESSAGE (empty: no warning or error at all); an image only on 0
scene_case() {
    hdr_scene "$1" "$4"
    run "$1.pov" +W8 +H6 -o "$1.png"
    expect_status "$2" "$1"
    first=$(head -n 1 err.txt)
    if [ -z "$3" ]; then first=$(grep -e ': warning: ' -e ': error: ' err.txt | head -n 1); fi
    if [ "$first" = "$3" ]; then ok; else
        bad "$1: first line of stderr differs"
        echo "  expected: $3"
        echo "  got:      $first"
    fi
    if [ "$2" -eq 0 ]; then expect_file "$1.png" "$1"; else expect_no_file "$1.png" "$1"; fi
}

# first_line_error NAME 'LINE 1' 'first line of stderr': a scene of LINE 1 and a sphere fails
# with exactly that first line and the error count last, and writes no image
first_line_error() {
    printf '%s\nsphere { 0, 1 }\n' "$2" > "$1.pov"
    run "$1.pov" +W16 +H12 -o "$1.png"
    expect_status 1 "$1"
    if [ "$(head -n 1 err.txt)" = "$3" ]; then ok; else
        bad "$1: first line differs"
        echo "  expected: $3"
        echo "  got:      $(head -n 1 err.txt)"
    fi
    if [ "$(tail -n 1 err.txt)" = "prt: 1 error(s), nothing rendered" ]; then ok; else
        bad "$1: last line '$(tail -n 1 err.txt)'"; fi
    expect_no_file "$1.png" "$1"
}

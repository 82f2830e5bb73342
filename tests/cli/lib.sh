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

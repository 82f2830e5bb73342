# lib.sh — shared by tests/repl/*.sh: find ./prt and the data, drive the REPL, check exact text.
# Each script sources this, runs checks, then `finish`. Scripts run in a fresh scratch directory.
set -u

srcdir=${srcdir:-.}
case $srcdir in /*) ;; *) srcdir=$(pwd)/$srcdir ;; esac
PRT=${PRT:-$(pwd)/prt}
case $PRT in /*) ;; *) PRT=$(pwd)/$PRT ;; esac
DATA=$srcdir/tests/repl/data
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
WORK=$(mktemp -d "${TMPDIR:-/tmp}/prt-repl-$t_name.XXXXXX") || exit 99
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 99
cp "$DATA"/*.pov . || exit 99
export HOME=$WORK          # the history file goes here, not into the user's home

ok() { t_pass=$((t_pass + 1)); }
bad() { t_fail=$((t_fail + 1)); echo "FAIL: $*"; }

# repl INPUT-TEXT ARGS...: pipes the text into prt -i ARGS; $rc, out.txt, err.txt
repl() {
    input=$1
    shift
    printf '%s' "$input" | "$PRT" -i "$@" >out.txt 2>err.txt
    rc=$?
    # render times vary: "in 0.031 s" -> "in X s"
    sed 's/ in [0-9.]* s$/ in X s/' out.txt >out.tmp && mv out.tmp out.txt
}

expect_status() {
    if [ "$rc" -eq "$1" ]; then ok; else bad "$2: exit status $rc, expected $1"; cat err.txt; fi
}

# expect_out TEXT DESC / expect_err TEXT DESC: stdout / stderr exactly TEXT
expect_out() {
    if [ "$(cat out.txt)" = "$1" ]; then ok; else
        bad "$2: stdout differs"
        printf '  expected:\n%s\n  got:\n%s\n' "$1" "$(cat out.txt)"
    fi
}
expect_err() {
    if [ "$(cat err.txt)" = "$1" ]; then ok; else
        bad "$2: stderr differs"
        printf '  expected:\n%s\n  got:\n%s\n' "$1" "$(cat err.txt)"
    fi
}

# same_image A B DESC: byte-identical files
same_image() {
    if [ -f "$1" ] && [ -f "$2" ] && cmp -s "$1" "$2"; then ok; else bad "$3: $1 and $2 differ"; fi
}

finish() {
    echo "$t_name: $t_pass passed, $t_fail failed"
    [ "$t_fail" -eq 0 ]
    exit $?
}

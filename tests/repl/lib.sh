# lib.sh — shared by tests/repl/*.sh: find ./prt and the data, drive the REPL, check exact text.
# Each script sources this, runs checks, then `finish`. Scripts run in a fresh scratch directory.
srcdir=${srcdir:-.}
LIB_DATA=$srcdir/tests/repl/data
case $LIB_DATA in /*) ;; *) LIB_DATA=$(pwd)/$LIB_DATA ;; esac
. "$srcdir/tests/cli/lib.sh"     # finds prt, makes the scratch directory, ok/bad/finish
cp "$DATA"/*.pov . || exit 99
export HOME=$WORK          # the history file goes here, not into the user's home

# repl INPUT-TEXT ARGS...: pipes the text into prt -i ARGS; $rc, out.txt, err.txt
repl() {
    input=$1
    shift
    printf '%s' "$input" | "$PRT" -i "$@" >out.txt 2>err.txt
    rc=$?
    # render times vary: "in 0.031 s" -> "in X s"
    sed 's/ in [0-9.]* s$/ in X s/' out.txt >out.tmp && mv out.tmp out.txt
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

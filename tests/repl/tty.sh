#!/bin/sh
# tty.sh — the REPL on a pseudo-terminal (tmux): prompts, continuation prompt, line editing,
# the ANSI preview, Ctrl-C on a runaway loop and at the prompt, .save, history in ~/.prt_history.
. "${srcdir:-.}/tests/repl/lib.sh"

if ! command -v tmux >/dev/null 2>&1; then
    echo "tmux is not installed: skipped"
    exit 77
fi
SOCK=prt-repl-test-$$
T() { tmux -L "$SOCK" "$@"; }
trap 'tmux -L "$SOCK" kill-server 2>/dev/null; rm -rf "$WORK"' EXIT

T new-session -d -s repl -x 100 -y 40 "cd '$WORK' && HOME='$WORK' '$PRT' -i scene.pov; echo REPL-EXITED-\$?; sleep 30"

screen() { T capture-pane -p -t repl -S -1000; }
# wait_for TEXT DESC: the screen shows TEXT within 10 s
wait_for() {
    i=0
    while [ $i -lt 100 ]; do
        if screen | grep -qF -- "$1"; then ok; return 0; fi
        sleep 0.1
        i=$((i + 1))
    done
    bad "$2: '$1' never appeared"
    screen | grep -v '^$' | tail -15
    return 1
}
# type TEXT: types the text literally, then Enter
type_line() { T send-keys -t repl -l "$1"; T send-keys -t repl Enter; }

wait_for "loaded $WORK/scene.pov (.help lists the commands)" "banner"
wait_for "prt>" "prompt"
type_line 'vlength(<3, 4, 12>)'
wait_for "13" "a value"
type_line 'sphere { <1.5, 0.5, -1>, 0.5'
wait_for "...>" "continuation prompt"
type_line '  pigment { Blue } }'
type_line '.objects'
wait_for "3 object(s), 1 light(s)" "the multi-line fragment was placed"
type_line 'sphere { 0, }'
wait_for "error: expected a float before the end of the block" "an error"
# line editing: type a line, go to its start with Ctrl-A and fix it
T send-keys -t repl -l '(2, 3)'
T send-keys -t repl C-a
T send-keys -t repl -l 'max'
T send-keys -t repl Enter
wait_for "prt> max(2, 3)" "Ctrl-A moved to the start of the line"
# a runaway loop: Ctrl-C stops it and the scene is as before
type_line '#declare N = 0;'
type_line '#while (1) #declare N = N + 1; #end'
sleep 1
T send-keys -t repl C-c
wait_for "error: interrupted" "Ctrl-C stops a runaway loop"
type_line 'N + 100'
wait_for "100" "the loop's changes were dropped"
# Ctrl-C at the continuation prompt drops the unfinished fragment
type_line 'box { 0, 1'
wait_for "...>" "continuation prompt again"
sleep 0.3
T send-keys -t repl C-c
sleep 1
type_line '.objects'
wait_for "3 object(s), 1 light(s)" "Ctrl-C dropped the unfinished box"
# render: a 24-bit colour half-block preview on the terminal
type_line '.render 80x60 tty.png'
wait_for "rendered 80x60 to tty.png" ".render"
if T capture-pane -p -e -t repl -S -1000 | grep -q '38;2;[0-9]*;[0-9]*;[0-9]*m'; then ok
else bad "no 24-bit colour preview"; fi
type_line '.save tty.pov'
wait_for "saved 2 fragment(s) to tty.pov" ".save"
T send-keys -t repl C-d
wait_for "REPL-EXITED-0" "Ctrl-D ends the session"

"$PRT" tty.pov +W80 +H60 -o saved.png -q 2>err.txt
same_image tty.png saved.png "the saved session renders as the session did"
if [ -f .prt_history ] && grep -q 'vlength' .prt_history; then ok; else bad "no ~/.prt_history"; fi

finish

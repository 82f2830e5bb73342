#!/bin/sh
# errors.sh — every message the REPL itself prints, with its exact text, and the exit status
# (1 when something failed on a pipe, 2 for a usage error).
. "${srcdir:-.}/tests/repl/lib.sh"

# check 'INPUT' 'EXPECTED STDERR' DESC [ARGS...]
check() {
    input=$1 want=$2 desc=$3
    shift 3
    repl "$input" "$@"
    expect_status 1 "$desc"
    expect_err "$want" "$desc"
}

check '.frobnicate
' "prt: unknown command '.frobnicate' (.help lists the commands)" "unknown command"
check '.show
' '.show: usage: .show NAME' ".show without a name"
check '.show Nope
' ".show: 'Nope' is not defined" ".show of an undefined name"
check '.objects x
' '.objects: usage: .objects' ".objects with an argument"
check '.undo
' '.undo: nothing to undo' ".undo with nothing to undo"
check '.undo 2
' '.undo: usage: .undo' ".undo with an argument"
check '.reset now
' '.reset: usage: .reset' ".reset with an argument"
check '.time
' '.time: nothing rendered yet' ".time before a render"
check '.time x
' '.time: usage: .time' ".time with an argument"
check '.render 0x10
' ".render: bad size '0x10' (expected WxH, e.g. 320x240)" ".render with a bad size"
check '.render 10x10 a.png b.png
' '.render: usage: .render [WxH] [FILE]' ".render with two files"
check '.render out.txt2
' ".render: 'out.txt2' does not end with an image extension (.png, .tga, .ppm, ...)" ".render to a non-image"
check '.render 8x8 no/such/dir/x.png
' ".render: cannot write 'no/such/dir/x.png': No such file or directory" ".render into a missing directory" scene.pov
check '.save
' '.save: usage: .save FILE' ".save without a file"
check '.save no/such/dir/s.pov
' ".save: cannot write 'no/such/dir/s.pov': No such file or directory" ".save into a missing directory"
check '.load
' '.load: usage: .load FILE' ".load without a file"
check '.load nope.pov
' "prt: cannot read scene file 'nope.pov': No such file or directory" ".load of a missing file"
check '.compare 1 2
' '.compare: usage: .compare [WxH]' ".compare with bad arguments"
check '.a b c d e f g h i
' 'prt: too many words in the command' "too many words"
check 'sphere { 0, 1
.objects
' 'prt: the incomplete fragment from line 1 was discarded' "a command inside an unfinished fragment"

# a scene that does not load: its error, then the REPL goes on with an empty scene
repl '1 + 1
' broken.pov
expect_status 1 "broken scene"
expect_err "$WORK/broken.pov:2:21: error: expected a float before the end of the block
  sphere { <0, 1, 0>, }
                      ^
prt: broken.pov: scene not loaded" "broken scene"
expect_out '2' "broken scene: the session goes on"

# end of input inside a fragment: the parser's message
repl '#while (1)
'
expect_status 1 "unfinished #while at end of input"
expect_err "<stdin>:1:11: error: expected '#end' before end of file
  #while (1)
            ^
<stdin>:1:1: note: to match this '#while'
  #while (1)
  ^~~~~~" "unfinished #while at end of input"

# a failed fragment is dropped whole: nothing it declared or placed survives
repl '#declare A = 1;
#declare A = 2; #declare B = 3; sphere { 0, 1 } sphere { 0, }
A
#ifdef (B) 1 #else 0 #end
.objects
'
expect_out '1
0
0 object(s), 0 light(s)' "a failed fragment changes nothing"

# array elements, the camera, global settings and #default are restored too
repl '#declare A = array[2] {1, 2};
#declare A[0] = 9; camera { location <0, 0, -50> } global_settings { max_trace_level 1 } #default { pigment { color rgb 1 } } #undef A sphere { 0, }
A[0]
.render 64x48 restored.png
' scene.pov
expect_out '1
rendered 64x48 to restored.png in X s' "a failed fragment restores arrays, camera, globals, #default, #undef" 
"$PRT" scene.pov +W64 +H48 -o direct.png -q 2>err.txt
same_image restored.png direct.png "the restored scene renders as the scene file"

# usage errors of the command line
repl '' +Wx
expect_status 2 "bad +W"
expect_err 'prt: usage: prt -i [+WW] [+HH] [+A] [+LDIR] [--texture-filter=mipmap|none] [scene.pov]' "bad +W"
repl '' a.pov b.pov
expect_status 2 "two scenes"
expect_err 'prt: usage: prt -i [+WW] [+HH] [+A] [+LDIR] [--texture-filter=mipmap|none] [scene.pov]' "two scenes"

# no error: exit status 0
repl '.help
'
expect_status 0 ".help"
if grep -q '^  .render \[WxH\] \[FILE\]' out.txt; then ok; else bad ".help does not list .render"; fi

finish

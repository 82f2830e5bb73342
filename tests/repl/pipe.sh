#!/bin/sh
# pipe.sh — the REPL driven through a pipe: values, declarations, objects, render, an error that
# leaves the scene as it was, undo, save; the saved session renders byte-identically.
. "${srcdir:-.}/tests/repl/lib.sh"

# values of bare expressions, no prompts, no escape codes
repl 'vnormalize(<1,2,2>)
Red
#declare A = array[3] {1, 2, 3};
A[2]
1 + 2*3
#declare V = <1, 2, 3>; V.y
'
expect_status 1 "values (Red failed)"
expect_out '<0.3333333333, 0.6666666667, 0.6666666667>
3
7
2' "values without colors.inc"
expect_err '<stdin>:2:1: error: undeclared identifier '"'"'Red'"'"' (did you mean '"'"'red'"'"'?)
  Red
  ^~~' "Red is undefined without colors.inc"

repl 'Red
vlength(<3, 4, 0>)
' scene.pov
expect_status 0 "values with the scene"
expect_out 'rgbft <1, 0, 0, 0, 0>
5' "values with the scene"
expect_err '' "values with the scene: no messages"
if grep -q "$(printf '\033')" out.txt; then bad "escape codes on a pipe"; else ok; fi

# declare, place, multi-line fragment, render, error, undo, save
repl '#declare R = 0.4;
#macro Ball(P) sphere { P, R pigment { color Green } } #end
Ball(<1.5, 0.4, -1>)
#for (I, 0, 2)
  sphere { <-2 + I*0.6, 0.2, -2>, 0.2
    pigment { color rgb <1, I/2, 0> }
  }
#end
R * 2
.render 160x120 session.png
sphere { <0, 3, 0>, }
.render 160x120 after_error.png
#declare Extra = box { -1, 1 }
object { Extra pigment { Blue } translate <-2, 1, 2> }
.objects
.undo
.render 160x120 after_undo.png
.save saved.pov
.show R
.show Ball
' scene.pov
expect_status 1 "session (one fragment failed)"
sed -e "s|$WORK/||g" -e 's/ in [0-9.]* s$/ in X s/' out.txt >out2.txt && mv out2.txt out.txt
expect_out '0.8
rendered 160x120 to session.png in X s
rendered 160x120 to after_error.png in X s
7 object(s), 1 light(s)
    1  plane          scene.pov:6:1
    2  sphere         scene.pov:7:1
    3  sphere         <stdin>:2:16
    4  sphere         <stdin>:5:3
    5  sphere         <stdin>:5:3
    6  sphere         <stdin>:5:3
    7  box            <stdin>:14:1
  L1   light_source   scene.pov:5:1
undone: object { Extra pigment { Blue } translate <-2, 1, 2> }
rendered 160x120 to after_undo.png in X s
saved 5 fragment(s) to saved.pov
R = 0.4  (float)
Ball = macro Ball, defined at <stdin>:2:1  (macro)' "session output" 
expect_err '<stdin>:11:21: error: expected a float before the end of the block
  sphere { <0, 3, 0>, }
                      ^' "session: the error"
same_image session.png after_error.png "an error leaves the scene as it was"

# the saved session: the scene's #include and the fragments kept, rendering the same image
if grep -q '^#include ".*scene.pov"$' saved.pov; then ok; else bad "saved.pov does not include the scene"; fi
if grep -q 'R \* 2' saved.pov; then bad "saved.pov keeps a print-only expression"; else ok; fi
if grep -q 'sphere { <0, 3, 0>, }' saved.pov; then bad "saved.pov keeps the failed fragment"; else ok; fi
"$PRT" saved.pov +W160 +H120 -o saved.png -q 2>err.txt
rc=$?
expect_status 0 "rendering saved.pov"
same_image saved.png session.png "the saved session renders as the session did"

# .reset goes back to the loaded scene; its render is the scene's own
repl 'sphere { <1, 1, 1>, 0.5 pigment { Blue } }
#declare Q = 1;
.reset
.show Q
.render 160x120 reset.png
' scene.pov
sed -e "s|$WORK/||g" -e 's/ in [0-9.]* s$/ in X s/' out.txt >out2.txt && mv out2.txt out.txt
expect_out 'reset to scene.pov
rendered 160x120 to reset.png in X s' ".reset"
"$PRT" scene.pov +W160 +H120 -o direct.png -q 2>err.txt
same_image reset.png direct.png ".reset renders the scene file alone"

# .load replaces the session; a failed .load keeps it
repl '#declare Q = 2;
.load broken.pov
Q
.load scene.pov
.show Q
Red
'
sed -e "s|$WORK/||g" -e 's/ in [0-9.]* s$/ in X s/' out.txt >out2.txt && mv out2.txt out.txt
expect_out '2
loaded scene.pov
rgbft <1, 0, 0, 0, 0>' ".load"

# .time after a render
repl '.render 64x48 t.png
sphere { 0, 0.5 }
.render 64x48 t.png
.time
' scene.pov
if grep -q '^trace: ' out.txt && grep -q '^parse+eval: ' out.txt && grep -q '^build: ' out.txt; then ok
else bad ".time output"; cat out.txt; fi

# .compare: the session against POV-Ray, as prt compare does
if command -v povray >/dev/null 2>&1; then
    repl 'sphere { <1.5, 0.5, -1>, 0.5 pigment { color rgb <0, 0, 1> } }
.compare 64x48
' scene.pov
    expect_status 0 ".compare"
    if grep -q '^result PASS' out.txt; then ok; else bad ".compare: no PASS"; cat out.txt err.txt; fi
    if ls prt-repl-*.pov >/dev/null 2>&1; then bad ".compare left its session file"; else ok; fi
fi

finish

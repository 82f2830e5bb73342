#!/bin/sh
# animation.sh — the clock words under +K, .ini settings and frame options, the frames an
# animation renders and their file names, and the animation options' errors. Every expected
# value was printed by POV-Ray 3.7 (povray +Iclock.pov ... with the same options).
. "${srcdir:-.}/tests/cli/lib.sh"

cat > clock.pov <<'EOF'
#debug concat("F ",str(frame_number,0,0)," c=",str(clock,0,6)," cd=",str(clock_delta,0,6)," on=",str(clock_on,0,0)," if=",str(initial_frame,0,0)," ff=",str(final_frame,0,0)," ic=",str(initial_clock,0,6)," fc=",str(final_clock,0,6),"\n")
sphere { 0, 1 pigment { rgb 1 } }
EOF

# frames DESC 'EXPECTED F LINES' ARGS...: renders without a file, compares the #debug lines
frames() {
    desc=$1
    want=$2
    shift 2
    run clock.pov +W8 +H6 -F "$@"
    expect_status 0 "$desc"
    got=$(grep '^F ' err.txt)
    if [ "$got" = "$want" ]; then ok; else
        bad "$desc: clock words differ"
        echo "  expected: $want"
        echo "  got:      $got"
    fi
}

# ---- one image -----------------------------------------------------------------------------
frames "no clock" \
"F 0 c=0.000000 cd=0.000000 on=0 if=0 ff=0 ic=0.000000 fc=0.000000"
frames "+K0.5" \
"F 0 c=0.500000 cd=0.000000 on=1 if=0 ff=0 ic=0.000000 fc=0.000000" +K0.5
frames "+K0 sets clock_on" \
"F 0 c=0.000000 cd=0.000000 on=1 if=0 ff=0 ic=0.000000 fc=0.000000" +K0
printf 'Clock=0.5\n' > clock.ini
frames "Clock= in an .ini" \
"F 0 c=0.500000 cd=0.000000 on=1 if=0 ff=0 ic=0.000000 fc=0.000000" clock.ini
frames "Clock= on the command line" \
"F 0 c=0.500000 cd=0.000000 on=1 if=0 ff=0 ic=0.000000 fc=0.000000" Clock=0.5
frames "the clock is single precision, as POV-Ray's" \
"F 0 c=0.100000 cd=0.000000 on=1 if=0 ff=0 ic=0.000000 fc=0.000000" +K0.1
frames "+KI +KF alone do not animate" \
"F 0 c=0.000000 cd=0.000000 on=0 if=0 ff=0 ic=0.000000 fc=0.000000" +KI2 +KF4
frames "frames 1 to 1 do not animate" \
"F 0 c=0.000000 cd=0.000000 on=0 if=0 ff=0 ic=0.000000 fc=0.000000" +KFI1 +KFF1
frames "frames 0 to 0 do not animate" \
"F 0 c=0.000000 cd=0.000000 on=0 if=0 ff=0 ic=0.000000 fc=0.000000" +KFI0 +KFF0
frames "a subset without frames does not animate" \
"F 0 c=0.000000 cd=0.000000 on=0 if=0 ff=0 ic=0.000000 fc=0.000000" +SF2 +EF3

# ---- animations ----------------------------------------------------------------------------
frames "+KFI1 +KFF3" \
"F 1 c=0.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 2 c=0.500000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 3 c=1.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000" +KFI1 +KFF3
frames "+KFF3 alone starts at frame 1" \
"F 1 c=0.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 2 c=0.500000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 3 c=1.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000" +KFF3
frames "+KI2 +KF4" \
"F 1 c=2.000000 cd=1.000000 on=1 if=1 ff=3 ic=2.000000 fc=4.000000
F 2 c=3.000000 cd=1.000000 on=1 if=1 ff=3 ic=2.000000 fc=4.000000
F 3 c=4.000000 cd=1.000000 on=1 if=1 ff=3 ic=2.000000 fc=4.000000" +KFI1 +KFF3 +KI2 +KF4
frames "+K is replaced by the frame's clock" \
"F 1 c=0.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 2 c=0.500000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000
F 3 c=1.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000" +K0.5 +KFI1 +KFF3
frames "cyclic: one more frame in the clock, the last not rendered" \
"F 1 c=0.000000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 2 c=0.250000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 3 c=0.500000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 4 c=0.750000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000" +KFI1 +KFF4 +KC
frames "cyclic from frame 0" \
"F 0 c=1.000000 cd=0.400000 on=1 if=0 ff=5 ic=1.000000 fc=3.000000
F 1 c=1.400000 cd=0.400000 on=1 if=0 ff=5 ic=1.000000 fc=3.000000
F 2 c=1.800000 cd=0.400000 on=1 if=0 ff=5 ic=1.000000 fc=3.000000
F 3 c=2.200000 cd=0.400000 on=1 if=0 ff=5 ic=1.000000 fc=3.000000
F 4 c=2.600000 cd=0.400000 on=1 if=0 ff=5 ic=1.000000 fc=3.000000" +KFI0 +KFF4 +KC +KI1 +KF3
frames "subset +SF2 +EF3" \
"F 2 c=0.250000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 3 c=0.500000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000" +KFI1 +KFF5 +SF2 +EF3
frames "subset as fractions" \
"F 2 c=0.111111 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000
F 3 c=0.222222 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000
F 4 c=0.333333 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000
F 5 c=0.444444 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000
F 6 c=0.555556 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000
F 7 c=0.666667 cd=0.111111 on=1 if=1 ff=10 ic=0.000000 fc=1.000000" +KFI1 +KFF10 +SF0.25 +EF0.75
frames "a subset beyond the final frame (POV-Ray renders it)" \
"F 5 c=2.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000" +KFI1 +KFF3 +SF5
frames "a subset end before its start renders the start" \
"F 3 c=1.000000 cd=0.500000 on=1 if=1 ff=3 ic=0.000000 fc=1.000000" +KFI1 +KFF3 +SF3 +EF1
cat > anim.ini <<'INI'
Initial_Frame=1
Final_Frame=3
Initial_Clock=1
Final_Clock=2
Subset_Start_Frame=2
Subset_End_Frame=3
Cyclic_Animation=on
INI
frames "the .ini animation settings" \
"F 2 c=1.333333 cd=0.333333 on=1 if=1 ff=4 ic=1.000000 fc=2.000000
F 3 c=1.666667 cd=0.333333 on=1 if=1 ff=4 ic=1.000000 fc=2.000000" anim.ini
printf 'Initial_Frame=1\nFinal_Frame=5\nFrame_Step=2\n' > step.ini
frames "Frame_Step=2" \
"F 1 c=0.000000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 3 c=0.500000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000
F 5 c=1.000000 cd=0.250000 on=1 if=1 ff=5 ic=0.000000 fc=1.000000" step.ini

# final frame before the initial one: POV-Ray renders the initial frame only, and with one
# frame the clock divides by zero (POV-Ray prints -nan and inf); prt warns about both
frames "+KFI3 +KFF1" \
"F 3 c=-nan cd=inf on=1 if=3 ff=3 ic=0.000000 fc=1.000000" +KFI3 +KFF1
if grep -qx "prt: warning: Final_Frame 1 is before Initial_Frame 3; POV-Ray renders frame 3 only" err.txt
then ok; else bad "+KFI3 +KFF1: no warning"; cat err.txt; fi
if grep -qx "prt: warning: the animation has one frame (Initial_Frame = Final_Frame = 3): clock and clock_delta are not numbers, as in POV-Ray" err.txt
then ok; else bad "+KFI3 +KFF1: no one-frame warning"; fi
run clock.pov +W8 +H6 -F +KFI3 +KFF1 -q
if [ -s err.txt ]; then bad "-q still warns: $(cat err.txt)"; else ok; fi

# ---- output files: POV-Ray's numbering -------------------------------------------------------
run clock.pov +W8 +H6 +KFI1 +KFF3 -q
expect_status 0 "frames 1 to 3"
for f in clock1.png clock2.png clock3.png; do expect_file $f "frames 1 to 3"; done
expect_no_file clock.png "frames 1 to 3"
rm -f clock*.png
run clock.pov +W8 +H6 +KFI8 +KFF10 -q
for f in clock08.png clock09.png clock10.png; do expect_file $f "frames 8 to 10"; done
rm -f clock*.png
run clock.pov +W8 +H6 +KFI1 +KFF9 +KC +SF8 -q
for f in clock08.png clock09.png; do expect_file $f "cyclic 1 to 9: the digits of frame 10"; done
rm -f clock*.png
run clock.pov +W8 +H6 +KFI1 +KFF2 +Oout7 -q
for f in out71.png out72.png; do expect_file $f "+Oout7"; done
run clock.pov +W8 +H6 +KFI1 +KFF2 -o sub.tga -q
for f in sub1.tga sub2.tga; do expect_file $f "-o sub.tga"; done
run clock.pov +W8 +H6 +KFI1 +KFF2 +SF2
if grep -qx "prt: frame 2 (1 of 1), writing clock2.png" err.txt; then ok; else
    bad "the frame line: $(grep '^prt: frame' err.txt)"; fi
expect_no_file clock1.png "+SF2"

# ---- errors ----------------------------------------------------------------------------------
usage_error "prt: bad number in option '+Kabc'" clock.pov +Kabc
usage_error "prt: bad number in option '+K'" clock.pov +K
usage_error "prt: bad number in option '+KFIx'" clock.pov +KFIx
usage_error "prt: bad number in 'Clock=abc'" clock.pov Clock=abc
usage_error "prt: value out of range in option '+SF-1' (0 to 1e+09)" clock.pov +SF-1
usage_error "prt: unknown option '+KCx'" clock.pov +KCx
printf 'Final_Frame=three\n' > bad.ini
usage_error "prt: bad.ini:1: bad number in 'Final_Frame=three'" clock.pov bad.ini

finish

#!/bin/sh
# usage.sh — every usage error of the command line: exit status 2 and its exact message.
. "${srcdir:-.}/tests/cli/lib.sh"

S=$DATA/sphere.pov

usage_error "prt: unknown option '+Zfoo'" +Zfoo "$S"
usage_error "prt: unknown option '+Zfoo'" "$S" +Zfoo
usage_error "prt: unknown option '--frobnicate'" --frobnicate "$S"
usage_error "prt: unknown option '--frobnicate=3'" --frobnicate=3 "$S"
usage_error "prt: unknown option '+Vx'" +Vx "$S"
usage_error "prt: unknown option '+UAx'" +UAx "$S"
usage_error "prt: unknown option '-'" - "$S"
usage_error "prt: no scene file given (try 'prt --help')"
usage_error "prt: no scene file given (try 'prt --help')" +W100 +H100
usage_error "prt: more than one scene file: 'a.pov' and 'b.pov'" a.pov b.pov
usage_error "prt: more than one scene file: 'a.pov' and 'b.pov'" +Ia.pov b.pov
usage_error "prt: bad number in option '+Wabc'" "$S" +Wabc
usage_error "prt: bad number in option '+W'" "$S" +W
usage_error "prt: bad number in option '+H12.5'" "$S" +H12.5
usage_error "prt: value out of range in option '+W0' (1 to 65536)" "$S" +W0
usage_error "prt: bad number in option '+A2x'" "$S" +A2x
usage_error "prt: value out of range in option '+A5' (0 to 3)" "$S" +A5
usage_error "prt: value out of range in option '+AM3' (1 to 2)" "$S" +AM3
usage_error "prt: value out of range in option '+R0' (1 to 9)" "$S" +R0
usage_error "prt: bad number in option '+Jx'" "$S" +Jx
usage_error "prt: bad number in option '+WTfour'" "$S" +WTfour
usage_error "prt: value out of range in option '+Q12' (0 to 11)" "$S" +Q12
usage_error "prt: bad number in option '+Kabc'" "$S" +Kabc
usage_error "prt: bad number in option '+SRx'" "$S" +SRx
usage_error "prt: unknown output file type 'Z' in option '+FZ'" "$S" +FZ
usage_error "prt: value out of range in option '+FN32' (5 to 16)" "$S" +FN32
usage_error "prt: option '+L' needs a directory" "$S" +L
usage_error "prt: option '+O' needs a file name" "$S" +O
usage_error "prt: option '+I' needs a file name" +I
usage_error "prt: option '--width' needs a value" "$S" --width
usage_error "prt: option '-o' needs a value" "$S" -o
usage_error "prt: option '-W' needs a value" "$S" -W
usage_error "prt: option '-I' needs a value" "$S" -I
usage_error "prt: bad number 'abc' for option '--width'" "$S" --width=abc
usage_error "prt: bad number 'abc' for option '-H'" "$S" -H abc
usage_error "prt: value out of range for option '--height' (1 to 65536)" "$S" --height 0
usage_error "prt: value out of range for option '--threads' (0 to 1024)" "$S" --threads -1
usage_error "prt: option '--quiet' takes no value" "$S" --quiet=yes
usage_error "prt: option '--output' needs a file name" "$S" --output=
usage_error "prt: option '--diff' is only for 'prt compare'" "$S" --diff heat.png
usage_error "prt: option '--min-psnr' is only for 'prt compare'" "$S" --min-psnr 30
usage_error "prt: option '--dump-tokens' cannot be combined with another --dump option" \
    "$S" --dump-ast --dump-tokens
usage_error "prt: option '--dump-ast' cannot be used with 'prt compare'" compare "$S" --dump-ast
usage_error "prt: bad number 'x' for option '--min-psnr'" compare "$S" --min-psnr x
usage_error "prt: value out of range for option '--max-off' (0 to 1)" compare "$S" --max-off 2
usage_error "prt: no scene file given (try 'prt --help')" compare
# INI-style settings on the command line
usage_error "prt: bad number in 'Width=abc'" "$S" Width=abc
usage_error "prt: value out of range in 'Antialias_Depth=10' (1 to 9)" "$S" Antialias_Depth=10
usage_error "prt: unknown option 'Foo_Bar'" "$S" Foo_Bar=1
usage_error "prt: bad declaration 'Declare=X' (expected Declare=Name=Value)" "$S" Declare=X
usage_error "prt: bad declaration 'Declare==1' (expected Declare=Name=Value)" "$S" Declare==1
usage_error "prt: unknown output file type in 'Output_File_Type=Q'" "$S" Output_File_Type=Q
usage_error "prt: cannot read 'missing.ini': No such file or directory" "$S" missing.ini

# a usage error writes no image
run "$S" +Wabc +Oshould_not_exist.png
expect_no_file should_not_exist.png "usage error"

# a scene file that does not exist is not a usage error but a failed run (1)
run nosuch.pov
expect_status 1 "missing scene"
expect_err "prt: cannot read scene file 'nosuch.pov': No such file or directory" "missing scene"

finish

#!/bin/sh
# ini.sh — POV-Ray .ini files on the command line: settings, comments, sections, switches,
# nesting, precedence, and their error messages with file and line.
. "${srcdir:-.}/tests/cli/lib.sh"
need_oiiotool

cp "$DATA/declare.pov" "$DATA/sphere.pov" .

# render.ini: Width 48, Height 36, type T (TGA), Declare=Red=0.5
run declare.pov "$DATA/render.ini" -q
expect_status 0 "render.ini"
expect_image declare.tga "48x36 3 targa" "render.ini"
# Red=0.5 reached the scene: sRGB(0.5) = 188
px=$(pixel declare.tga 24 18)
case $px in "187 0 0"|"188 0 0"|"189 0 0") ok ;; *) bad "Declare from ini: centre pixel '$px'" ;; esac
rm -f declare.tga

# options after the ini file override it; before it, the ini wins (last one counts)
run declare.pov "$DATA/render.ini" +W20 -q
expect_image declare.tga "20x36 3 targa" "+W after the ini"
rm -f declare.tga
run +W20 declare.pov "$DATA/render.ini" -q
expect_image declare.tga "48x36 3 targa" "+W before the ini"
rm -f declare.tga

# an ini file with everything: sections, quotes, switch lines, a nested ini, Input_File_Name
cat > nested.ini <<'INI'
Output_File_Type=N   ; back to PNG
Output_Alpha=on
INI
cat > all.ini <<INI
; a comment line
[Section One]
Input_File_Name="sphere.pov"
Output_File_Name=from_ini.png
+W32 +H24 -D
nested.ini
[Another]
Library_Path=$DATA/incdir
Antialias=on
Antialias_Threshold=0.2
Antialias_Depth=2
Sampling_Method=1
Jitter=off
Jitter_Amount=0.5
Work_Threads=2
Quality=9
Clock=0.5
Initial_Frame=1
Final_Frame=1   ; frames 1 to 1: one image (animations: tests/cli/animation.sh)
Initial_Clock=0
Final_Clock=1
Verbose=off
Display=false
INI
run all.ini -q
expect_status 0 "all.ini"
expect_image from_ini.png "32x24 4 png" "all.ini"
if [ -s err.txt ]; then bad "all.ini: stderr not empty: $(cat err.txt)"; else ok; fi

# an ini named without its extension (POV-Ray: MYOPTS means myopts.ini)
rm -f from_ini.png
run all -q
expect_image from_ini.png "32x24 4 png" "ini without extension"

# Key=Value settings straight on the command line
run sphere.pov Width=40 Height=30 Output_File_Name=kv.png -q
expect_image kv.png "40x30 3 png" "Key=Value on the command line"

# errors name the file and line; exit status 2; nothing rendered
printf 'Width=40\nFoo_Bar=1\n' > unknown.ini
run sphere.pov unknown.ini +Onothing.png
expect_status 2 "unknown ini key"
expect_err "prt: unknown.ini:2: unknown option 'Foo_Bar'" "unknown ini key"
expect_no_file nothing.png "unknown ini key"

printf '; ok\n\nHeight=abc\n' > badnum.ini
run sphere.pov badnum.ini
expect_status 2 "bad number in ini"
expect_err "prt: badnum.ini:3: bad number in 'Height=abc'" "bad number in ini"

printf 'garbage\n' > garbage.ini
run sphere.pov garbage.ini
expect_status 2 "garbage line"
expect_err "prt: garbage.ini:1: unexpected 'garbage' (expected Key=Value, a switch or an .ini file)" "garbage line"

printf '+W10 +Zfoo\n' > badswitch.ini
run sphere.pov badswitch.ini
expect_status 2 "bad switch in ini"
expect_err "prt: badswitch.ini:1: unknown option '+Zfoo'" "bad switch in ini"

printf 'Declare=NoValue\n' > baddecl.ini
run sphere.pov baddecl.ini
expect_status 2 "bad Declare in ini"
expect_err "prt: baddecl.ini:1: bad declaration 'Declare=NoValue' (expected Declare=Name=Value)" "bad Declare in ini"

printf 'Output_File_Type=Z\n' > badtype.ini
run sphere.pov badtype.ini
expect_status 2 "bad type in ini"
expect_err "prt: badtype.ini:1: unknown output file type in 'Output_File_Type=Z'" "bad type in ini"

printf 'self.ini\n' > self.ini
run sphere.pov self.ini
expect_status 2 "ini including itself"
expect_err "prt: self.ini: ini files nested too deeply" "ini including itself"

run sphere.pov nosuch.ini
expect_status 2 "missing ini"
expect_err "prt: cannot read 'nosuch.ini': No such file or directory" "missing ini"

finish

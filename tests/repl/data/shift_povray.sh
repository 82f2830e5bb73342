#!/bin/sh
# shift_povray.sh — a stand-in for povray (prt compare --signature --povray): moves the first
# sphere of the flat scene it is given, so the comparison must fail.
for a; do case $a in +I*) f=${a#+I};; esac; done
sed -i 's/^sphere { </sphere { <0.3+/' "$f"
exec povray "$@"

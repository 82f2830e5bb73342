#!/bin/sh
# sig_golden.sh — prt compare --signature on every golden scene of tests/scenes: the first object
# along each pixel's ray matches POV-Ray's flat-colour render (at most 0.1 % of the pixels away
# from object edges differ).
. "${srcdir:-.}/tests/repl/lib.sh"
if ! command -v povray >/dev/null 2>&1; then
    echo "povray is not installed: skipped"
    exit 77
fi
for f in "$srcdir"/tests/scenes/*.pov; do
    name=$(basename "$f")
    case "$name" in
    cam_normal*.pov)
        # a camera normal {} perturbs the primary rays; the flat-colour scene that
        # `compare --signature` writes for POV-Ray (cli/sig_export.c) has no way to carry the
        # perturbation pattern, so POV-Ray's signature would be of a different camera
        echo "# $name: not compared (camera normal is not exported to the flat-colour scene)"
        continue ;;
    esac
    (cd "$(dirname "$f")" && "$PRT" compare --signature "$name" +W160 +H120) >out.txt 2>err.txt
    rc=$?
    if [ $rc -eq 0 ] && grep -q '^result PASS' out.txt; then ok
    else bad "$name: signature differs from POV-Ray's"; cat out.txt err.txt; fi
done
finish

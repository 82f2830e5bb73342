#!/bin/sh
# module.sh — the OpenImageIO module prt-oiio.so: loaded only by runs that read or write an
# image (the dynamic loader's own trace, LD_DEBUG=files, says what was loaded), its exact
# message when it cannot be loaded, and that such a failure leaves no file behind.
. "${srcdir:-.}/tests/cli/lib.sh"

cp "$DATA/sphere.pov" "$DATA/syntax.pov" .

# loads ARGS...: 0 when running prt with ARGS dlopen()s prt-oiio.so
loads() {
    LD_DEBUG=files "$PRT" "$@" >/dev/null 2>ld.txt
    grep -q 'file=[^ ]*prt-oiio\.so .*dynamically loaded' ld.txt
}
no_load() {
    if loads "$@"; then bad "prt $*: loaded the image module"; else ok; fi
}
if ! loads sphere.pov +W8 +H6 -q -o probe.png; then
    echo "SKIP: LD_DEBUG=files shows no dlopen() here"
    exit 77
fi
ok
rm -f probe.png

# no image, no module: version, help, dumps, usage errors, -F, a missing scene
no_load --version
no_load --help
no_load sphere.pov --dump-tokens
no_load sphere.pov --dump-ast
no_load sphere.pov --dump-graph
no_load +Zfoo sphere.pov
no_load
no_load sphere.pov +W8 +H6 -q -F
no_load nosuch.pov +W8 +H6 -q
# writing an image loads it, also when the scene then fails (the load was started early)
if loads sphere.pov +W8 +H6 -q -o a.tga; then ok; else bad "a TGA render did not load the module"; fi
if loads syntax.pov +W8 +H6 -q -o b.png; then ok; else bad "a failing render did not load the module"; fi
rm -f ld.txt a.tga

# the module cannot be loaded: exit status 1, the loader's reason, no image, no temporary
PRT_OIIO_MODULE=$WORK/missing/prt-oiio.so "$PRT" sphere.pov +W8 +H6 -q -o m.png >out.txt 2>err.txt
rc=$?
expect_status 1 "missing module"
expect_err "prt: cannot load the image module prt-oiio.so: $WORK/missing/prt-oiio.so: cannot open shared object file: No such file or directory" \
    "missing module"
expect_no_file m.png "missing module"
no_temporaries "missing module"
# a library that is not the module
libc=$(ldd "$PRT" | sed -n 's/.*libc\.so\.6 => \([^ ]*\).*/\1/p')
if [ -n "$libc" ]; then
    PRT_OIIO_MODULE=$libc "$PRT" sphere.pov +W8 +H6 -q -o m.png >out.txt 2>err.txt
    rc=$?
    expect_status 1 "not a module"
    expect_err "prt: cannot load the image module prt-oiio.so: $libc: undefined symbol: prt_oiio_write" \
        "not a module"
    expect_no_file m.png "not a module"
fi
# a scene error stays the error reported (the module is not needed then)
PRT_OIIO_MODULE=$WORK/missing/prt-oiio.so "$PRT" syntax.pov +W8 +H6 -q -o s.png >out.txt 2>err.txt
rc=$?
expect_status 1 "scene error, missing module"
if grep -q 'prt-oiio' err.txt; then bad "scene error, missing module: $(cat err.txt)"; else ok; fi
# and a run that writes no image does not need it
PRT_OIIO_MODULE=$WORK/missing/prt-oiio.so "$PRT" sphere.pov +W8 +H6 -q -F >out.txt 2>err.txt
rc=$?
expect_status 0 "-F, missing module"

finish

# Makefile.am — the one (non-recursive) makefile; each module lists its files in its own .am
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(srcdir) -I$(builddir) -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE
AM_CFLAGS = -std=c11 -ffp-contract=off -Wall -Wextra -Wno-unused-parameter $(SAN_FLAGS)
AM_CXXFLAGS = -std=c++17 -ffp-contract=off -Wall $(SAN_FLAGS) $(OIIO_CFLAGS)
AM_LDFLAGS = $(SAN_FLAGS)

bin_PROGRAMS = prt
noinst_LIBRARIES = libprt.a
prt_SOURCES =
libprt_a_SOURCES =
nodist_libprt_a_SOURCES =
prt_LDADD = libprt.a $(OIIO_LIBS) -lpthread -lm
BUILT_SOURCES =
CLEANFILES =
EXTRA_DIST =
TESTS =
check_PROGRAMS =
TEST_EXTENSIONS =
noinst_SCRIPTS =

include lexer/lexer.am
include parser/parser.am
include eval/core.am
include eval/build.am
include eval/texture.am
include render/geom.am
include render/trace.am
include render/pattern.am
include render/mesh.am
include eval/image.am
include eval/function.am
include render/filter.am
include render/raytree.am
include cli/cli.am
include cli/repl.am
include tests/tests.am

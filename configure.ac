dnl configure.ac — prt: a POV-Ray-compatible scene interpreter and Whitted ray tracer
AC_INIT([prt], [0.1.0], [], [prt])
AC_CONFIG_SRCDIR([lexer/source.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Wno-portability silent-rules])
AM_SILENT_RULES([yes])
AC_PROG_CC
AC_PROG_CXX
AM_PROG_AR
AC_PROG_RANLIB

AC_PATH_PROG([BISON], [bison])
AC_PATH_PROG([FLEX], [flex])
AS_IF([test -z "$BISON"], [AC_MSG_ERROR([bison is required])])
AS_IF([test -z "$FLEX"], [AC_MSG_ERROR([flex is required])])
AC_PATH_PROG([POVRAY], [povray])

PKG_CHECK_MODULES([OIIO], [OpenImageIO])
PKG_CHECK_MODULES([CMOCKA], [cmocka])
PKG_CHECK_MODULES([EDIT], [libedit])
AC_CHECK_LIB([pthread], [pthread_create], [], [AC_MSG_ERROR([pthreads are required])])
AC_CHECK_LIB([m], [cos])

AC_ARG_ENABLE([asan], AS_HELP_STRING([--enable-asan], [build with AddressSanitizer]))
AC_ARG_ENABLE([ubsan], AS_HELP_STRING([--enable-ubsan], [build with UndefinedBehaviorSanitizer]))
SAN_FLAGS=""
AS_IF([test "x$enable_asan" = xyes], [SAN_FLAGS="$SAN_FLAGS -fsanitize=address -fno-omit-frame-pointer"])
AS_IF([test "x$enable_ubsan" = xyes], [SAN_FLAGS="$SAN_FLAGS -fsanitize=undefined -fno-sanitize-recover=undefined"])
AC_SUBST([SAN_FLAGS])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT

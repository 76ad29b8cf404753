AC_PREREQ([2.69])
AC_INIT([snell], [0.1.0], [], [snell])
AC_CONFIG_SRCDIR([src/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

dnl Default optimisation (CFLAGS given to configure replace it): -O3
dnl renders the bench scenes 6-10% faster than the usual -O2, with
dnl bit-identical pictures.
AS_IF([test "x${CFLAGS+set}" != xset], [CFLAGS="-g -O3"; default_cflags=yes], [default_cflags=no])
AC_PROG_CC
AC_PROG_CXX
AM_PROG_AR
AC_PROG_RANLIB

dnl -fno-math-errno: nothing reads errno after a maths call, and without
dnl the errno path sqrt and friends inline (same results).
AX_CFLAGS="-std=c11 -Wall -Wextra -fno-math-errno"
AC_SUBST([AX_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes], [
  SAN_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  CFLAGS="$CFLAGS $SAN_FLAGS"; CXXFLAGS="$CXXFLAGS $SAN_FLAGS"; LDFLAGS="$LDFLAGS $SAN_FLAGS"
])
dnl Link-time optimisation of the program itself (default with the default
dnl CFLAGS and no sanitizers): the per-ray path crosses folders (the matrix
dnl helpers of base/vec.c, shading calling patterns calling noise), and
dnl inlining across them made the bench scenes 4-16% faster in CPU time,
dnl with identical pictures (no FMA without -march, so nothing contracts).
dnl The objects are fat: the tests' programs link their ordinary code, so
dnl only src/snell pays for the whole-program link.
AC_ARG_ENABLE([lto],
  [AS_HELP_STRING([--enable-lto], [link src/snell with link-time optimisation (default: yes with the default CFLAGS and no sanitizers)])],
  [], [AS_IF([test "x$default_cflags" = xyes && test "x$enable_sanitizers" != xyes], [enable_lto=yes], [enable_lto=no])])
LTO_LDFLAGS=
NO_LTO_LDFLAGS=
AS_IF([test "x$enable_lto" = xyes], [
  AC_LANG_PUSH([C])
  lto_save_CFLAGS=$CFLAGS; lto_save_LDFLAGS=$LDFLAGS
  CFLAGS="$CFLAGS -flto=auto -ffat-lto-objects"; LDFLAGS="$LDFLAGS -flto=auto"
  AC_MSG_CHECKING([whether $CC links with -flto=auto])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])], [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no]); enable_lto=no])
  CFLAGS=$lto_save_CFLAGS; LDFLAGS=$lto_save_LDFLAGS
  AC_LANG_POP([C])
])
AS_IF([test "x$enable_lto" = xyes], [
  CFLAGS="$CFLAGS -flto=auto -ffat-lto-objects"
  LTO_LDFLAGS="-flto=auto"
  NO_LTO_LDFLAGS="-fno-lto"
])
AC_SUBST([LTO_LDFLAGS])
AC_SUBST([NO_LTO_LDFLAGS])
dnl A test build: SNELL_FAIL_ALLOC=N fails snell's N-th allocation (src/base/alloc_inject.c).
AC_ARG_ENABLE([alloc-inject],
  [AS_HELP_STRING([--enable-alloc-inject], [honour SNELL_FAIL_ALLOC=N, failing the N-th allocation (default: with --enable-sanitizers)])],
  [], [enable_alloc_inject=$enable_sanitizers])
AM_CONDITIONAL([ALLOC_INJECT], [test "x$enable_alloc_inject" = xyes])

AX_PTHREAD_FLAGS="-pthread"
CFLAGS="$CFLAGS -pthread"
LDFLAGS="$LDFLAGS -pthread"
AC_SEARCH_LIBS([sqrt], [m])
dnl PNG, what nearly every render writes, goes through libpng, linked into
dnl every program (it loads in a millisecond; everything that links
dnl libsnell.a may read or write a PNG).
PKG_CHECK_MODULES([PNG], [libpng >= 1.6])
CPPFLAGS="$CPPFLAGS $PNG_CFLAGS"
LIBS="$LIBS $PNG_LIBS"
dnl Fonts for `text` go through FreeType (geometry/text.c).
PKG_CHECK_MODULES([FREETYPE], [freetype2])
CPPFLAGS="$CPPFLAGS $FREETYPE_CFLAGS"
LIBS="$LIBS $FREETYPE_LIBS"
dnl Other image formats go through OpenImageIO, in a module (snell-oiio.so) that image.c
dnl loads with dlopen when it is needed, so snell does not link it.
AC_SEARCH_LIBS([dlopen], [dl], [], [AC_MSG_ERROR([dlopen is required])])
PKG_CHECK_MODULES([OIIO], [OpenImageIO])
PKG_CHECK_MODULES([CMOCKA], [cmocka], [have_cmocka=yes], [have_cmocka=no])
AM_CONDITIONAL([HAVE_CMOCKA], [test "x$have_cmocka" = xyes])

dnl Where POV-Ray's standard include files live (colors.inc, ...); used as
dnl the last library path, so #include "colors.inc" works out of the box.
AC_ARG_WITH([povray-includes],
  [AS_HELP_STRING([--with-povray-includes=DIR], [POV-Ray include directory @<:@/usr/share/povray-3.7/include@:>@])],
  [POV_INCLUDE_DIR="$withval"], [POV_INCLUDE_DIR=/usr/share/povray-3.7/include])
AC_DEFINE_UNQUOTED([POV_INCLUDE_DIR], ["$POV_INCLUDE_DIR"], [POV-Ray include directory])

AC_PATH_PROG([POVRAY], [povray], [povray])
AC_PATH_PROG([OIIOTOOL], [oiiotool], [oiiotool])

AC_CONFIG_HEADERS([config.h])
AC_CONFIG_FILES([Makefile])
AC_OUTPUT

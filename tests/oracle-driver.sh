#!/bin/sh
# oracle-driver.sh: one oracle test. automake runs it once per
# tests/oracle/*.pov as `oracle-driver.sh TOP_BUILDDIR scene.pov`; it hands
# the scene to snell-compare at 160x120 with the scene's own extra options,
# read from a `// snell-test: ...` comment line (switches such as
# `+A0.3 -J`, or snell-compare options such as `--png8`).
#
# snell-compare's exit status becomes automake's: 0 pass, 1 fail; POV-Ray
# failing on the scene (3) or bad usage (2) is a hard error (99), because
# then the scene itself is broken and no XFAIL may hide it; no povray at
# all is a skip (77).
if [ $# -ne 2 ]; then
	echo "usage: $0 TOP_BUILDDIR scene.pov" >&2
	exit 99
fi
top_builddir=$1
scene=$2

POVRAY=${POVRAY:-povray}
if ! command -v "$POVRAY" >/dev/null 2>&1; then
	echo "SKIP: $POVRAY not found, so there is no oracle"
	exit 77
fi
export POVRAY
SNELL=${SNELL:-$top_builddir/src/snell}
export SNELL

extra=$(sed -n 's|^[ 	]*//[ 	]*snell-test:||p' "$scene" | head -n 1)

# $extra is split into words on purpose: it holds several options.
# shellcheck disable=SC2086
"$top_builddir/src/snell-compare" \
	--cache "$top_builddir/tests/oracle-cache" \
	--report "$top_builddir/tests/report" \
	"$scene" +W160 +H120 $extra
status=$?
case $status in
0 | 1) exit $status ;;
*) exit 99 ;;
esac

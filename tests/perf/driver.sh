#!/bin/sh
# tests/perf/driver.sh: the performance regression check. Counts the
# instructions snell executes on one small bench scene (valgrind's
# cachegrind without cache simulation: deterministic, where times on a
# shared machine are not) and fails when they exceed the committed
# baseline (tests/perf/baseline.txt) by more than the margin.
#
# Usage (make check runs it): driver.sh SNELL CASE.perf
#        driver.sh SNELL --measure CASE.perf   (prints NAME COUNT)
# A case file names the scene and snell's switches:
#     scene: bench/scenes/sombrero.pov
#     args: +W40 +H30 +A0.3 -J
# Exit 0 pass, 1 slower than the margin, 77 skip (no valgrind, or a build
# unlike the one the baseline was counted with), 99 hard error.
set -u
margin=${PERF_MARGIN:-5}           # per cent
top=${srcdir:-.}
snell=$1
shift
measure=0
[ "$1" = --measure ] && { measure=1; shift; }
case=$1
name=$(basename "$case" .perf)
here=$(dirname "$case")
baseline=$here/baseline.txt

command -v valgrind >/dev/null || { echo "SKIP: valgrind not installed (tools/install-deps.sh installs it)"; exit 77; }
scene=$(sed -n 's/^scene: *//p' "$case")
args=$(sed -n 's/^args: *//p' "$case")
[ -n "$scene" ] || { echo "ERROR: $case names no scene"; exit 99; }

# What the count depends on besides the source: the compiler and its flags.
fingerprint() {
	cc_line=$(${CC:-cc} --version 2>/dev/null | head -n 1)
	flags=$(sed -n 's/^CFLAGS = //p' "${BUILDDIR:-.}/Makefile" 2>/dev/null)
	echo "$cc_line | $flags"
}

# (SNELL_NO_AVX2: the noise's SSE2 path whatever the host, so that the
# count does not depend on the machine's vector unit, as CI's may lack AVX2)
out=$(SNELL_NO_AVX2=1 valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null \
	"$snell" "+I$top/$scene" "+L$top/$(dirname "$scene")" -F -D +WT1 $args 2>&1 >/dev/null) ||
	{ echo "ERROR: snell under valgrind failed:"; echo "$out" | tail -n 20; exit 99; }
count=$(echo "$out" | sed -n 's/.*I *refs: *\([0-9,]*\).*/\1/p' | tr -d ,)
[ -n "$count" ] || { echo "ERROR: no instruction count in valgrind's output"; echo "$out" | tail -n 5; exit 99; }
if [ $measure = 1 ]; then
	echo "$name $count"
	exit 0
fi

fp=$(fingerprint)
base_fp=$(sed -n 's/^build: //p' "$baseline")
if [ "$fp" != "$base_fp" ]; then
	echo "SKIP: the baseline was counted with '$base_fp', this build is '$fp'"
	echo "($name: $count instructions)"
	exit 77
fi
base=$(awk -v n="$name" '$1 == n { print $2 }' "$baseline")
[ -n "$base" ] || { echo "ERROR: $name has no line in $baseline (see tests/perf/README.md)"; exit 99; }
verdict=$(awk -v c="$count" -v b="$base" -v m="$margin" 'BEGIN {
	r = c / b; printf "%.4f %s", r, (r > 1 + m / 100) ? "slower" : "ok" }')
ratio=${verdict% *}
echo "$name: $count instructions, baseline $base, ratio $ratio (margin $margin%)"
case $verdict in
*slower)
	echo "FAIL: $name costs more than $margin% over the baseline."
	echo "If that is intended, update the baseline (tests/perf/README.md):"
	echo "  tests/perf/update-baseline.sh BUILD_DIR"
	exit 1 ;;
esac
exit 0

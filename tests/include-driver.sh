#!/bin/sh
# include-driver.sh TOP_BUILDDIR scene.val: one include-library value test.
#
# The scene calls macros and functions of POV-Ray's include files and
# prints each result with #debug on a line that starts with "@ " (and
# math.inc's GetStats prints its own lines). scene.expected beside it is
# POV-Ray 3.7.0.10's debug output for the same scene, written by
# tests/include/update-expected.sh and committed. snell parses the scene
# and must print the same lines; numbers may differ by 1e-9 relative (the
# last printed digit), anything else must be equal word for word. A line
# that starts with "@~ " is a bounding box (min_extent, max_extent), which
# POV-Ray keeps in single precision: there numbers may differ by 1e-6 of
# their size (a few float steps: snell's rotation matrices are exact at
# whole multiples of 30 and 45 degrees, POV-Ray's are not).
set -u
if [ $# -ne 2 ]; then
	echo "usage: $0 TOP_BUILDDIR scene.val" >&2
	exit 99
fi
top_builddir=$1
scene=$2
expected=${scene%.val}.expected
if [ ! -f "$expected" ]; then
	echo "$expected: missing (run tests/include/update-expected.sh)" >&2
	exit 99
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/snell-inc.XXXXXX") || exit 99
trap 'rm -rf "$dir"' EXIT
pattern='^(@ |@~ |N      = |Mean   = |Min    = |Max    = |StdDev = )'
# (POV-Ray wraps its debug stream at 80 columns: at the last space within
# the last 20, which then starts the next line, else after the 80th
# character. So a line that starts with a space continues the line before
# it, and so does one after a line of exactly 80 unless it starts a value,
# with "@": a line of 80 may also be a whole one.)
awk 'NR > 1 && (/^ / || (plen == 80 && !/^@/)) { line = line $0; plen = length($0); next }
     NR > 1 { print line } { line = $0; plen = length($0) }
     END { if (NR) print line }' "$expected" | grep -E "$pattern" > "$dir/want"
# (run on a copy in the temporary folder: a scene may write files, and
# writes are allowed below the scene's folder)
cp "$scene" "$dir/case.val" || exit 99
snell=$(cd "$top_builddir/src" && pwd)/snell
(cd "$dir" && "$snell" --parse-only +Icase.val > out 2>&1)
status=$?
grep -E "$pattern" "$dir/out" > "$dir/got"
if [ "$status" != 0 ]; then
	echo "snell exited with $status:"
	grep -v -E "$pattern" "$dir/out" | head -20
fi
awk '
function num(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
function same(a, b,   d, m) {
	if (a == b) return 1
	if (!num(a) || !num(b)) return 0
	d = a - b; if (d < 0) d = -d
	m = a < 0 ? -a : a; if (b > m) m = b; if (-b > m) m = -b
	if (m < 1) m = 1
	return d <= tol * m
}
NR == FNR { want[NR] = $0; nwant = NR; next }
{
	ngot = FNR
	if (FNR > nwant) { print "extra: " $0; bad = 1; next }
	w = want[FNR]
	n1 = split(w, a, /[ ,<>]+/); n2 = split($0, b, /[ ,<>]+/)
	ok = n1 == n2
	tol = w ~ /^@~ / ? 1e-6 : 1e-9
	for (i = 1; ok && i <= n1; i++) if (!same(a[i], b[i])) ok = 0
	if (!ok) { print "povray: " w; print "snell:  " $0; bad = 1 }
}
END {
	for (i = ngot + 1; i <= nwant; i++) { print "missing: " want[i]; bad = 1 }
	printf "%d lines compared\n", nwant
	exit bad || 0
}' "$dir/want" "$dir/got" || exit 1
[ "$status" = 0 ] || exit 1
exit 0

#!/bin/sh
# update-expected.sh [scene.val ...]: write each include-library value
# scene's .expected file from POV-Ray's own #debug output (all scenes in
# this folder by default). Run it only with the reference POV-Ray 3.7.0.10
# installed, and commit the .expected files it writes.
set -eu
cd "$(dirname "$0")"
[ $# -gt 0 ] || set -- *.val
for scene; do
	out=${scene%.val}.expected
	tmp=$(mktemp -d "${TMPDIR:-/tmp}/snell-inc.XXXXXX")
	cp "$scene" "$tmp/case.val"
	(cd "$tmp" && povray +Icase.val +W32 +H24 -D +WT1 -F +GDdebug.txt -GR -GS -GW >/dev/null 2>&1) || {
		echo "$scene: povray failed" >&2; rm -rf "$tmp"; exit 1; }
	mv "$tmp/debug.txt" "$out"
	rm -rf "$tmp"
	echo "$out: $(grep -c '^@' "$out") values"
done

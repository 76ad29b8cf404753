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
	povray +I"$scene" +W32 +H24 -D +WT1 -F +GD"$out.tmp" -GR -GS -GW >/dev/null 2>&1 || {
		echo "$scene: povray failed" >&2; rm -f "$out.tmp"; exit 1; }
	mv "$out.tmp" "$out"
	echo "$out: $(grep -c '^@ ' "$out") values"
done

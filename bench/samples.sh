#!/bin/sh
# bench/samples.sh: POV-Ray's own sample scenes, rendered by both at 160x120
# and compared with snell-compare (the oracle bar: 40 dB, <= 0.5% of pixels
# off by more than 2%). Prints one line per scene (pass, MISS, or snell's
# first error line) and a count at the end.
#
# Usage: bench/samples.sh BUILD_DIR [FOLDER ...]
#   FOLDER defaults to POV-Ray's textures/pigments and incdemo folders
#   (package povray-examples). Scenes run from their own folder so that
#   their includes and images are found.
set -u
build=$(cd "${1:?usage: bench/samples.sh BUILD_DIR [FOLDER ...]}" && pwd)
shift
[ $# -gt 0 ] || set -- /usr/share/povray-3.7/scenes/textures/pigments /usr/share/povray-3.7/scenes/incdemo
total=0 pass=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/snell-samples.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
for f in $(find -L "$@" -name '*.pov' | sort); do
	total=$((total + 1))
	dir=$(dirname "$f")
	out=$(cd "$dir" && "$build/src/snell-compare" --timeout 300 --report "$tmp/r" "$f" +W160 +H120 2>&1)
	last=$(printf '%s\n' "$out" | grep -E ': PSNR|error:' | head -1)
	[ -n "$last" ] || last=$(printf '%s\n' "$out" | tail -1)
	case $last in *": pass") pass=$((pass + 1)) ;; esac
	echo "$f: $last"
done
echo "samples: $pass of $total match POV-Ray at the oracle bar"

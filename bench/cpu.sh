#!/bin/bash
# bench/cpu.sh SNELL WxH THREADS SCENE...: CPU seconds (user + system) of
# snell and of povray on bench/scenes/SCENE.pov, +A0.3 -J, no output file
# (-F), one run each, with the ratio and the geometric mean of the ratios.
# A quick look at CPU ratios on a busy machine; bench/run.sh is the full
# measurement (it writes the pictures and compares them).
set -u
here=$(cd "$(dirname "$0")" && pwd)
sn=$1; res=$2; th=$3; shift 3
W=${res%x*}; H=${res#*x}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in "$@"; do
	/usr/bin/time -f "%U %S" -o "$tmp/a" "$sn" "+I$here/scenes/$s.pov" -F "+W$W" "+H$H" +A0.3 -J "+WT$th" >/dev/null 2>&1
	/usr/bin/time -f "%U %S" -o "$tmp/b" povray "+I$here/scenes/$s.pov" -F "+W$W" "+H$H" +A0.3 -J "+WT$th" -D >/dev/null 2>&1
	echo "$s $(tail -n 1 "$tmp/a") $(tail -n 1 "$tmp/b")"
done | awk '{ s = $2 + $3; p = $4 + $5; r = s / p; g += log(r); n++
	printf "%-14s snell %6.2f povray %6.2f ratio %.3f\n", $1, s, p, r }
	END { if (n) printf "geomean %.3f\n", exp(g / n) }'

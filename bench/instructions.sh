#!/bin/bash
# bench/instructions.sh SNELL WxH SCENE...: instructions executed by snell and
# by povray on bench/scenes/SCENE.pov (valgrind's cachegrind, no cache
# simulation), +A0.3 -J +WT1, no output file (-F), with the ratio and the
# geometric mean of the ratios. Unlike CPU time an instruction count does not
# move with the machine's load, so this is the comparison to read on a busy
# machine; it is not a time (the two programs differ in instructions per
# cycle: branchy tree walks, cache misses), so bench/run.sh and bench/cpu.sh
# stay the measure of speed. POV-Ray's count includes its start-up (~62M
# instructions for an empty scene at 160x120 against snell's ~11M).
set -u
here=$(cd "$(dirname "$0")" && pwd)
sn=$1; res=$2; shift 2
W=${res%x*}; H=${res#*x}
count() {
	valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null "$@" 2>&1 >/dev/null |
		sed -n 's/.*I *refs: *\([0-9,]*\).*/\1/p' | tr -d ,
}
for s in "$@"; do
	a=$(count "$sn" "+I$here/scenes/$s.pov" "+L$here/scenes" -F -D +WT1 "+W$W" "+H$H" +A0.3 -J)
	b=$(count povray "+I$here/scenes/$s.pov" "+L$here/scenes" -F -D +WT1 "+W$W" "+H$H" +A0.3 -J)
	echo "$s $a $b"
done | awk '{ r = $2 / $3; g += log(r); n++
	printf "%-14s snell %12.0f povray %12.0f ratio %.3f\n", $1, $2, $3, r }
	END { if (n) printf "geomean %.3f\n", exp(g / n) }'

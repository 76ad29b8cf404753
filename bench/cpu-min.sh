#!/bin/bash
# bench/cpu-min.sh SNELL WxH THREADS ROUNDS SCENE...: CPU seconds (user +
# system) of snell and of povray on bench/scenes/SCENE.pov, +A0.3 -J, no
# output file (-F), the two run in turn ROUNDS times and each one's least
# kept; then the ratio, the geometric mean of the ratios and the worst
# scene. The minimum of alternating runs is the steadiest figure a shared
# machine gives (bench/cpu.sh runs each once); the load is printed after.
# With one thread both programs are pinned to the same CPU (PIN_CPU, 0
# unless set; PIN_CPU=none pins nothing): on the virtual machines this is
# measured on, one virtual CPU at a time ran ~40% slower than the other,
# in spells of minutes (docs/performance.md, "The machine"), and which one
# a run landed on decided more than the program did.
set -u
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 5 ] || { echo "usage: $0 SNELL WxH THREADS ROUNDS SCENE..." >&2; exit 2; }
sn=$1; res=$2; th=$3; rounds=$4; shift 4
W=${res%x*}; H=${res#*x}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pin=()
if [ "$th" = 1 ] && [ "${PIN_CPU:-0}" != none ] && command -v taskset >/dev/null; then
	pin=(taskset -c "${PIN_CPU:-0}")
fi
cpu() {   # cpu PROGRAM ARGS...: user + system seconds of one run
	/usr/bin/time -f "%U %S" -o "$tmp/t" "${pin[@]}" "$@" >/dev/null 2>&1
	awk '{ print $1 + $2 }' "$tmp/t"
}
for s in "$@"; do
	a=999; b=999
	for r in $(seq "$rounds"); do
		t=$(cpu "$sn" "+I$here/scenes/$s.pov" "+L$here/scenes" -F "+W$W" "+H$H" +A0.3 -J "+WT$th")
		a=$(awk -v x="$t" -v m="$a" 'BEGIN { print (x < m) ? x : m }')
		t=$(cpu povray "+I$here/scenes/$s.pov" "+L$here/scenes" -F "+W$W" "+H$H" +A0.3 -J "+WT$th" -D)
		b=$(awk -v x="$t" -v m="$b" 'BEGIN { print (x < m) ? x : m }')
	done
	echo "$s $a $b"
done | awk '{ r = $2 / $3; g += log(r); n++; if (r > w) { w = r; ws = $1 }
	printf "%-16s snell %6.2f povray %6.2f ratio %.3f\n", $1, $2, $3, r }
	END { if (n) printf "geomean %.3f, worst %s %.3f\n", exp(g / n), ws, w }'
echo "load average after: $(uptime | sed 's/.*average: //')"

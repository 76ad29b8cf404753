#!/bin/bash
# bench/cpu.sh SNELL WxH THREADS SCENE...: CPU seconds (user + system) of
# snell and of povray on bench/scenes/SCENE.pov, +A0.3 -J, no output file
# (-F), one run each, with the ratio and the geometric mean of the ratios.
# A quick look at CPU ratios on a busy machine: bench/cpu-min.sh with one
# round (it takes the least of several for steadier figures); bench/run.sh
# is the full measurement (it writes the pictures and compares them).
set -u
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 4 ] || { echo "usage: $0 SNELL WxH THREADS SCENE..." >&2; exit 2; }
sn=$1; res=$2; th=$3; shift 3
exec "$here/cpu-min.sh" "$sn" "$res" "$th" 1 "$@"

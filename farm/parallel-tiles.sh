#!/bin/bash
# Render one big picture as N row strips with GNU Parallel, one snell per
# strip, and stitch them into OUT.png (byte for byte a single render's).
#
#   farm/parallel-tiles.sh scene.pov N OUT.png [snell options...]
#
# JOBS, HOSTS and SNELL as in parallel-frames.sh. The strips are kept in
# OUT.tiles/ until the stitch has succeeded.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 scene.pov N OUT.png [snell options...]" >&2; exit 2; }
scene=$1 n=$2 out=$3
shift 3
dir=${out%.png}.tiles
q() { printf '%q' "$1"; }
cmd="mkdir -p $(q "$dir") && $(q "${SNELL:-snell}") $(q "$scene") --tile={}/$n"
cmd="$cmd +O$(q "$dir")/tile{}.png -GA$(printf ' %q' "$@")"
remote=()
if [ -n "${HOSTS:-}" ]; then
	remote=(--sshlogin "$HOSTS" --basefile "$scene" --cleanup --return "$dir/tile{}.png")
fi
mkdir -p "$dir"
seq 1 "$n" | parallel ${JOBS:+-j "$JOBS"} --halt now,fail=1 "${remote[@]}" "$cmd"
"${SNELL:-snell}" --stitch "$out" "$dir"/tile*.png
rm -rf "$dir"
echo "stitched $n strips into $out"

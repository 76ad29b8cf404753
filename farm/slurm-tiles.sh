#!/bin/bash
# Render one big picture on a Slurm cluster as N row strips, one array
# task per strip, and a job that waits for them and stitches OUT.png.
#
#   farm/slurm-tiles.sh scene.pov N OUT.png [snell options...]
#
# OUT.png's folder must be one every node sees. SBATCH, SNELL and WAIT as
# in slurm-frames.sh. The strips stay in OUT.tiles/ until the stitch.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 scene.pov N OUT.png [snell options...]" >&2; exit 2; }
scene=$1 n=$2 out=$3
shift 3
dir=${out%.png}.tiles
mkdir -p "$dir/logs"
q() { printf '%q' "$1"; }
snell=$(q "${SNELL:-snell}")
tile="$snell $(q "$scene") --tile=\$SLURM_ARRAY_TASK_ID/$n"
tile="$tile +O$(q "$dir")/tile\$SLURM_ARRAY_TASK_ID.png -GA$(printf ' %q' "$@")"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH:-} --job-name=tiles --array="1-$n" \
	--output="$dir/logs/tile-%a.log" --wrap "$tile")
echo "strips: job array $array"
wait=()
[ "${WAIT:-0}" = 1 ] && wait=(--wait)
# shellcheck disable=SC2086
sbatch --parsable ${SBATCH:-} "${wait[@]}" --job-name=stitch \
	--dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$dir/logs/stitch.log" \
	--wrap "$snell --stitch $(q "$out") $(q "$dir")/tile*.png && rm -f $(q "$dir")/tile*.png"

#!/bin/bash
# Render frames FIRST..LAST of an animation on a Slurm cluster: a job
# array with one task per frame, then (when ffmpeg is installed on the
# cluster) a job that waits for the whole array and encodes the video.
#
#   farm/slurm-frames.sh scene.pov FIRST LAST OUTDIR [snell options...]
#
# OUTDIR must be on a folder every node sees (as Slurm's working folder
# usually is). SBATCH="..." adds sbatch options (partition, time, ...);
# SNELL=... the snell to run; WAIT=1 returns only when all jobs are done
# (failing if one failed); ENCODE=0: no video; FPS=24.
set -eu
[ $# -ge 4 ] || { echo "usage: $0 scene.pov FIRST LAST OUTDIR [snell options...]" >&2; exit 2; }
scene=$1 first=$2 last=$3 out=$4
shift 4
base=$(basename "$scene" .pov)
digits=${#last}
mkdir -p "$out/logs"
q() { printf '%q' "$1"; }
frame="$(q "${SNELL:-snell}") $(q "$scene") +KFI$first +KFF$last"
frame="$frame +SF\$SLURM_ARRAY_TASK_ID +EF\$SLURM_ARRAY_TASK_ID +O$(q "$out/$base.png")"
frame="$frame -GA$(printf ' %q' "$@")"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH:-} --job-name="$base" --array="$first-$last" \
	--output="$out/logs/frame-%a.log" --wrap "$frame")
echo "frames: job array $array"
wait=()
[ "${WAIT:-0}" = 1 ] && wait=(--wait)
if [ "${ENCODE:-1}" = 1 ] && command -v ffmpeg >/dev/null; then
	encode="ffmpeg -loglevel error -y -framerate ${FPS:-24} -start_number $first"
	encode="$encode -i $(q "$out/$base")%0${digits}d.png -pix_fmt yuv420p $(q "$out/$base.mp4")"
else
	encode="echo all frames done"
fi
# shellcheck disable=SC2086
sbatch --parsable ${SBATCH:-} "${wait[@]}" --job-name="$base-encode" \
	--dependency="afterok:$array" --kill-on-invalid-dep=yes \
	--output="$out/logs/encode.log" --wrap "$encode"

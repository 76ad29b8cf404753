#!/bin/bash
# Render frames FIRST..LAST of an animation with GNU Parallel, one snell
# per frame, and encode them into OUTDIR/NAME.mp4 when ffmpeg is there.
#
#   farm/parallel-frames.sh scene.pov FIRST LAST OUTDIR [snell options...]
#
# JOBS=n     frames at once per host (default: one per core)
# HOSTS=...  parallel's --sshlogin list, e.g. "8/alice@node1,node2,:" (":"
#            is this machine). Each host needs snell on its PATH; the scene
#            is copied there and the frames brought back, so give the scene
#            and OUTDIR as paths relative to here (a scene that #includes
#            files of its own needs them on the hosts too).
# SNELL=...  the snell to run (default: snell); ENCODE=0: no video; FPS=24
set -eu
[ $# -ge 4 ] || { echo "usage: $0 scene.pov FIRST LAST OUTDIR [snell options...]" >&2; exit 2; }
scene=$1 first=$2 last=$3 out=$4
shift 4
base=$(basename "$scene" .pov)
digits=${#last}   # POV-Ray's names: frame numbers padded to the final frame's digits
q() { printf '%q' "$1"; }
cmd="mkdir -p $(q "$out") && $(q "${SNELL:-snell}") $(q "$scene") +KFI$first +KFF$last"
cmd="$cmd +SF{} +EF{} +O$(q "$out/$base.png") -GA$(printf ' %q' "$@")"
remote=()
if [ -n "${HOSTS:-}" ]; then
	remote=(--sshlogin "$HOSTS" --basefile "$scene" --cleanup
	        --return "$out/$base{=\$_=sprintf(\"%0${digits}d\",\$_)=}.png")
fi
mkdir -p "$out"
seq "$first" "$last" | parallel ${JOBS:+-j "$JOBS"} --halt now,fail=1 "${remote[@]}" "$cmd"
echo "frames $first..$last of $base are in $out"
if [ "${ENCODE:-1}" = 1 ] && command -v ffmpeg >/dev/null; then
	ffmpeg -loglevel error -y -framerate "${FPS:-24}" -start_number "$first" \
		-i "$out/$base%0${digits}d.png" -pix_fmt yuv420p "$out/$base.mp4"
	echo "encoded $out/$base.mp4"
fi

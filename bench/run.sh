#!/usr/bin/env bash
# bench/run.sh: snell against POV-Ray 3.7, same scenes, same switches, same run.
#
# Four parts, each printed as a table by bench/report.py:
#   scenes    every bench/scenes/*.pov except the scaling scene, rendered by
#             both at the same resolution with +A0.3 -J and the same thread
#             count, --runs times each: median wall time, ratio, peak memory
#             (/usr/bin/time %M) and the PSNR / pixels-off between the two
#             pictures (linear 16-bit PNGs, compared with idiff). A scene with
#             radiosity is compared with POV-Ray's +WT1 picture (its
#             multi-threaded ones depend on the scheduling), rendered apart.
#   scaling   bench/scenes/spheres.pov with Declare=N=1e3..1e6: parse, build
#             and render time and peak memory per size, for both (snell's
#             from --stats JSON, POV-Ray's from its own statistics).
#   threads   snell on one scene with 1 thread and with --threads threads.
#   startup   snell (and POV-Ray) on an empty scene at 1x1, median wall
#             of 11 (10 of them timed without /usr/bin/time around them),
#             writing a PNG, and again with -F (no output file).
#   bvh       bench/bvh_bench.c, the tree
#             alone at the --sizes, compiled against src/libsnell.a.
# Wall times include process start-up and writing the image, as a user sees
# them; the separate parse/build/trace figures do not.
#
# Usage: bench/run.sh [--quick] [--res WxH] [--runs N] [--threads N]
#          [--sizes "1000 10000 ..."] [--scale-res WxH] [--scale-runs N]
#          [--only scenes,scaling,threads,startup,bvh] [--snell PATH]
#          [--build DIR] [--povray PATH] [--keep DIR] [--markdown]
# --quick is a smoke run of about a minute (320x240, one run, 1k and 10k
# spheres). The snell measured is --snell PATH, or DIR/src/snell for
# --build DIR, or $SNELL; else src/snell under the current folder (so run
# it from a build folder: cd build && ../snell/bench/run.sh); else
# src/snell in the source tree (an in-tree build). Without a built snell only POV-Ray's columns
# are filled. Needs povray, idiff (openimageio-tools), /usr/bin/time,
# python3 (and a C compiler for the BVH part).
set -u

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)

res=1024x768
runs=3
threads=2
sizes="1000 10000 100000 1000000"
scale_res=640x480
scale_runs=1
only=scenes,scaling,threads,startup,bvh
snell=${SNELL:-}
povray=${POVRAY:-povray}
keep=
markdown=
threads_scene=field.pov
aa="+A0.3 -J"

die() { echo "bench/run.sh: $*" >&2; exit 2; }

while [ $# -gt 0 ]; do
	case $1 in
	--quick) res=320x240; runs=1; sizes="1000 10000"; scale_res=320x240; scale_runs=1 ;;
	--res) res=$2; shift ;;
	--runs) runs=$2; shift ;;
	--threads) threads=$2; shift ;;
	--sizes) sizes=$2; shift ;;
	--scale-res) scale_res=$2; shift ;;
	--scale-runs) scale_runs=$2; shift ;;
	--only) only=$2; shift ;;
	--snell) snell=$2; shift ;;
	--build) snell=$2/src/snell; shift ;;
	--povray) povray=$2; shift ;;
	--keep) keep=$2; shift ;;
	--markdown) markdown=--markdown ;;
	-h|--help) sed -n '2,/^set -u/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
	*) die "unknown option '$1' (see --help)" ;;
	esac
	shift
done

[[ $res =~ ^[0-9]+x[0-9]+$ ]] || die "--res wants WxH, got '$res'"
[[ $scale_res =~ ^[0-9]+x[0-9]+$ ]] || die "--scale-res wants WxH, got '$scale_res'"
[[ $runs =~ ^[1-9][0-9]*$ && $scale_runs =~ ^[1-9][0-9]*$ && $threads =~ ^[1-9][0-9]*$ ]] ||
	die "--runs, --scale-runs and --threads want positive integers"
for tool in "$povray" idiff /usr/bin/time python3; do
	command -v "$tool" >/dev/null || die "'$tool' not found (apt install povray openimageio-tools time python3)"
done
if [ -z "$snell" ]; then
	# a build folder (out of tree) first, then an in-tree build
	for cand in "$PWD/src/snell" "$top/src/snell"; do
		if [ -x "$cand" ]; then
			snell=$cand
			break
		fi
	done
	[ -n "$snell" ] || snell="$PWD/src/snell"
fi
have_snell=1
if [ ! -x "$snell" ]; then
	have_snell=0
	echo "note: no snell at $snell (run from a build folder, or pass --build DIR or --snell PATH); only POV-Ray is measured" >&2
fi

if [ -n "$keep" ]; then
	work=$keep
	mkdir -p "$work" || die "cannot create $work"
else
	work=$(mktemp -d "${TMPDIR:-/tmp}/snell-bench.XXXXXX") || die "mktemp failed"
	trap 'rm -rf "$work"' EXIT
fi
raw=$work/results.tsv
: >"$raw"

want() { [[ ,$only, == *,$1,* ]]; }

# One render; the part names the configuration, so part-scene-renderer-run
# names its files. Appends a line to results.tsv:
#   part scene renderer run wall_s peak_kb cpu_s parse_s build_s trace_s status image
# (cpu_s = user + system seconds: steadier than wall time on a busy machine)
# POV-Ray's own switches first, so the same list serves both renderers
# (snell accepts POV-Ray's switches; -D is accepted and ignored).
render() {
	local part=$1 scene=$2 who=$3 run=$4 w=$5 h=$6 nthreads=$7
	shift 7
	local name
	name=$(basename "$scene" .pov)
	local tag=$part-$name-$who-$run
	local png=$work/$tag.png log=$work/$tag
	local args=("+I$scene" "+O$png" "+W$w" "+H$h" -D "+WT$nthreads" +FN16 File_Gamma=1.0 "$@")
	local cmd
	if [ "$who" = povray ]; then
		cmd=("$povray" "${args[@]}")
	else
		cmd=("$snell" "${args[@]}" "--stats=$log.json")
	fi
	local t0 t1 rc
	if [[ $part == startup* ]] && [ "$run" -gt 1 ]; then
		# /usr/bin/time is a process of its own and adds ~10 ms of fork
		# and exec (it reports /bin/true at 13 ms): start-up runs after
		# the first (which gives the peak memory) are timed bare
		rm -f "$log.mem"
		t0=$EPOCHREALTIME
		"${cmd[@]}" >"$log.out" 2>"$log.err" </dev/null
		rc=$?
		t1=$EPOCHREALTIME
	else
		t0=$EPOCHREALTIME
		/usr/bin/time -f '%M %U %S' -o "$log.mem" "${cmd[@]}" >"$log.out" 2>"$log.err" </dev/null
		rc=$?
		t1=$EPOCHREALTIME
	fi
	local status=ok
	# the *nofile parts render with -F: no picture to look for
	[ $rc -eq 0 ] && { [[ $part == *nofile* ]] || [ -s "$png" ]; } || status=failed:$rc
	python3 - "$part" "$name" "$who" "$run" "$t0" "$t1" "$log" "$status" "$png" >>"$raw" <<'EOF'
import json, re, sys
part, name, who, run, t0, t1, log, status, png = sys.argv[1:]
wall = float(t1) - float(t0)
try:
    # /usr/bin/time writes a "Command exited with non-zero status" line first on failure
    peak, user, system = open(log + ".mem").read().splitlines()[-1].split()
    cpu = "%.3f" % (float(user) + float(system))
except (OSError, IndexError, ValueError):
    peak = cpu = "nan"
parse = build = trace = "nan"
if who == "snell":
    try:
        js = json.load(open(log + ".json"))
        parse, build, trace = (str(js.get(k, "nan")) for k in ("parse_s", "build_s", "trace_s"))
    except (OSError, ValueError):
        pass
else:
    err = open(log + ".err", errors="replace").read()
    def secs(label):
        m = re.search(label + r" Time:.*?\(([0-9.]+) seconds\)", err)
        return m.group(1) if m else "nan"
    parse, build, trace = secs("Parse"), secs("Bounding"), secs("Trace")
print("\t".join([part, name, who, run, "%.6f" % wall, peak, cpu, parse, build, trace, status, png]))
EOF
	[ "$status" = ok ] || echo "  $who failed on $name (exit $rc): see $log.err" >&2
}

# PSNR and pixels off by more than 0.02, snell's image against POV-Ray's.
compare() {
	local part=$1 name=$2 pov=$3 sn=$4
	[ -s "$pov" ] && [ -s "$sn" ] || return 0
	idiff -v -fail 0.02 -warn 0.02 "$pov" "$sn" >"$work/$part-$name.idiff" 2>&1
	python3 - "$part" "$name" "$work/$part-$name.idiff" >>"$work/compare.tsv" <<'EOF'
import re, sys
part, name, path = sys.argv[1:]
text = open(path).read()
m = re.search(r"Peak SNR = (\S+)", text)
off = re.findall(r"pixels \(([0-9.e+-]+)%\) over 0.02", text)
print("\t".join([part, name, m.group(1) if m else "nan", off[-1] if off else "nan"]))
EOF
}

: >"$work/compare.tsv"
IFS=x read -r W H <<<"$res"
IFS=x read -r SW SH <<<"$scale_res"
renderers=(povray)
[ $have_snell = 1 ] && renderers+=(snell)
echo "snell bench: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), $("$povray" --version 2>&1 | grep -m1 POV-Ray), snell at $snell$([ $have_snell = 1 ] || echo ' (missing)')"
echo "settings: $res $aa +WT$threads, $runs runs; scaling $scale_res, sizes $sizes, $scale_runs run(s)"
# Other work on the machine skews every figure; say how much there was.
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

if want scenes; then
	for scene in "$here"/scenes/*.pov; do
		name=$(basename "$scene" .pov)
		case $name in spheres|empty) continue ;; esac
		echo "scene $name ..." >&2
		for run in $(seq 1 "$runs"); do
			for who in "${renderers[@]}"; do
				render scenes "$scene" "$who" "$run" "$W" "$H" "$threads" $aa
			done
		done
		ref=$work/scenes-$name-povray-1.png
		# POV-Ray's radiosity picture depends on how its threads share
		# the work; its +WT1 picture is the comparison point (issue 23),
		# rendered once more for the PSNR when the timed runs use more
		if [ "$threads" != 1 ] && grep -q '^[^/]*radiosity' "$scene"; then
			render wt1ref "$scene" povray 1 "$W" "$H" 1 $aa
			ref=$work/wt1ref-$name-povray-1.png
		fi
		compare scenes "$name" "$ref" "$work/scenes-$name-snell-1.png"
	done
fi

if want scaling; then
	for n in $sizes; do
		echo "spheres N=$n ..." >&2
		for run in $(seq 1 "$scale_runs"); do
			for who in "${renderers[@]}"; do
				render scaling-$n "$here/scenes/spheres.pov" "$who" "$run" "$SW" "$SH" "$threads" $aa "Declare=N=$n"
			done
		done
		compare scaling-$n spheres "$work/scaling-$n-spheres-povray-1.png" "$work/scaling-$n-spheres-snell-1.png"
	done
fi

if want threads && [ $have_snell = 1 ]; then
	echo "threads ..." >&2
	for run in $(seq 1 "$runs"); do
		render threads-1 "$here/scenes/$threads_scene" snell "$run" "$W" "$H" 1 $aa
		render threads-$threads "$here/scenes/$threads_scene" snell "$run" "$W" "$H" "$threads" $aa
		# again with -F: no output file, so no OpenImageIO loading on a
		# thread of its own beside the render threads
		render threadsnofile-1 "$here/scenes/$threads_scene" snell "$run" "$W" "$H" 1 $aa -F
		render threadsnofile-$threads "$here/scenes/$threads_scene" snell "$run" "$W" "$H" "$threads" $aa -F
	done
fi

if want bvh; then
	lib=$(dirname "$snell")/libsnell.a
	if [ ! -f "$lib" ]; then
		echo "note: no $lib, so no BVH-only figures" >&2
	elif ${CC:-cc} -std=c11 -O2 -D_POSIX_C_SOURCE=200809L -I"$top/src" -I"$(dirname "$snell")/.." \
	        "$here/bvh_bench.c" "$lib" -lm -o "$work/bvh_bench"; then
		echo
		echo "BVH alone (bench/bvh_bench.c: random unit spheres at constant density, rays across the cube)"
		"$work/bvh_bench" -r 200000 $sizes
	fi
fi

if want startup; then
	echo "startup ..." >&2
	for run in $(seq 1 11); do
		for who in "${renderers[@]}"; do
			render startup "$here/scenes/empty.pov" "$who" "$run" 1 1 1
			# the same without an output file (-F): snell then never
			# loads OpenImageIO, its image library
			render startup-nofile "$here/scenes/empty.pov" "$who" "$run" 1 1 1 -F
		done
	done
fi

echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 "$here/report.py" $markdown --res "$res" "$raw" "$work/compare.tsv"
[ -n "$keep" ] && echo "images, logs and raw figures kept in $work"
exit 0

#!/bin/sh
# tests/fuzz/cpu-budget.sh TARGET CPU_SECONDS [libFuzzer options...]
#
# Runs tests/fuzz/run.sh TARGET in libFuzzer's fork mode (crashes, leaks,
# timeouts and OOMs are saved under $FUZZ_DIR/TARGET/crashes and fuzzing
# goes on) until the fuzzer's processes have used CPU_SECONDS of CPU time,
# which on a busy machine is a fairer budget than wall time. Prints the
# CPU seconds used every minute and at the end.
set -eu
target=${1:?usage: cpu-budget.sh parse|render CPU_SECONDS [options]}
budget=${2:?usage: cpu-budget.sh parse|render CPU_SECONDS [options]}
shift 2
here=$(cd "$(dirname "$0")" && pwd)
tick=$(getconf CLK_TCK)

"$here/run.sh" "$target" 1000000 -fork=1 -ignore_crashes=1 -ignore_timeouts=1 \
	-ignore_ooms=1 "$@" &
pid=$!

# CPU of the fuzzer and of its reaped children, in seconds (fields 14-17
# of /proc/PID/stat; the command name in field 2 has no spaces here).
cpu() { awk -v t="$tick" '{ printf "%d\n", ($14 + $15 + $16 + $17) / t }' "/proc/$pid/stat" 2>/dev/null || echo -1; }

n=0
while kill -0 "$pid" 2>/dev/null; do
	used=$(cpu)
	if [ "$used" -ge "$budget" ]; then
		# fork mode goes on after SIGINT while a job runs: stop the
		# parent, then the jobs (each a shell and its fuzzer)
		kids=$(pgrep -P "$pid" || true)
		kill -KILL "$pid" 2>/dev/null || true
		for k in $kids; do
			pkill -KILL -P "$k" 2>/dev/null || true
			kill -KILL "$k" 2>/dev/null || true
		done
		break
	fi
	n=$((n + 1))
	[ $((n % 6)) -eq 0 ] && echo "cpu-budget: $target ${used}s of ${budget}s" >&2
	sleep 10
done
wait "$pid" 2>/dev/null || true
echo "cpu-budget: $target used at least ${used}s CPU (budget ${budget}s)" >&2

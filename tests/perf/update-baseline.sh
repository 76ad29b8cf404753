#!/bin/sh
# tests/perf/update-baseline.sh BUILD_DIR: count every tests/perf/*.perf
# case with the snell in BUILD_DIR and write tests/perf/baseline.txt (see
# README.md for when to do it). Run from anywhere.
set -eu
[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=$(cd "$1" && pwd)
out=$here/baseline.txt
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
cc_line=$(${CC:-cc} --version | head -n 1)
flags=$(sed -n 's/^CFLAGS = //p' "$build/Makefile")
{
	echo "# Instructions snell executes per case (tests/perf/README.md)."
	echo "# Written by tests/perf/update-baseline.sh on $(date -u '+%Y-%m-%d') at $(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo '?')."
	echo "build: $cc_line | $flags"
	for c in "$here"/*.perf; do
		srcdir=$top BUILDDIR=$build sh "$here/driver.sh" "$build/src/snell" --measure "$c"
	done
} >"$tmp"
mv "$tmp" "$out"
trap - EXIT
cat "$out"

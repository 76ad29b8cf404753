#!/bin/sh
# front-driver.sh FRONTCHECK CASE: run one front-end data case.
#
# A case file holds the scene text, then a line "==== expect exit N ====",
# then exactly what frontcheck must print (stdout and stderr together).
# .tok cases run "frontcheck tokens", every other case "frontcheck parse".
# The scene is written as case.pov in a fresh directory, so messages name
# it the same way wherever the tree is.
set -u
fc=$1
case_file=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/snell-front.XXXXXX") || exit 99
trap 'rm -rf "$dir"' EXIT
sep=$(grep -n '^==== expect exit [0-9]* ====$' "$case_file" | head -1)
if [ -z "$sep" ]; then
	echo "$case_file: no '==== expect exit N ====' line" >&2
	exit 99
fi
line=${sep%%:*}
want_status=$(echo "$sep" | sed 's/.*exit \([0-9]*\).*/\1/')
head -n $((line - 1)) "$case_file" > "$dir/case.pov"
tail -n +$((line + 1)) "$case_file" > "$dir/expected"
mode=parse
case $case_file in *.tok) mode=tokens ;; esac
fc_abs=$(cd "$(dirname "$fc")" && pwd)/$(basename "$fc")
(cd "$dir" && "$fc_abs" $mode case.pov > actual 2>&1)
status=$?
ok=0
if [ "$status" != "$want_status" ]; then
	echo "exit status $status, expected $want_status"
	ok=1
fi
if ! diff -u "$dir/expected" "$dir/actual"; then
	ok=1
fi
exit $ok

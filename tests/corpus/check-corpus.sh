#!/bin/sh
# check-corpus.sh SNELL: parse every sample scene of POV-Ray's
# povray-examples package with `snell --parse-only` and fail on any error
# that is neither "... is not supported yet" (snell names what it lacks)
# nor one on a scene POV-Ray refuses too (povray-failures.txt, made by
# povray-failures.sh). This is `make check-corpus`; it is not part of
# `make check` because it needs the package (tools/install-deps.sh
# installs it). Each scene is parsed from its own folder, as POV-Ray runs.
set -u
snell=${1:?usage: check-corpus.sh SNELL}
case $snell in /*) ;; *) snell=$(pwd)/$snell ;; esac
here=$(cd "$(dirname "$0")" && pwd)
SCENES=${SCENES:-/usr/share/povray-3.7/scenes}
if [ ! -d "$SCENES" ]; then
	echo "check-corpus: no sample scenes at $SCENES (install povray-examples)" >&2
	exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/snell-corpus.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
total=0 parsed=0 refused=0 forgiven=0 bad=0
find -L "$SCENES" -name '*.pov' | sed "s|^$SCENES/||" | LC_ALL=C sort > "$tmp/list"
while read -r f; do
	total=$((total + 1))
	(cd "$SCENES/$(dirname "$f")" && timeout 300 "$snell" --parse-only "$(basename "$f")" \
		</dev/null >/dev/null 2>"$tmp/err")
	rc=$?
	if [ $rc -eq 0 ]; then
		parsed=$((parsed + 1))
		continue
	fi
	first=$(grep -m1 ': error: ' "$tmp/err")
	if [ $rc -eq 124 ]; then
		first="did not finish parsing within 300 s"
	elif printf '%s' "$first" | grep -q 'is not supported yet'; then
		refused=$((refused + 1))
		continue
	elif cut -f1 "$here/povray-failures.txt" | grep -qxF "$f"; then
		forgiven=$((forgiven + 1))
		continue
	fi
	bad=$((bad + 1))
	echo "FAIL: $f: ${first:-exit status $rc}"
done < "$tmp/list"
echo "check-corpus: $total scenes: $parsed parse, $refused refused by name (not supported yet)," \
     "$forgiven refused as POV-Ray refuses them, $bad wrong"
[ $bad -eq 0 ]

#!/bin/sh
# Write the list of POV-Ray's sample scenes (package povray-examples) that
# POV-Ray 3.7 itself refuses, one a line: the path relative to the scenes
# folder, a tab, POV-Ray's first error line. check-corpus.sh forgives
# snell an error on these scenes only. Each scene runs from its own folder
# (POV-Ray does not search the scene's folder for includes) at 8x6; a
# scene still running after LIMIT seconds has parsed.
#   tests/corpus/povray-failures.sh > tests/corpus/povray-failures.txt
# (about half an hour on a quiet 2-core machine)
set -u
SCENES=${SCENES:-/usr/share/povray-3.7/scenes}
LIMIT=${LIMIT:-60}
cd "$SCENES" || exit 1
find -L . -name '*.pov' | sed 's|^\./||' | LC_ALL=C sort | while read -r f; do
	d=$(dirname "$f")
	b=$(basename "$f")
	log=$(cd "$d" && timeout "$LIMIT" povray +I"$b" -F +W8 +H6 -D +WT1 2>&1 </dev/null)
	rc=$?
	[ $rc -eq 0 ] || [ $rc -eq 124 ] && continue
	why=$(printf '%s\n' "$log" | grep -v 'Possible Parse Error' | grep -m1 'Parse Error:')
	[ -n "$why" ] || why=$(printf '%s\n' "$log" | grep -m1 -i 'error')
	printf '%s\t%s\n' "$f" "$(printf '%s' "$why" | cut -c1-160)"
done

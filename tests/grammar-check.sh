#!/bin/sh
# grammar-check.sh: grammar/pov.ebnf, src/lang/keywords.c and the parser agree.
#
# 1. The quoted keywords of the EBNF are exactly the words keywords.c marks
#    as supported (a supported word the grammar does not name, or a named
#    word flagged unsupported, fails).
# 2. Every supported keyword is used (as KW_<WORD>) by the front-end sources.
# 3. Every rule of the EBNF heads a parse function's comment ("rule =" in a
#    comment of a front-end source), and every rule written in such a
#    comment is a rule of the EBNF.
set -u
top=${srcdir:-.}
ebnf=$top/grammar/pov.ebnf
kw=$top/src/lang/keywords.c
front="$top/src/lang/parser.c $top/src/lang/parse_shapes.c $top/src/lang/parse_texture.c $top/src/lang/parse_pattern.c $top/src/lang/parse_image.c $top/src/lang/expr.c $top/src/lang/directive.c $top/src/lang/func_compile.c $top/src/lang/parse_iso.c $top/src/lang/parse_text.c $top/src/lang/parse_camera.c $top/src/lang/parse_atmosphere.c $top/src/lang/fileio.c $top/src/lang/parse_radiosity.c $top/src/lang/parse_media.c $top/src/lang/parse_spline.c $top/src/lang/parse_photons.c"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/snell-grammar.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0

# the EBNF without its (* comments *)
perl -0pe 's/\(\*.*?\*\)//gs' "$ebnf" > "$tmp/rules"

grep -o '"#\{0,1\}[a-z_][a-z0-9_]*"' "$tmp/rules" | tr -d '"#' | sort -u > "$tmp/grammar_kw"
sed -n 's/^[[:space:]]*{"\([a-z0-9_]*\)", true},$/\1/p' "$kw" | sort -u > "$tmp/supported"
if [ ! -s "$tmp/supported" ] || [ ! -s "$tmp/grammar_kw" ]; then
	echo "grammar-check: could not read the keyword lists"
	exit 99
fi
# words the grammar quotes that are not keywords at all (e.g. "unofficial",
# "once" handled as plain words) must still be reserved words or listed here
comm -23 "$tmp/grammar_kw" "$tmp/supported" > "$tmp/only_grammar"
comm -13 "$tmp/grammar_kw" "$tmp/supported" > "$tmp/only_supported"
for w in $(cat "$tmp/only_grammar"); do
	case $w in
	unofficial|once|deprecated) ;;   # read by #version / #declare, not statements of their own
	*) echo "grammar names \"$w\" but keywords.c does not mark it supported"; fail=1 ;;
	esac
done
for w in $(cat "$tmp/only_supported"); do
	echo "keywords.c marks \"$w\" supported but grammar/pov.ebnf does not name it"
	fail=1
done

for w in $(cat "$tmp/supported"); do
	up=$(echo "$w" | tr 'a-z' 'A-Z')
	if ! grep -q "KW_$up\b" $front; then
		echo "supported keyword \"$w\" (KW_$up) is not handled by the front-end sources"
		fail=1
	fi
done

sed -n 's/^\([a-z_][a-z0-9_]*\)[[:space:]]*=.*/\1/p' "$tmp/rules" | sort -u > "$tmp/rule_names"
sed -n 's/^\(\/\*\| \*\)[[:space:]]*\([a-z_][a-z0-9_]*\) = .*/\2/p' $front | sort -u > "$tmp/headed"
for r in $(comm -23 "$tmp/rule_names" "$tmp/headed"); do
	echo "rule \"$r\" heads no parse function (no \"$r =\" comment in the front-end sources)"
	fail=1
done
for r in $(comm -13 "$tmp/rule_names" "$tmp/headed"); do
	echo "a parse function is headed by \"$r =\", which grammar/pov.ebnf does not define"
	fail=1
done
[ $fail = 0 ] && echo "grammar-check: $(wc -l < "$tmp/supported") keywords, $(wc -l < "$tmp/rule_names") rules agree"
exit $fail

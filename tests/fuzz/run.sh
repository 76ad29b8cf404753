#!/bin/sh
# tests/fuzz/run.sh TARGET SECONDS [libFuzzer options...]
#
# Builds the libFuzzer target TARGET (parse: lexer, directives and parser;
# render: the whole pipeline at 8x6; data: the readers of #read data files
# and df3 density files; func: the function compiler and
# machine, the input being a function body) with clang, ASan and UBSan, gathers a
# seed corpus from examples/ and the scenes under tests/, a dictionary
# from the keyword table, and fuzzes for SECONDS of wall time. Findings go
# to $FUZZ_DIR/TARGET/crashes; the corpus grows in $FUZZ_DIR/TARGET/corpus.
# Needs clang and libclang-rt-14-dev (Debian) for -fsanitize=fuzzer.
set -eu
target=${1:?usage: run.sh parse|render|func|data SECONDS [libFuzzer options]}
secs=${2:?usage: run.sh parse|render|func|data SECONDS [libFuzzer options]}
shift 2
case $target in parse|render|func|data) ;; *) echo "run.sh: unknown target '$target'" >&2; exit 2;; esac

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
work=${FUZZ_DIR:-$top/build-fuzz}
CC=${CC:-clang}
CXX=${CXX:-clang++}
mkdir -p "$work/obj" "$work/$target/corpus" "$work/$target/crashes" "$work/seeds"

# config.h: from a configured tree if there is one, else a minimal one.
if [ -f "$top/config.h" ]; then
	cp "$top/config.h" "$work/config.h"
elif [ ! -f "$work/config.h" ]; then
	printf '#define PACKAGE_VERSION "fuzz"\n#define POV_INCLUDE_DIR "/usr/share/povray-3.7/include"\n' >"$work/config.h"
fi

san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
# (the targets write no pictures, so image.c's module folder is moot)
# the libraries configure finds with pkg-config: libpng for PNG, FreeType
# for text
pkgcflags=$(pkg-config --cflags libpng freetype2)
pkglibs=$(pkg-config --libs libpng freetype2)
# FN_LOWER_CHECK: every function evaluation runs in both of the machine's
# forms (register and stack, geometry/function.c) and must agree
cflags="-DFN_LOWER_CHECK -std=c11 -D_POSIX_C_SOURCE=200809L -DHAVE_CONFIG_H -I$work -I$top/src $pkgcflags -DPOV_INCLUDE_DIR_DEFAULT=\"/usr/share/povray-3.7/include\" -DSNELL_MODULE_DIR=\"$work\" $san -fsanitize=fuzzer-no-link"
objs=
for src in "$top"/src/*.c "$top"/src/*/*.c; do
	case $(basename "$src") in main.c|compare.c|alloc_inject.c) continue;; esac
	o="$work/obj/$(basename "$src" .c).o"
	# (a header or table changed since the object was built rebuilds it too:
	# an object compiled against an old scene.h links to functions that
	# have since become inline)
	if [ ! -f "$o" ] || [ "$src" -nt "$o" ] || [ "$here/run.sh" -nt "$o" ] ||
	   [ -n "$(find "$top/src" \( -name '*.h' -o -name '*.inc' \) -newer "$o" -print -quit)" ]; then
		$CC $cflags -c "$src" -o "$o"
	fi
	objs="$objs $o"
done
$CC $cflags -c "$here/fuzz_$target.c" -o "$work/obj/fuzz_$target.o"
$CXX $san -fsanitize=fuzzer -o "$work/fuzz_$target" "$work/obj/fuzz_$target.o" $objs \
	$pkglibs -lm -pthread -ldl

# Seeds: every scene we have, plus the inputs of the front end's data-file
# cases (the part before the "==== expect" line) and earlier findings.
for f in "$top"/examples/*.pov "$top"/tests/*/*.pov "$here"/seeds/* "$here"/regress/*; do
	[ -f "$f" ] || continue
	cp "$f" "$work/seeds/$(echo "$f" | sed "s|$top/||; s|/|_|g")"
done
for f in "$top"/tests/parse/*.diag "$top"/tests/lexer/*.tok "$top"/tests/errors/*.err; do
	[ -f "$f" ] || continue
	sed '/^==== /,$d' "$f" >"$work/seeds/$(echo "$f" | sed "s|$top/||; s|/|_|g").pov"
done

# Dictionary: every reserved word and the punctuation and directives.
dict="$work/pov.dict"
sed -n 's/^	{"\([a-z_0-9]*\)", \(true\|false\)},$/"\1"/p' "$top/src/lang/keywords.c" >"$dict"
for w in '#declare' '#local' '#macro' '#end' '#if' '#else' '#while' '#for' '#switch' '#case' \
         '#break' '#include' '#version' '#undef' '#ifdef' '#ifndef' '#range' '#default' \
         '#error' '#warning' '#debug' '#elseif' '#array' '/*' '*/' '//' '{' '}' '<' '>' \
         '"' '1e308' '1e-308' '0.0'; do
	printf '"%s"\n' "$(printf '%s' "$w" | sed 's/"/\\"/g')" >>"$dict"
done

# Run from a scratch folder: a scene may name files relative to the
# working directory.
mkdir -p "$work/$target/cwd"
cd "$work/$target/cwd"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$work/fuzz_$target" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
	-dict="$dict" -close_fd_mask=3 -artifact_prefix="$work/$target/crashes/" \
	-print_final_stats=1 "$@" "$work/$target/corpus" "$work/seeds"

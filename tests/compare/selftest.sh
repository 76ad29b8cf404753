#!/bin/sh
# selftest.sh: snell-compare itself must tell a pass from a miss. Every
# oracle test trusts it, so a comparator that passed everything would hide
# every bug; here stand-in renderers with known behaviour check each exit
# status, the bar options, the cache and the report.
#
# Run by make check from the top build folder (automake exports $srcdir).
set -u
POVRAY_REAL=${POVRAY:-povray}
if ! command -v "$POVRAY_REAL" >/dev/null 2>&1 || ! command -v oiiotool >/dev/null 2>&1; then
	echo "SKIP: needs povray and oiiotool"
	exit 77
fi
compare=$(pwd)/src/snell-compare
scene_src=$(cd "${srcdir:-.}" && pwd)/tests/oracle/harness_sphere_plane.pov
work=$(mktemp -d "${TMPDIR:-/tmp}/compare-selftest.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 99
cp "$scene_src" scene.pov || exit 99
printf 'sphere { 0, 1 pigment { rgb 1 }\n' >broken.pov

# povray, counting the renders that succeed (not the --version queries,
# nor a start-up timeout that snell-compare runs again)
cat >povray-counting <<EOS
#!/bin/sh
case "\$1" in --version) exec "$POVRAY_REAL" "\$@" ;; esac
"$POVRAY_REAL" "\$@" || exit
echo x >>"$work/renders"
EOS
# snell stand-ins: POV-Ray itself (identical), POV-Ray 10% darker (a miss),
# and one that fails. Under load POV-Ray sometimes gives up waiting for its
# worker threads to start; snell-compare runs its own reference render again
# then, and the stand-ins do the same (three tries), so that a busy machine
# does not make a stand-in fail where the check expects a pass.
cat >povray-patient <<EOS
#!/bin/sh
for try in 1 2 3; do
	"$POVRAY_REAL" "\$@" 2>"$work/patient.err" && exit 0
	grep -q 'Timed out waiting for worker thread startup' "$work/patient.err" || break
done
cat "$work/patient.err" >&2
exit 1
EOS
cat >snell-same <<EOS
#!/bin/sh
exec "$work/povray-patient" "\$@"
EOS
cat >snell-dark <<EOS
#!/bin/sh
for a; do case "\$a" in +O*) out=\${a#+O} ;; esac; done
"$work/povray-patient" "\$@" || exit 1
oiiotool "\$out" --mulc 0.9 -d uint16 -o "\$out"
EOS
printf '#!/bin/sh\necho "cannot parse" >&2\nexit 1\n' >snell-fails
chmod +x povray-patient povray-counting snell-same snell-dark snell-fails
export POVRAY="$work/povray-counting"

failures=0
expect() {   # expect STATUS DESCRIPTION -- command...
	want=$1 what=$2
	shift 3
	"$@" >out.txt 2>err.txt
	got=$?
	if [ "$got" -ne "$want" ]; then
		echo "FAIL: $what: exit $got, expected $want"
		sed 's/^/  out: /' out.txt
		sed 's/^/  err: /' err.txt
		failures=$((failures + 1))
	else
		echo "ok: $what (exit $got)"
	fi
}
renders() { [ -f renders ] && wc -l <renders | tr -d ' ' || echo 0; }

expect 0 "identical images pass" -- env SNELL=./snell-same "$compare" scene.pov +W40 +H30
grep -q 'PSNR inf' out.txt || { echo "FAIL: identical images should give PSNR inf"; failures=$((failures + 1)); }

expect 1 "10% darker misses" -- env SNELL=./snell-dark "$compare" scene.pov +W40 +H30
grep -q 'MISS' out.txt || { echo "FAIL: a miss should say MISS"; failures=$((failures + 1)); }

expect 0 "the bar can be lowered" -- env SNELL=./snell-dark "$compare" --psnr 15 --max-off 100 \
	scene.pov +W40 +H30
expect 1 "the PSNR bar alone decides" -- env SNELL=./snell-dark "$compare" --psnr 60 --max-off 100 \
	scene.pov +W40 +H30
expect 1 "the pixel bar alone decides" -- env SNELL=./snell-dark "$compare" --psnr 0 --max-off 0 \
	scene.pov +W40 +H30
expect 0 "8-bit mode" -- env SNELL=./snell-same "$compare" --png8 scene.pov +W40 +H30
expect 1 "snell failing is a miss" -- env SNELL=./snell-fails "$compare" scene.pov +W40 +H30
grep -q 'snell failed' err.txt || { echo "FAIL: should say snell failed"; failures=$((failures + 1)); }
expect 3 "POV-Ray failing is exit 3" -- env SNELL=./snell-same "$compare" broken.pov +W40 +H30
# POV-Ray's own start-up timeout is not the scene's fault: snell-compare
# runs it again, twice at most
cat >povray-slow-start <<EOS
#!/bin/sh
case "\$1" in --version) exec "$POVRAY_REAL" "\$@" ;; esac
n=\$(cat "$work/slow-starts" 2>/dev/null || echo 0)
echo \$((n + 1)) >"$work/slow-starts"
if [ "\$n" -lt "\${SLOW_STARTS:-1}" ]; then
	echo "Timed out waiting for worker thread startup" >&2
	exit 1
fi
exec "$POVRAY_REAL" "\$@"
EOS
chmod +x povray-slow-start
rm -f slow-starts
expect 0 "a POV-Ray start-up timeout is run again" -- env SNELL=./snell-same POVRAY=./povray-slow-start \
	"$compare" scene.pov +W40 +H30
grep -q 'running it again' err.txt || { echo "FAIL: should say it runs POV-Ray again"; failures=$((failures + 1)); }
[ "$(cat slow-starts)" = 2 ] || { echo "FAIL: POV-Ray ran $(cat slow-starts) times, want 2"; failures=$((failures + 1)); }
rm -f slow-starts
expect 3 "three start-up timeouts are a POV-Ray failure" -- env SNELL=./snell-same POVRAY=./povray-slow-start \
	SLOW_STARTS=9 "$compare" scene.pov +W40 +H30
[ "$(cat slow-starts)" = 3 ] || { echo "FAIL: POV-Ray ran $(cat slow-starts) times, want 3"; failures=$((failures + 1)); }
expect 2 "bad usage is exit 2" -- "$compare" --no-such-option scene.pov
expect 2 "no scene is exit 2" -- "$compare" +W40

# the cache: a second run renders nothing with POV-Ray; a changed scene,
# or changed switches, render again
before=$(renders)
expect 0 "first cached run" -- env SNELL=./snell-same "$compare" --cache cache scene.pov +W40 +H30
first=$(renders)
expect 0 "second cached run" -- env SNELL=./snell-same "$compare" --cache cache scene.pov +W40 +H30
second=$(renders)
echo "// changed" >>scene.pov
expect 0 "changed scene" -- env SNELL=./snell-same "$compare" --cache cache scene.pov +W40 +H30
third=$(renders)
expect 0 "changed switches" -- env SNELL=./snell-same "$compare" --cache cache scene.pov +W40 +H32
fourth=$(renders)
if [ "$first" -ne $((before + 1)) ] || [ "$second" -ne "$first" ] ||
	[ "$third" -ne $((second + 1)) ] || [ "$fourth" -ne $((third + 1)) ]; then
	echo "FAIL: POV-Ray renders $before $first $second $third $fourth (want n, n+1, n+1, n+2, n+3)"
	failures=$((failures + 1))
fi

# the report: one entry per name, images present, counts in the index
env SNELL=./snell-same "$compare" --report rep --name good scene.pov +W40 +H30 >/dev/null 2>&1
env SNELL=./snell-dark "$compare" --report rep --name bad scene.pov +W40 +H30 >/dev/null 2>&1
env SNELL=./snell-same "$compare" --report rep --name broken broken.pov +W40 +H30 >/dev/null 2>&1
for f in rep/index.html rep/good/povray.png rep/good/snell.png rep/good/diff.png rep/bad/diff.png; do
	[ -s "$f" ] || { echo "FAIL: report file $f missing"; failures=$((failures + 1)); }
done
grep -q '3 scenes: 1 pass, 1 miss, 1 POV-Ray failed' rep/index.html ||
	{ echo "FAIL: report index counts"; failures=$((failures + 1)); }

if [ "$failures" -ne 0 ]; then
	echo "$failures check(s) failed"
	exit 1
fi
echo "all snell-compare checks passed"

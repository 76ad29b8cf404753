#!/bin/sh
# mesh_big.sh: a mesh2 of about N triangles (default 1M), parsed, built and
# rendered by povray and by snell, one thread each, with their own timings.
#
#   bench/mesh_big.sh [--snell PATH] [--tris N] [--res WxH] [--copies K]
#
# The mesh is a wavy sheet (a grid, two triangles a cell, a normal per
# vertex) written by this script into a temporary folder; --copies K places
# the declared mesh K times side by side (instancing: each copy shares the
# one tree). Prints, for each renderer, parse / build / trace seconds (snell:
# --stats JSON; POV-Ray: its Parse, Bounding and Trace Time lines), CPU
# seconds and peak memory (/usr/bin/time), and the PSNR between the two
# pictures. Run it on a quiet machine; it prints the load average.
set -e
SNELL=${SNELL:-src/snell}
TRIS=1000000
RES=320x240
COPIES=1
while [ $# -gt 0 ]; do
	case $1 in
	--snell) SNELL=$2; shift 2 ;;
	--tris) TRIS=$2; shift 2 ;;
	--res) RES=$2; shift 2 ;;
	--copies) COPIES=$2; shift 2 ;;
	*) echo "usage: $0 [--snell PATH] [--tris N] [--res WxH] [--copies K]" >&2; exit 2 ;;
	esac
done
W=${RES%x*}
H=${RES#*x}
SNELL=$(cd "$(dirname "$SNELL")" && pwd)/$(basename "$SNELL")
TMP=$(mktemp -d)
[ -n "$KEEP" ] || trap 'rm -rf "$TMP"' EXIT; echo "folder: $TMP"
python3 - "$TRIS" "$COPIES" >"$TMP/mesh.pov" <<'PY'
import math, sys
tris, copies = int(sys.argv[1]), int(sys.argv[2])
k = max(1, int(math.sqrt(tris / 2)))       # cells along x
m = max(1, (tris + 2 * k - 1) // (2 * k))  # cells along z
w = sys.stdout.write
w("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n")
w("camera { location <0.5, 2.2, -1.6> look_at <0.5, 0, 0.45> angle 60 }\n")
w("light_source { <-3, 6, -4> rgb 1 }\nlight_source { <4, 3, -2> rgb 0.3 }\n")
w("background { rgb <0.5, 0.6, 0.8> }\n")
def height(x, z):
    return 0.05 * math.sin(23.0 * x) * math.cos(17.0 * z) + 0.02 * math.sin(61.0 * (x + z))
def normal(x, z):
    hx = 0.05 * 23.0 * math.cos(23.0 * x) * math.cos(17.0 * z) + 0.02 * 61.0 * math.cos(61.0 * (x + z))
    hz = -0.05 * 17.0 * math.sin(23.0 * x) * math.sin(17.0 * z) + 0.02 * 61.0 * math.cos(61.0 * (x + z))
    return (-hx, 1.0, -hz)
w("#declare Sheet = mesh2 {\nvertex_vectors { %d,\n" % ((k + 1) * (m + 1)))
for j in range(m + 1):
    z = j / m
    w("".join("<%.6f,%.6f,%.6f>," % (i / k, height(i / k, z), z) for i in range(k + 1)) + "\n")
w("}\nnormal_vectors { %d,\n" % ((k + 1) * (m + 1)))
for j in range(m + 1):
    z = j / m
    w("".join("<%.5f,%.5f,%.5f>," % normal(i / k, z) for i in range(k + 1)) + "\n")
w("}\nface_indices { %d,\n" % (2 * k * m))
for j in range(m):
    row = []
    for i in range(k):
        a = j * (k + 1) + i
        b, c, d = a + 1, a + k + 1, a + k + 2
        row.append("<%d,%d,%d>,<%d,%d,%d>," % (a, b, d, a, d, c))
    w("".join(row) + "\n")
w("}\n}\n")
for c in range(copies):
    s = 1.0 / copies
    w("object { Sheet pigment { rgb <0.9, 0.75, 0.5> } finish { phong 0.5 } scale <%g, 1, 1> translate <%g, 0, 0> }\n" % (s, c * s))
print("// %d triangles in the mesh, placed %d times" % (2 * k * m, copies), file=sys.stderr)
PY
ls -l "$TMP/mesh.pov" | awk '{printf "scene file: %.1f MB\n", $5 / 1e6}'
echo "load: $(uptime | sed 's/.*load average: //')"
cd "$TMP"
/usr/bin/time -f "%e %U %S %M" -o pov.time povray +Imesh.pov +Opov.png +W$W +H$H -D +WT1 +FN16 File_Gamma=1.0 2>pov.err
/usr/bin/time -f "%e %U %S %M" -o snell.time "$SNELL" +Imesh.pov +Osnell.png +W$W +H$H -D +WT1 +FN16 File_Gamma=1.0 --stats=stats.json 2>snell.err
secs() { grep -E "^ *$1 Time:" pov.err | sed -n 's/.*(\([0-9.]*\) seconds).*/\1/p' | head -1; }
pt=$(secs Parse)
bt=$(secs Bounding)
tt=$(secs Trace)
python3 - pov.time snell.time stats.json "$pt" "$bt" "$tt" <<'PY'
import json, sys
def tm(f):
    e, u, s, m = open(f).read().split()[-4:]
    return float(e), float(u) + float(s), int(m) / 1024
pe, pc, pm = tm(sys.argv[1]); se, sc, sm = tm(sys.argv[2])
st = json.load(open(sys.argv[3]))
print("| renderer | parse s | build s | trace s | CPU s | wall s | peak MB |")
print("|---|---|---|---|---|---|---|")
print("| POV-Ray 3.7.0.10 | %s | %s | %s | %.2f | %.2f | %.0f |" % (sys.argv[4] or "?", sys.argv[5] or "?", sys.argv[6] or "?", pc, pe, pm))
print("| snell | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f |" % (st.get("parse_s", 0), st.get("build_s", 0), st.get("trace_s", 0), sc, se, sm))
PY
echo "snell against POV-Ray: $(idiff -v -fail 0.02 pov.png snell.png 2>&1 | grep -E "Peak SNR|over 0.02" | tr '\n' ' ')"
echo "load: $(uptime | sed 's/.*load average: //')"

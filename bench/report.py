#!/usr/bin/env python3
"""bench/report.py: turn bench/run.sh's raw measurements into tables.

Input: results.tsv (one line per render: part, scene, renderer, run, wall
seconds, peak KB, CPU seconds, parse/build/trace seconds, status, image) and compare.tsv
(part, scene, PSNR dB, percent of pixels off by more than 0.02). Every
figure is the median over the runs that succeeded; a failed run is left
out and counted. The goals of issue 5 are checked at the end; they are
benchmarks, so an unmet goal is reported, never an error.
"""
import math
import statistics
import sys
from collections import defaultdict

markdown = "--markdown" in sys.argv
args = [a for a in sys.argv[1:] if a != "--markdown"]
# --res WxH: the scenes' resolution; the speed goal is set at 1024x768
res = None
if "--res" in args:
    i = args.index("--res")
    res = args[i + 1] if i + 1 < len(args) else None
    del args[i:i + 2]
paths = args
if len(paths) != 2:
    sys.exit("usage: report.py [--markdown] [--res WxH] results.tsv compare.tsv")

runs = defaultdict(list)          # (part, scene, renderer) -> [row dict]
failed = defaultdict(int)
order = []
for line in open(paths[0]):
    f = line.rstrip("\n").split("\t")
    if len(f) < 12:
        continue
    part, scene, who, run, wall, peak, cpu, parse, build, trace, status, _ = f
    key = (part, scene, who)
    if key not in runs and key not in failed:
        order.append(key)
    if status != "ok":
        failed[key] += 1
        runs.setdefault(key, [])
        continue
    runs[key].append({"wall": float(wall), "peak": float(peak), "cpu": float(cpu), "parse": float(parse),
                      "build": float(build), "trace": float(trace)})

quality = {}
for line in open(paths[1]):
    f = line.rstrip("\n").split("\t")
    if len(f) == 4:
        quality[(f[0], f[1])] = (float(f[2]), float(f[3]))


def med(key, field):
    vals = [r[field] for r in runs.get(key, []) if not math.isnan(r[field])]
    return statistics.median(vals) if vals else float("nan")


def fmt(x, spec=".3f", unit=""):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return format(x, spec) + unit


def table(title, head, rows):
    print()
    print(title)
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "|".join("---" for _ in head) + "|")
        for r in rows:
            print("| " + " | ".join(r) + " |")
        return
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    print("  ".join(h.rjust(w) for h, w in zip(head, widths)))
    for r in rows:
        print("  ".join(c.rjust(w) for c, w in zip(r, widths)))


def note_failures(part, scene):
    n = sum(failed.get((part, scene, who), 0) for who in ("povray", "snell"))
    return "" if n == 0 else " (%d failed)" % n


goals = []

# scenes
scene_names = [s for (p, s, w) in order if p == "scenes" and w == "povray"]
rows = []
for s in scene_names:
    pw, sw = med(("scenes", s, "povray"), "wall"), med(("scenes", s, "snell"), "wall")
    pt, st = med(("scenes", s, "povray"), "trace"), med(("scenes", s, "snell"), "trace")
    pm, sm = med(("scenes", s, "povray"), "peak"), med(("scenes", s, "snell"), "peak")
    pc, sc = med(("scenes", s, "povray"), "cpu"), med(("scenes", s, "snell"), "cpu")
    q = quality.get(("scenes", s), (float("nan"), float("nan")))
    ratio = pw / sw if sw > 0 else float("nan")
    rows.append([s + note_failures("scenes", s), fmt(pw), fmt(sw), fmt(ratio, ".2f", "x"),
                 fmt(pt), fmt(st), fmt(pc), fmt(sc), fmt(pm / 1024, ".1f"), fmt(sm / 1024, ".1f"),
                 fmt(q[0], ".1f"), fmt(q[1], ".2f")])
    if not math.isnan(ratio):
        where = "" if res in (None, "1024x768") else " (here at %s; the goal is at 1024x768)" % res
        goals.append(("%s: snell >= 3x faster than POV-Ray at >= 40 dB%s" % (s, where),
                      ratio >= 3 and q[0] >= 40, "%.2fx, %s dB" % (ratio, fmt(q[0], ".1f"))))
if rows:
    table("Scenes (median wall s; trace s = render loop only; CPU s = user+sys; peak MB; PSNR of snell vs POV-Ray)",
          ["scene", "povray s", "snell s", "speed-up", "pov trace", "snell trace", "pov CPU", "snell CPU",
           "pov MB", "snell MB", "PSNR dB", "% off>0.02"], rows)

# scaling
sizes = sorted({int(p.split("-")[1]) for (p, s, w) in order if p.startswith("scaling-")})
rows = []
for n in sizes:
    part = "scaling-%d" % n
    q = quality.get((part, "spheres"), (float("nan"), float("nan")))
    for who in ("povray", "snell"):
        key = (part, "spheres", who)
        if key not in runs:
            continue
        rows.append([str(n), who + note_failures(part, "spheres") if who == "povray" else who,
                     fmt(med(key, "parse")), fmt(med(key, "build")), fmt(med(key, "trace")),
                     fmt(med(key, "wall")), fmt(med(key, "cpu")), fmt(med(key, "peak") / 1024, ".1f"),
                     fmt(q[0], ".1f") if who == "snell" else ""])
if rows:
    table("Scaling: bench/scenes/spheres.pov, Declare=N=... (parse/build/render/wall s, peak MB)",
          ["N", "renderer", "parse", "build", "render", "wall", "CPU", "peak MB", "PSNR dB"], rows)
    if len(sizes) >= 2:
        lo, hi = sizes[0], sizes[-1]
        for who in ("povray", "snell"):
            a = med(("scaling-%d" % lo, "spheres", who), "wall")
            b = med(("scaling-%d" % hi, "spheres", who), "wall")
            if a > 0 and not math.isnan(b):
                print("  %s: N=%d takes %.2fx the wall time of N=%d" % (who, hi, b / a, lo))
                if who == "snell" and lo == 1000 and hi == 1000000:
                    goals.append(("1M spheres in < 3x the time of 1k", b / a < 3, "%.2fx" % (b / a)))

# threads: writing the picture, and with -F (no OpenImageIO load beside the render)
for prefix, what in (("threads", ""), ("threadsnofile", ", -F")):
    parts = sorted({p for (p, s, w) in order if p.startswith(prefix + "-")},
                   key=lambda p: int(p.split("-")[1]))
    if len(parts) != 2:
        continue
    one, many = parts
    scene = next(s for (p, s, w) in order if p == one)
    rows = []
    for p in parts:
        key = (p, scene, "snell")
        rows.append([p.split("-")[1], fmt(med(key, "wall")), fmt(med(key, "trace")), fmt(med(key, "cpu"))])
    table("Threads: snell on %s%s" % (scene, what), ["threads", "wall s", "trace s", "CPU s"], rows)
    t1, tn = med((one, scene, "snell"), "trace"), med((many, scene, "snell"), "trace")
    if tn > 0:
        k = int(many.split("-")[1])
        print("  speed-up of the render loop with %d threads: %.2fx" % (k, t1 / tn))
        if k == 2:
            goals.append(("2 threads >= 1.9x one (render loop%s)" % what, t1 / tn >= 1.9, "%.2fx" % (t1 / tn)))

# startup: writing a 1x1 PNG, and with -F (no output file)
rows = []
for part, what in (("startup", "PNG"), ("startup-nofile", "-F")):
    for who in ("povray", "snell"):
        key = (part, "empty", who)
        if key in runs:
            w = med(key, "wall") * 1000
            rows.append([who, what, fmt(w, ".1f"), fmt(med(key, "peak") / 1024, ".1f")])
            if who == "snell":
                goals.append(("start-up under 10 ms (%s)" % what, w < 10, "%.1f ms" % w))
if rows:
    table("Start-up: empty scene at 1x1 (median of 11, ms; peak MB)",
          ["renderer", "output", "wall ms", "peak MB"], rows)

if goals:
    table("Goals (benchmarks, not tests)", ["goal", "met", "figure"],
          [[g, "yes" if ok else "NO", fig] for g, ok, fig in goals])

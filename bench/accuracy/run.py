#!/usr/bin/env python3
"""What accuracy costs in time: sweep each quality knob, for snell and povray.

Each knob (antialiasing method 1 and 2 with their threshold and depth,
jitter amount, max_trace_level, adc_bailout, area-light samples and
adaptive, media samples, intervals and method, photon spacing, and snell's
--fresnel) is swept over its settings on a scene
chosen to stress it, everything else at POV-Ray's defaults. Every setting
is rendered by snell and, where the knob exists there, by povray in the
same run; the runs go round all settings in turn, so a change of machine
load touches every setting alike. For each setting: the median CPU time
(user + system, all threads) less the renderer's start-up on that scene,
the median wall time, and the error against a converged reference of the
same scene rendered by the same renderer at extreme settings, as RMSE and
PSNR of linear 16-bit images (idiff). Writes docs/accuracy.csv,
docs/accuracy.png (gnuplot) and docs/accuracy.md; every figure and every
sentence of advice in the doc is computed by this run.

Usage (from anywhere; povray is taken from PATH, snell from --snell, else
$SNELL, else ./src/snell as in a build folder, else the source tree's
src/snell):

    bench/accuracy/run.py [--snell PATH] [--size 320x240] [--runs 3] [--threads 2]
                          [--long 3] [--renderers povray,snell] [--out docs] [--quick]
                          [--knobs photon_spacing,...] [--redoc]

--quick renders the first and last setting of each knob once at 160x120 and
writes its files to a temporary folder unless --out is given: a smoke test.

With --knobs the run replaces only those knobs' figures: it merges into the
folder's accuracy.csv and accuracy-runs.json (the runs, with their settings
and references) and the doc is written from all of them. --redoc writes the
doc and the plot again from those two files alone.
"""
import argparse
import csv
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(HERE, "scenes")
RENDERERS = ("povray", "snell")

# Every render writes a linear 16-bit PNG: the same format for both renderers
# (POV-Ray's EXR is half float, which would cap its PSNR near 75 dB), values
# clipped to [0, 1] as in any 8- or 16-bit output.
OUTPUT = ["+FN16", "File_Gamma=1.0"]

AA_M1 = ["+R3", "-J"]
THRESHOLDS = ("0.9", "0.6", "0.3", "0.1", "0.03", "0.0")

# The converged references, one per scene: (switches, supersampling factor).
# With a factor k the scene is rendered at k times the size and reduced with
# a box filter, so each pixel is the mean over its own square.
REFERENCES = {
    "checker.pov": (["+A0.0", "+R9", "+J"], 2),
    "highlights.pov": (["+A0.0", "+R9", "+J"], 2),
    "glass.pov": (["-A", "Declare=MTL=64", "Declare=BAIL=0.00001"], 1),
    "softshadow.pov": (["-A", "Declare=AL=65"], 1),
    "media.pov": (["-A", "Declare=MI=3", "Declare=MS=40"], 1),
    "caustics.pov": (["-A", "Declare=SP=0.001"], 1),
    "radiosity.pov": (["-A", "Declare=CNT=400", "Declare=EB=0.3", "Declare=PE=0.005",
                       "Declare=RL=4"], 1),
}
REF_WORDS = {
    "checker.pov": "`+A0.0 +R9 +J` at twice the width and height, reduced 2x2 to 1 with a box filter",
    "highlights.pov": "`+A0.0 +R9 +J` at twice the width and height, reduced 2x2 to 1 with a box filter",
    "glass.pov": "`max_trace_level 64`, `adc_bailout 0.00001`, `-A`",
    "softshadow.pov": "a 65x65 area light, fully subdivided, `-A`",
    "media.pov": "media `intervals 3`, `samples 40` (method 3), `-A`",
    "caustics.pov": "photon `spacing 0.001` (about 2.5 million photons stored), `-A`",
    "radiosity.pov": "radiosity `count 400`, `error_bound 0.3`, `pretrace_end 0.005`, "
                     "`recursion_limit 4`, `-A`",
}

# Scenes rendered with one thread whatever --threads says: POV-Ray's
# radiosity picture depends on how its threads share the pretrace, and is
# reproducible only with +WT1.
ONE_THREAD = {"radiosity.pov"}


def threshold_sweep(method):
    am = [] if method == 1 else ["+AM2"]
    lab = "" if method == 1 else "+AM2 "
    return [("-A", ["-A"])] + [(lab + "+A" + t, am + ["+A" + t] + AA_M1) for t in THRESHOLDS]


def threshold_knobs(prefix, scene):
    """The +A threshold sweeps of both antialiasing methods on one scene."""
    return [dict(name="%s_threshold_m%d" % (prefix, m), title="+A threshold, method %d" % m,
                 scene=scene, settings=threshold_sweep(m),
                 default=("+AM2 " if m == 2 else "") + "+A0.3", renderers=RENDERERS,
                 monotone=True, fixed=("+AM2 " if m == 2 else "") + "+R3 -J")
            for m in (1, 2)]


# Each knob: name, title, scene, [(label, switches)], the default's label,
# renderers, monotone (later settings should cost more and err less), and
# what is held fixed.
KNOBS = [
    *threshold_knobs("aa", "checker.pov"),
    dict(name="aa_depth_m1", title="+R depth, method 1", scene="checker.pov",
         settings=[("+R%d" % r, ["+A0.3", "+R%d" % r, "-J"]) for r in range(1, 7)],
         default="+R3", renderers=RENDERERS, monotone=True, fixed="+A0.3 -J"),
    dict(name="aa_depth_m2", title="+R depth, method 2", scene="checker.pov",
         settings=[("+AM2 +R%d" % r, ["+AM2", "+A0.3", "+R%d" % r, "-J"]) for r in range(1, 6)],
         default="+AM2 +R3", renderers=RENDERERS, monotone=True, fixed="+AM2 +A0.3 -J"),
    dict(name="jitter", title="+J jitter amount, method 1", scene="checker.pov",
         settings=[("-J", ["+A0.3", "+R3", "-J"])] +
                  [("+J%s" % j, ["+A0.3", "+R3", "+J%s" % j]) for j in ("0.25", "0.5", "0.75", "1.0")],
         default="+J1.0", renderers=RENDERERS, monotone=False, fixed="+A0.3 +R3"),
    *threshold_knobs("hl", "highlights.pov"),
    dict(name="max_trace_level", title="max_trace_level", scene="glass.pov",
         settings=[("%d" % m, ["-A", "Declare=MTL=%d" % m]) for m in (1, 2, 3, 5, 8, 12, 20, 40)],
         default="5", renderers=RENDERERS, monotone=True, fixed="adc_bailout 1/255, -A"),
    dict(name="adc_bailout", title="adc_bailout", scene="glass.pov",
         settings=[(lab, ["-A", "Declare=MTL=64", "Declare=BAIL=%s" % v])
                   for lab, v in (("0.3", "0.3"), ("0.1", "0.1"), ("0.03", "0.03"), ("0.01", "0.01"),
                                  ("1/255", "0.0039215686"), ("0.001", "0.001"), ("0.0001", "0.0001"))],
         default="1/255", renderers=RENDERERS, monotone=True, fixed="max_trace_level 64, -A"),
    dict(name="fresnel", title="--fresnel (snell only)", scene="glass.pov",
         settings=[(f, ["-A", "Declare=MTL=64", "Declare=BAIL=0.00001", "--fresnel=" + f])
                   for f in ("schlick", "exact")],
         default="exact", renderers=("snell",), monotone=True,
         fixed="the reference's max_trace_level 64 and adc_bailout 0.00001, -A"),
    dict(name="area_samples", title="area_light samples", scene="softshadow.pov",
         settings=[("%dx%d" % (n, n), ["-A", "Declare=AL=%d" % n]) for n in (2, 3, 5, 9, 17, 33)],
         default="5x5", renderers=RENDERERS, monotone=True, fixed="no adaptive (POV-Ray's 100), -A"),
    dict(name="area_adaptive", title="area_light adaptive, 33x33", scene="softshadow.pov",
         settings=[("adaptive %d" % a, ["-A", "Declare=AL=33", "Declare=AD=%d" % a]) for a in range(5)]
                  + [("none", ["-A", "Declare=AL=33"])],
         default="none", renderers=RENDERERS, monotone=True, fixed="33x33 samples, -A"),
    dict(name="media_samples", title="media samples, method 3", scene="media.pov",
         settings=[("samples %d" % n, ["-A", "Declare=MS=%d" % n]) for n in (1, 2, 4, 10, 20, 40)],
         default="samples 10", renderers=RENDERERS, monotone=True, fixed="method 3, 1 interval, -A"),
    dict(name="media_intervals", title="media intervals, method 3", scene="media.pov",
         settings=[("intervals %d" % n, ["-A", "Declare=MI=%d" % n]) for n in (1, 2, 4, 8)],
         default="intervals 1", renderers=RENDERERS, monotone=True, fixed="method 3, 10 samples, -A"),
    dict(name="media_method", title="media method, 10 samples", scene="media.pov",
         settings=[("method %d" % m, ["-A", "Declare=MM=%d" % m]) for m in (1, 2, 3)],
         default="method 3", renderers=RENDERERS, monotone=False, fixed="1 interval, 10 samples, -A"),
    dict(name="photon_spacing", title="photon spacing", scene="caustics.pov",
         settings=[("spacing %s" % v, ["-A", "Declare=SP=%s" % v])
                   for v in ("0.08", "0.04", "0.02", "0.01", "0.005", "0.0025")],
         default="spacing 0.02", renderers=RENDERERS, monotone=True,
         fixed="jitter 0, the default gather (20, 100) and radius estimate, -A"),
    dict(name="rad_count", title="radiosity count", scene="radiosity.pov",
         settings=[("count %d" % n, ["-A", "Declare=RL=4", "Declare=CNT=%d" % n])
                   for n in (10, 20, 35, 70, 150, 300)],
         default="count 35", renderers=RENDERERS, monotone=True,
         fixed="the reference's recursion_limit 4, the other radiosity settings at their defaults, "
               "+WT1, -A"),
    dict(name="rad_error_bound", title="radiosity error_bound", scene="radiosity.pov",
         settings=[("error_bound %s" % v, ["-A", "Declare=RL=4", "Declare=EB=%s" % v])
                   for v in ("1.8", "1.2", "0.8", "0.5", "0.3")],
         default="error_bound 1.8", renderers=RENDERERS, monotone=True,
         fixed="recursion_limit 4, count 35 and the other radiosity defaults, +WT1, -A"),
    dict(name="rad_pretrace_end", title="radiosity pretrace_end", scene="radiosity.pov",
         settings=[("pretrace_end %s" % v, ["-A", "Declare=RL=4", "Declare=PE=%s" % v])
                   for v in ("0.08", "0.04", "0.02", "0.01", "0.005")],
         default="pretrace_end 0.04", renderers=RENDERERS, monotone=True,
         fixed="pretrace_start 0.08, recursion_limit 4, count 35, error_bound 1.8, +WT1, -A"),
    dict(name="rad_recursion_limit", title="radiosity recursion_limit", scene="radiosity.pov",
         settings=[("recursion_limit %d" % n, ["-A", "Declare=RL=%d" % n]) for n in (1, 2, 3, 4)],
         default="recursion_limit 2", renderers=RENDERERS, monotone=True,
         fixed="count 35, error_bound 1.8 and the other radiosity defaults, +WT1, -A"),
]


def threads_for(args, scene):
    return 1 if scene in ONE_THREAD else args.threads


def find_snell(arg):
    for cand in ([arg] if arg else []) + [os.environ.get("SNELL"), "src/snell",
                                          os.path.join(TOP, "src", "snell")]:
        if not cand:
            continue
        if os.path.isdir(cand):
            cand = os.path.join(cand, "src", "snell")
        if os.access(cand, os.X_OK):
            return os.path.abspath(cand)
        if cand == arg:
            sys.exit("--snell %s: no snell binary there" % arg)
    sys.exit("no snell binary: build one (out of tree) and pass --snell BUILD_DIR/src/snell "
             "or set SNELL")


def timed(cmd):
    """Run cmd: its wall time and its CPU time (user + system, all threads)."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError("failed (%d): %s\n%s" % (code, " ".join(cmd), err[-2000:]))
    return wall, ru.ru_utime + ru.ru_stime


class Job:
    """One render: a renderer, a scene, its switches and a size."""

    def __init__(self, renderer, scene, switches, size):
        self.renderer, self.scene, self.switches, self.size = renderer, scene, switches, size
        self.walls, self.cpus = [], []
        self.path = None

    def key(self):
        return (self.renderer, self.scene, tuple(self.switches), self.size)


class Bench:
    def __init__(self, args, tmp):
        self.a, self.tmp = args, tmp
        self.jobs = {}
        self.count = 0

    def job(self, renderer, scene, switches, size):
        j = Job(renderer, scene, switches, size)
        return self.jobs.setdefault(j.key(), j)

    def cmd(self, j, out):
        exe = self.a.povray if j.renderer == "povray" else self.a.snell
        return [exe, "+I" + os.path.join(SCENES, j.scene), "+O" + out, "+W%d" % j.size[0],
                "+H%d" % j.size[1], "-D", "-GA", "+WT%d" % threads_for(self.a, j.scene)] + OUTPUT + j.switches

    def run(self, j):
        if j.path is None:
            self.count += 1
            j.path = os.path.join(self.tmp, "r%d.png" % self.count)
        cmd = self.cmd(j, j.path)
        stats = j.path + ".json"
        if j.renderer == "snell":
            cmd.append("--stats=" + stats)
        wall, cpu = timed(cmd)
        if j.renderer == "snell":
            # snell loads its image library, OpenImageIO (~0.4 s CPU), on a
            # thread of its own while it renders: that is not the render's
            # cost and its run-to-run spread would swamp short renders
            with open(stats) as f:
                cpu -= json.load(f).get("image_load_cpu_s", 0.0)
        j.walls.append(wall)
        j.cpus.append(cpu)

    def run_all(self, jobs, runs):
        """Rounds over all jobs; a job whose first run took over --long CPU
        seconds runs once (its relative noise is small)."""
        jobs = list(dict.fromkeys(jobs))
        for rnd in range(runs):
            todo = [j for j in jobs if len(j.cpus) <= rnd and (rnd == 0 or j.cpus[0] <= self.a.long)]
            if not todo:
                break
            print("round %d: %d renders" % (rnd + 1, len(todo)), flush=True)
            for j in todo:
                self.run(j)


def median(v):
    return statistics.median(v) if v else float("nan")


def rmse(img, ref):
    r = subprocess.run(["idiff", "-v", img, ref], capture_output=True, text=True)
    m = re.search(r"RMS error = ([0-9.eE+-]+)", r.stdout)
    if not m:
        raise RuntimeError("idiff %s %s:\n%s%s" % (img, ref, r.stdout, r.stderr))
    return float(m.group(1))


def psnr(e):
    return float("inf") if e <= 0 else 20 * math.log10(1.0 / e)


def reduce_box(src, size, dst):
    subprocess.run(["oiiotool", src, "--resize:filter=box", "%dx%d" % size, "-d", "float",
                    "-o", dst], check=True, capture_output=True)


def sweep(args, tmp):
    b = Bench(args, tmp)
    size = args.size
    knobs = []
    for k in KNOBS:
        if args.knobs and k["name"] not in args.knobs:
            continue
        k = dict(k)
        rs = [r for r in k["renderers"] if r in args.renderers]
        if not rs:
            continue
        k["renderers"] = rs
        if args.quick:
            k["settings"] = [k["settings"][0], k["settings"][-1]]
        knobs.append(k)
    scenes = list(dict.fromkeys(k["scene"] for k in knobs))
    used = {s: sorted({r for k in knobs if k["scene"] == s for r in k["renderers"]}) for s in scenes}
    # the references and the start-up (the scene at 1x1) first, then the sweep
    refs, start = {}, {}
    for s in scenes:
        sw, f = REFERENCES[s]
        for r in used[s]:
            refs[(s, r)] = b.job(r, s, sw, (size[0] * f, size[1] * f))
            start[(s, r)] = b.job(r, s, ["-A"], (1, 1))
    t0 = time.monotonic()
    print("references: %d renders" % len(refs), flush=True)
    b.run_all(list(refs.values()), 1)
    print("references took %.0f s" % (time.monotonic() - t0), flush=True)
    for (s, r), j in refs.items():
        f = REFERENCES[s][1]
        if f != 1:
            small = os.path.join(tmp, "ref-%s-%s.exr" % (s[:-4], r))
            reduce_box(j.path, size, small)
            j.ref_path = small
        else:
            j.ref_path = j.path
    b.run_all(list(start.values()), max(args.runs, 5))
    sweep_jobs = []
    for k in knobs:
        for lab, sw in k["settings"]:
            for r in k["renderers"]:
                sweep_jobs.append(b.job(r, k["scene"], sw, size))
    b.run_all(sweep_jobs, args.runs)
    args.render_cpu = sum(sum(j.cpus) for j in b.jobs.values())

    rows = []
    for k in knobs:
        for r in k["renderers"]:
            st = median(start[(k["scene"], r)].cpus)
            ref = refs[(k["scene"], r)]
            for lab, sw in k["settings"]:
                j = b.job(r, k["scene"], sw, size)
                e = rmse(j.path, ref.ref_path)
                cpu = median(j.cpus)
                rows.append({
                    "knob": k["name"], "scene": k["scene"], "setting": lab,
                    "default": "yes" if lab == k["default"] else "",
                    "renderer": r, "runs": len(j.cpus),
                    "cpu_s": "%.4f" % cpu, "startup_cpu_s": "%.4f" % st,
                    "net_cpu_s": "%.4f" % max(cpu - st, 0.001),
                    "wall_s": "%.4f" % median(j.walls),
                    "rmse": "%.6g" % e, "psnr_db": "%.2f" % psnr(e),
                    "switches": " ".join(sw)})
                print("%-16s %-6s %-14s cpu %7.3fs  RMSE %.6f  PSNR %6.2f dB" %
                      (k["name"], r, lab, cpu - st, e, psnr(e)), flush=True)
    refinfo = []
    for s in scenes:
        entry = {"scene": s}
        for r in used[s]:
            j = refs[(s, r)]
            entry[r] = (median(j.cpus), median(j.walls))
        if len(used[s]) == 2:
            entry["agree"] = psnr(rmse(refs[(s, "snell")].ref_path, refs[(s, "povray")].ref_path))
        refinfo.append(entry)
    return knobs, rows, refinfo


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def num(r, key):
    return float(r[key])


def series(rows):
    out = {}
    for r in rows:
        out.setdefault((r["knob"], r["renderer"]), []).append(r)
    return out


def plot(knobs, rows, png, tmp):
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no plot", file=sys.stderr)
        return False
    ser = series(rows)
    scenes = list(dict.fromkeys(k["scene"] for k in knobs))
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
    panels = []
    for s in scenes:
        plots = []
        ks = [k for k in knobs if k["scene"] == s]
        for ci, k in enumerate(ks):
            for r in k["renderers"]:
                pts = [(num(x, "net_cpu_s"), num(x, "psnr_db")) for x in ser[(k["name"], r)]
                       if not math.isinf(num(x, "psnr_db"))]
                if not pts:
                    continue
                fn = os.path.join(tmp, "%s-%s.dat" % (k["name"], r))
                with open(fn, "w") as f:
                    for t, db in pts:
                        f.write("%g %g\n" % (t, db))
                plots.append("'%s' using 1:2 with linespoints lw 2 pt %d ps 0.8 dt %d lc rgb '%s' "
                             "title '%s, %s'" % (fn, 7 if r == "snell" else 6, 1 if r == "snell" else 2,
                                                colours[ci % len(colours)], k["title"], r))
        if plots:
            panels.append("set title '%s'\nplot %s\n" % (s, ", \\\n  ".join(plots)))
    cols = 2 if len(panels) > 1 else 1
    rowsn = (len(panels) + cols - 1) // cols
    script = """set terminal pngcairo size %d,%d font ',9' noenhanced
set output '%s'
set logscale x
set xlabel 'CPU seconds per render, less start-up (log scale)'
set ylabel 'PSNR against the converged reference (dB)'
set key top left font ',8' opaque
set grid
set multiplot layout %d,%d title 'Error against time: solid snell, dashed POV-Ray'
%sunset multiplot
""" % (600 * cols, 450 * rowsn + 30, png, rowsn, cols, "".join(panels))
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return True


def fmt_ratio(x):
    return "%.1f×" % x if x >= 1.95 else "%.2f×" % x


def fmt_db(x):
    return "%.1f dB" % x if not math.isinf(x) else "everything left (it is the reference)"


def buys(x):
    """'buys 2.1 dB', or 'loses 0.3 dB' when the step made things worse."""
    return "buys " + fmt_db(x) if x >= 0 else "loses " + fmt_db(-x)


def loses(x):
    return "loses " + fmt_db(x) if x >= 0 else "gains " + fmt_db(-x)


def knob_advice(k, rs):
    """Sentences on one knob for one renderer, from its rows in order."""
    t = [max(num(r, "net_cpu_s"), 1e-3) for r in rs]
    db = [num(r, "psnr_db") for r in rs]
    lab = [r["setting"] for r in rs]
    d = lab.index(k["default"]) if k["default"] in lab else 0
    out = []
    if d > 0:
        out.append("`%s` (the default) costs %s and %s over `%s`" %
                   (lab[d], fmt_ratio(t[d] / t[0]), buys(db[d] - db[0]), lab[0]))
        if d - 1 > 0:
            out.append("`%s` takes %s the default's time and %s" %
                       (lab[d - 1], fmt_ratio(t[d - 1] / t[d]), loses(db[d] - db[d - 1])))
    if d + 1 < len(rs):
        out.append("`%s` beyond `%s` %s for %s" %
                   (lab[d + 1], lab[d], buys(db[d + 1] - db[d]), fmt_ratio(t[d + 1] / t[d])))
    if d + 2 < len(rs):
        out.append("`%s` beyond `%s` %s for %s" %
                   (lab[-1], lab[-2], buys(db[-1] - db[-2]), fmt_ratio(t[-1] / t[-2])))
    finite = [x for x in db if not math.isinf(x)]
    if finite and len(rs) > 2:
        best = max(finite)
        i = next(i for i, x in enumerate(db) if x >= best - 1.0)
        out.append("the cheapest setting within 1 dB of the best (%.1f dB) is `%s`, at %s the default's "
                   "time" % (best, lab[i], fmt_ratio(t[i] / t[d])))
    return "; ".join(out) + "."


def best_buys(knobs, ser, r):
    """For one renderer, the moves up from each knob's default on one scene,
    best first by dB gained per doubling of CPU time (a move that costs
    less than 10% more counts as 0.14 of a doubling)."""
    moves = []
    for k in knobs:
        if not k["monotone"] or r not in k["renderers"]:
            continue
        rs = ser[(k["name"], r)]
        lab = [x["setting"] for x in rs]
        if k["default"] not in lab:
            continue
        d = lab.index(k["default"])
        td, dbd = max(num(rs[d], "net_cpu_s"), 1e-3), num(rs[d], "psnr_db")
        for x in rs[d + 1:]:
            gain = num(x, "psnr_db") - dbd
            cost = max(num(x, "net_cpu_s"), 1e-3) / td
            if math.isinf(gain) or gain <= 0.2:
                continue
            moves.append((gain / max(math.log2(max(cost, 1.0)), 0.14), k, x["setting"], gain, cost))
    moves.sort(key=lambda m: -m[0])
    return moves


def oddities(knobs, rows):
    """Steps of a monotone knob where a costlier setting errs more, or a
    setting meant to be costlier takes less time."""
    ser = series(rows)
    out = []
    for k in knobs:
        if not k["monotone"]:
            continue
        for r in k["renderers"]:
            rs = ser[(k["name"], r)]
            for a, b in zip(rs, rs[1:]):
                da, db_ = num(a, "psnr_db"), num(b, "psnr_db")
                ta, tb = num(a, "net_cpu_s"), num(b, "net_cpu_s")
                if db_ < da - 0.5:
                    out.append("%s, %s: `%s` after `%s` loses %.1f dB" %
                               (k["title"], r, b["setting"], a["setting"], da - db_))
                if tb < 0.85 * ta and ta - tb > 0.02:
                    out.append("%s, %s: `%s` takes %.2f× the time of the cheaper `%s`" %
                               (k["title"], r, b["setting"], tb / ta, a["setting"]))
    return out


def run_words(r):
    """One run of the script, in a line of the doc."""
    return ("`bench/accuracy/run.py --size %s --runs %d --threads %d --long %g%s` on %s, %s, POV-Ray %s, "
            "load average %.1f at the start; %s minutes of wall time, its renders %s CPU minutes" %
            (r["size"], r["runs"], r["threads"], r["long"],
             " --knobs " + ",".join(r["knobs"]) if r.get("partial") else "",
             r["date"], r["cpu"], r["pov_version"], r["load"],
             "%.1f" % r["wall_min"] if r.get("wall_min") is not None else "?",
             "%.1f" % r["render_cpu_min"] if r.get("render_cpu_min") is not None else "?"))


def write_doc(knobs, rows, runs, path, plotted):
    ser = series(rows)
    refinfo = [e for r in runs for e in r["refs"]]
    with open(path, "w") as f:
        f.write("# What accuracy costs in time\n\n")
        if len(runs) == 1:
            f.write("Generated by %s. " % run_words(runs[0]))
        else:
            f.write("Generated by %d runs of the script, each for the knobs it names (a run with "
                    "`--knobs` replaces those knobs' figures and keeps the others'):\n\n" % len(runs))
            for r in runs:
                f.write("- %s: %s.\n" % (", ".join("`%s`" % k for k in r["knobs"]), run_words(r)))
            f.write("\n")
        f.write("Every figure and every sentence of advice below is computed by the script from "
                "those runs' measurements and overwritten by the next; the CSV is "
                "[accuracy.csv](accuracy.csv), the runs and their references "
                "[accuracy-runs.json](accuracy-runs.json).\n\n")
        f.write("## How it is measured\n\n")
        f.write(
            "Each knob is swept on a scene chosen to stress it (`bench/accuracy/scenes/`), with "
            "everything else at POV-Ray's defaults (antialiasing, where it is on, at `+A0.3 +R3` "
            "and `-J` unless jitter is the knob). Each setting is rendered by snell and, where the "
            "knob exists there, by POV-Ray in the same run, at its run's size and thread count "
            "(radiosity always with `+WT1`: POV-Ray's radiosity picture is reproducible only on one "
            "thread), as linear 16-bit PNG (`+FN16 File_Gamma=1.0`).\n\n"
            "- **Time** is the median over the run's `--runs` (a render whose first run takes more "
            "than `--long` CPU seconds runs once) of the renderer's CPU time, user plus system over "
            "all threads, less "
            "its start-up: the same scene rendered at 1x1 (median of at least 5 runs). snell's "
            "CPU time is also taken without the loading of OpenImageIO, its image library, which it "
            "does on a thread of its own while it renders (about 0.4 s of CPU, from `--stats`' "
            "`image_load_cpu_s`; its spread from run to run would swamp the short renders). "
            "CPU time rather than wall time because "
            "the machine is shared: wall time measures the waiting as well. The runs go round all "
            "settings in turn, so a change of load touches every setting alike. Median wall times "
            "are in the CSV.\n"
            "- **Error** is the RMSE over all pixels and channels (values in [0, 1]) against a "
            "converged reference, and PSNR = 20·log10(1/RMSE). **Each renderer is measured "
            "against its own reference**, the same scene rendered by the same renderer at extreme "
            "settings, so the figures say what a knob buys in that renderer, not how far the two "
            "renderers are apart (that is the last table).\n\n")
        f.write("| scene | what it stresses | reference |\n|---|---|---|\n")
        what = {"checker.pov": "a fine checker to the horizon: aliasing",
                "highlights.pov": "small hard highlights: antialiasing of highlights",
                "glass.pov": "nested glass spheres between two facing mirrors: deep recursion",
                "softshadow.pov": "soft shadows from a 3x3-unit area light",
                "media.pov": "a spotlight beam in scattering media and a glowing cloud of turbulent density",
                "caustics.pov": "a glass sphere's and a metal ring's caustics on a floor: photon mapping",
                "radiosity.pov": "a closed room lit by one light and the light its walls gather: radiosity"}
        for e in refinfo:
            f.write("| `%s` | %s | %s |\n" % (e["scene"], what.get(e["scene"], ""), REF_WORDS[e["scene"]]))
        f.write("\n")
        if plotted:
            f.write("![error against time, one curve per knob and renderer](accuracy.png)\n\n")
        f.write("## Advice, in numbers\n\n")
        f.write("Times are ratios of CPU time less start-up; dB are PSNR differences. POV-Ray's "
                "figures follow snell's where the knob exists there.\n\n")
        for k in knobs:
            parts = []
            for r in k["renderers"]:
                rs = ser[(k["name"], r)]
                parts.append("%s: %s" % ("snell" if r == "snell" else "POV-Ray", knob_advice(k, rs)))
            parts.sort(key=lambda p: not p.startswith("snell"))
            f.write("- **%s** on `%s` (%s): %s\n" % (k["title"], k["scene"], k["fixed"],
                                                     " ".join(parts)))
        f.write("\n")
        for sc in dict.fromkeys(k["scene"] for k in knobs):
            ks = [k for k in knobs if k["scene"] == sc]
            if len([k for k in ks if k["monotone"]]) < 2:
                continue
            parts = []
            for r in ("snell", "povray"):
                mv = best_buys(ks, ser, r)[:3]
                if mv:
                    parts.append("%s: %s" % ("snell" if r == "snell" else "POV-Ray", "; ".join(
                        "%s `%s` (%s for %s)" % (k["title"], lab, buys(g), fmt_ratio(c))
                        for _, k, lab, g, c in mv)))
            if parts:
                f.write("**The best buys on `%s`**, from the defaults, ranked by dB gained per "
                        "doubling of CPU time: %s.\n\n" % (sc, ". ".join(parts)))
        both = [k for k in knobs if len(k["renderers"]) == 2]
        if both:
            f.write("**snell against POV-Ray at equal settings**: median, over each knob's "
                    "settings, of snell's time over POV-Ray's, and snell's PSNR less POV-Ray's "
                    "(each against its own reference).\n\n| knob | scene | time, snell/POV-Ray | "
                    "PSNR, snell − POV-Ray |\n|---|---|---|---|\n")
            for k in both:
                sn, po = ser[(k["name"], "snell")], ser[(k["name"], "povray")]
                rt = [max(num(a, "net_cpu_s"), 1e-3) / max(num(b, "net_cpu_s"), 1e-3)
                      for a, b in zip(sn, po)]
                dd = [num(a, "psnr_db") - num(b, "psnr_db") for a, b in zip(sn, po)
                      if not math.isinf(num(a, "psnr_db")) and not math.isinf(num(b, "psnr_db"))]
                f.write("| %s | `%s` | %.2f | %s |\n" % (k["title"], k["scene"], median(rt),
                                                        "%+.1f dB" % median(dd) if dd else "–"))
            f.write("\n")
        odd = oddities(knobs, rows)
        f.write("## What does not behave as it should\n\n")
        if odd:
            f.write("Steps of a knob where a setting meant to be more accurate loses more than "
                    "0.5 dB, or one meant to cost more takes less than 0.85× the time (found by the "
                    "script; a time step among renders of a few tenths of a CPU second is as likely "
                    "the shared machine's noise as the knob):\n\n")
            f.write("".join("- %s\n" % o for o in odd) + "\n")
        else:
            f.write("No knob step lost more than 0.5 dB with a costlier setting or took less than "
                    "0.85× the time of a cheaper one.\n\n")
        f.write(NOTES)
        f.write("## The references\n\nCPU and wall time of each reference render (one run), and "
                "how far the two renderers' references are apart (PSNR of snell's against "
                "POV-Ray's).\n\n| scene | snell CPU s | POV-Ray CPU s | snell vs POV-Ray |\n"
                "|---|---|---|---|\n")
        for e in refinfo:
            sn = e.get("snell")
            po = e.get("povray")
            f.write("| `%s` | %s | %s | %s |\n" % (
                e["scene"], "%.2f" % sn[0] if sn and sn[0] is not None else "–",
                "%.2f" % po[0] if po and po[0] is not None else "–",
                "%.1f dB" % e["agree"] if "agree" in e else "–"))
        f.write("\n## All figures\n\nCPU seconds less start-up (median), PSNR in dB; "
                "* marks the default.\n\n"
                "| knob | scene | setting | snell s | snell dB | POV-Ray s | POV-Ray dB |\n"
                "|---|---|---|---|---|---|---|\n")
        for k in knobs:
            sn = {r["setting"]: r for r in ser.get((k["name"], "snell"), [])}
            po = {r["setting"]: r for r in ser.get((k["name"], "povray"), [])}
            for lab, _ in k["settings"]:
                cells = []
                for d in (sn, po):
                    r = d.get(lab)
                    cells += (["%.3f" % num(r, "net_cpu_s"), r["psnr_db"]] if r else ["–", "–"])
                f.write("| %s | `%s` | `%s`%s | %s |\n" % (k["title"], k["scene"], lab,
                                                         " *" if lab == k["default"] else "",
                                                         " | ".join(cells)))


NOTES = """## Notes

- **Jitter is not the same in the two renderers.** Both move each
  antialiasing sample by an offset in [−0.5, 0.5) times the jitter amount
  over the grid size, and both are deterministic (the same picture on every
  run and for any thread count). snell's offset is a hash of the sample's
  unjittered position, that is of the pixel and the sample's index in it;
  POV-Ray looks its offset up in a fixed table of its own, indexed through
  its permutation table by the sample position. So the two renderers jitter
  the same sample differently, and the jitter curves of the two may differ
  even where everything else matches; the other antialiasing knobs are run
  with `-J`, where both trace exactly the same sample positions.
- **adaptive** is POV-Ray's recursive corner subdivision of the light: at
  level below `adaptive` a region is always split, past it only where two
  neighbouring corners differ by more than 0.1. Without `adaptive` (POV-Ray's
  default of 100) every sample is traced, once.
- `--fresnel` is snell's only quality knob of its own and has two settings,
  so it is compared at the reference's depth, where the formula is the only
  difference.
- **Radiosity** (`radiosity.pov`, always `+WT1`): the sweeps of `count`,
  `error_bound` and `pretrace_end` hold `recursion_limit` at the
  reference's 4, because at the default 2 the missing bounces dominate the
  error and hide what the other knobs buy; `recursion_limit` itself is
  swept at the defaults. The reference is a sampled estimate too, so the
  curves flatten where they reach its own noise. snell's final render
  keeps none of the samples it gathers (docs/radiosity.md), which is why a
  small `error_bound` costs it more than it costs POV-Ray.
- **Photon spacing**: a finer spacing is not always better. POV-Ray
  estimates the gather radius from the density of a sample of the stored
  photons (drawn with the C library's `rand()`, which snell reproduces),
  and at some spacings that estimate collapses and most gathers find too
  few photons; both renderers lose alike there, since snell follows the
  same estimate.
- A PSNR of `inf` means the picture is the reference's, bit for bit.

"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--snell", help="snell binary or build folder (default $SNELL, ./src/snell)")
    ap.add_argument("--povray", default=shutil.which("povray") or "povray")
    ap.add_argument("--size", help="WxH (default 320x240; --quick 160x120)")
    ap.add_argument("--runs", type=int, default=3, help="runs per setting (median)")
    ap.add_argument("--long", type=float, default=3.0,
                    help="a setting whose first run takes more CPU seconds runs once")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true",
                    help="first and last setting of each knob, one run, 160x120")
    ap.add_argument("--renderers", default="povray,snell", help="comma-separated subset")
    ap.add_argument("--knobs", help="comma-separated knob names: only these (the doc then "
                                    "holds only them)")
    ap.add_argument("--out", help="folder for accuracy.md, .png, .csv (default docs/; "
                                  "--quick: a temporary folder)")
    ap.add_argument("--redoc", action="store_true",
                    help="rewrite accuracy.md and .png from the --out folder's accuracy.csv and "
                         "accuracy-runs.json, rendering nothing")
    args = ap.parse_args()
    if args.redoc:
        redoc(args.out or os.path.join(TOP, "docs"))
        return
    args.renderers = [r for r in args.renderers.split(",") if r]
    args.knobs = [k for k in (args.knobs or "").split(",") if k]
    for k in args.knobs:
        if k not in [d["name"] for d in KNOBS]:
            sys.exit("--knobs: unknown knob '%s'" % k)
    for r in args.renderers:
        if r not in RENDERERS:
            sys.exit("--renderers: unknown renderer '%s'" % r)
    args.size = tuple(int(v) for v in (args.size or ("160x120" if args.quick else "320x240"))
                      .lower().split("x"))
    if args.quick:
        args.runs = 1
    if "snell" in args.renderers:
        args.snell = find_snell(args.snell)
    for tool in ["idiff", "oiiotool"] + (["povray"] if "povray" in args.renderers else []):
        if not shutil.which(tool if tool != "povray" else args.povray):
            sys.exit("%s not found on PATH" % tool)
    args.pov_version = "?"
    if "povray" in args.renderers:
        v = subprocess.run([args.povray, "--version"], capture_output=True, text=True)
        m = re.search(r"POV-Ray (\S+)", v.stdout + v.stderr)
        args.pov_version = m.group(1) if m else "?"
    args.load = os.getloadavg()[0]
    args.cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            names = [l.split(":", 1)[1].strip() for l in f if l.startswith("model name")]
        args.cpu = "%d x %s" % (len(names), names[0]) if names else platform.processor()
    except OSError:
        pass
    out = args.out or (tempfile.mkdtemp(prefix="accuracy-") if args.quick
                       else os.path.join(TOP, "docs"))
    os.makedirs(out, exist_ok=True)
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp:
        knobs, rows, refinfo = sweep(args, tmp)
        took = time.monotonic() - t0
        this = dict(knobs=[k["name"] for k in knobs], partial=bool(args.knobs),
                    size="%dx%d" % args.size, runs=args.runs, threads=args.threads,
                    long=args.long, date=time.strftime("%Y-%m-%d"), cpu=args.cpu,
                    pov_version=args.pov_version, load=round(args.load, 1),
                    wall_min=round(took / 60, 1), render_cpu_min=round(args.render_cpu / 60, 1),
                    refs=refinfo)
        knobs, rows, runs = merge(out, this, rows, bool(args.knobs))
        write_csv(rows, os.path.join(out, "accuracy.csv"))
        with open(os.path.join(out, "accuracy-runs.json"), "w") as f:
            json.dump(runs, f, indent=1)
            f.write("\n")
        plotted = plot(knobs, rows, os.path.join(out, "accuracy.png"), tmp)
        write_doc(knobs, rows, runs, os.path.join(out, "accuracy.md"), plotted)
    print("wrote %s/accuracy.md, accuracy.csv, accuracy-runs.json%s in %.1f min" %
          (out, " and accuracy.png" if plotted else "", took / 60))


def merge(out, this, rows, partial):
    """With --knobs, the knobs of this run replace theirs in the folder's
    accuracy.csv and accuracy-runs.json and the other knobs' figures stay;
    without, this run is all there is. Returns the knobs (in KNOBS' order),
    the rows and the runs the doc is written from."""
    csv_path = os.path.join(out, "accuracy.csv")
    runs_path = os.path.join(out, "accuracy-runs.json")
    runs = []
    if partial and os.path.exists(csv_path) and os.path.exists(runs_path):
        with open(csv_path, newline="") as f:
            old_rows = list(csv.DictReader(f))
        with open(runs_path) as f:
            old_runs = json.load(f)
        names = set(this["knobs"])
        rows = [r for r in old_rows if r["knob"] not in names] + rows
        for r in old_runs:
            r["knobs"] = [k for k in r["knobs"] if k not in names]
            scenes = {d["scene"] for d in KNOBS if d["name"] in r["knobs"]}
            r["refs"] = [e for e in r["refs"] if e["scene"] in scenes]
        runs = [r for r in old_runs if r["knobs"]]
        print("merged with %d earlier run(s) in %s" % (len(runs), out), flush=True)
    runs.append(this)
    return knobs_of(rows) + (runs,)


def knobs_of(rows):
    """The knobs of the rows, in KNOBS' order, with the renderers they have,
    and the rows in that order."""
    order = {d["name"]: i for i, d in enumerate(KNOBS)}
    rows = [r for r in rows if r["knob"] in order]
    rows.sort(key=lambda r: order[r["knob"]])
    knobs = []
    for d in KNOBS:
        have = {r["renderer"] for r in rows if r["knob"] == d["name"]}
        if have:
            k = dict(d)
            k["renderers"] = [r for r in d["renderers"] if r in have]
            knobs.append(k)
    return knobs, rows


def redoc(out):
    """--redoc: the doc and the plot again from the folder's accuracy.csv
    and accuracy-runs.json, rendering nothing."""
    with open(os.path.join(out, "accuracy.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "accuracy-runs.json")) as f:
        runs = json.load(f)
    knobs, rows = knobs_of(rows)
    with tempfile.TemporaryDirectory() as tmp:
        plotted = plot(knobs, rows, os.path.join(out, "accuracy.png"), tmp)
    write_doc(knobs, rows, runs, os.path.join(out, "accuracy.md"), plotted)
    print("wrote %s/accuracy.md%s from its measurements" % (out, " and accuracy.png" if plotted else ""))


if __name__ == "__main__":
    main()

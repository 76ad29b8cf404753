#!/usr/bin/env python3
"""What accuracy costs in time: sweep each quality knob, for snell and povray.

For every knob (antialiasing threshold, depth and method, max_trace_level,
adc_bailout, area-light samples, and snell's Fresnel approximation) and each
of its settings, render the knob's scene with both renderers in the same run,
take the median wall time of --runs runs, and measure the error against a
converged reference rendered by the same renderer at extreme settings (RMSE
and PSNR on linear float EXR images, computed by idiff). Writes
bench/accuracy/results.csv, docs/accuracy.png (gnuplot) and docs/accuracy.md.

Usage: bench/accuracy/run.py [--size 480x360] [--runs 3] [--threads 2] [--quick]
Run from the top of a built tree (src/snell must exist).
"""
import argparse
import csv
import math
import os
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

AA = ["-J"]
# knob, scene, [(label, switches)], reference switches, renderers
KNOBS = [
    ("aa_threshold", "checker.pov",
     [("off", ["-A"])] + [("+A%s" % t, ["+A%s" % t, "+R3"] + AA)
                          for t in ("0.9", "0.6", "0.3", "0.15", "0.05")],
     ["+A0.0", "+R6"] + AA, ("povray", "snell")),
    ("aa_depth", "checker.pov",
     [("+R%d" % r, ["+A0.1", "+R%d" % r] + AA) for r in (1, 2, 3, 4, 5)],
     ["+A0.0", "+R6"] + AA, ("povray", "snell")),
    ("aa_method2", "highlights.pov",
     [("off", ["-A"])] + [("+AM2 +A%s" % t, ["+AM2", "+A%s" % t, "+R3"] + AA)
                          for t in ("0.9", "0.5", "0.3", "0.1", "0.03")],
     ["+A0.0", "+R6"] + AA, ("povray", "snell")),
    ("max_trace_level", "glass.pov",
     [("%d" % m, ["Declare=MTL=%d" % m, "-A"]) for m in (1, 2, 3, 4, 6, 8, 12)],
     ["Declare=MTL=40", "Declare=BAIL=0", "-A"], ("povray", "snell")),
    ("adc_bailout", "glass.pov",
     [("%g" % b, ["Declare=MTL=40", "Declare=BAIL=%g" % b, "-A"])
      for b in (0.3, 0.1, 0.03, 0.01, 1 / 255.0, 0.001)],
     ["Declare=MTL=40", "Declare=BAIL=0", "-A"], ("povray", "snell")),
    ("area_light_samples", "softshadow.pov",
     [("%dx%d" % (n, n), ["Declare=AL=%d" % n, "-A"]) for n in (2, 3, 4, 6, 9, 13, 17)],
     ["Declare=AL=33", "-A"], ("povray", "snell")),
    ("fresnel", "glass.pov",
     [("exact", ["--fresnel=exact", "-A"]), ("schlick", ["--fresnel=schlick", "-A"])],
     ["Declare=MTL=40", "Declare=BAIL=0", "-A"], ("snell",)),
]


def renderer_cmd(renderer, scene, out, size, threads, switches):
    w, h = size
    if renderer == "povray":
        exe = [shutil.which("povray") or "povray"]
        switches = [s for s in switches if not s.startswith("--")]
    else:
        exe = [os.path.join(TOP, "src", "snell")]
    return exe + ["+I" + scene, "+O" + out, "+FE", "+W%d" % w, "+H%d" % h, "-D",
                  "+WT%d" % threads, "-GA"] + switches


def render(renderer, scene, out, size, threads, switches, runs):
    times = []
    for _ in range(runs):
        t0 = time.monotonic()
        r = subprocess.run(renderer_cmd(renderer, scene, out, size, threads, switches),
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        times.append(time.monotonic() - t0)
        if r.returncode != 0:
            raise RuntimeError("%s failed on %s %s:\n%s" % (renderer, scene, switches, r.stderr[-2000:]))
    return statistics.median(times)


def error(img, ref):
    r = subprocess.run(["idiff", img, ref], capture_output=True, text=True)
    rms = re.search(r"RMS error = ([0-9.eE+-]+|inf|nan)", r.stdout)
    psnr = re.search(r"Peak SNR = ([0-9.eE+-]+|inf|nan)", r.stdout)
    rmse = float(rms.group(1)) if rms else 0.0
    db = float(psnr.group(1)) if psnr else float("inf")
    if rmse == 0.0:
        db = float("inf")
    return rmse, db


def sweep(args, tmp):
    rows = []
    knobs = KNOBS
    for knob, scene_name, settings, ref_switches, renderers in knobs:
        scene = os.path.join(SCENES, scene_name)
        if args.quick:
            settings = settings[:2]
        for renderer in [r for r in renderers if r in args.renderers]:
            ref = os.path.join(tmp, "%s-%s-ref.exr" % (knob, renderer))
            render(renderer, scene, ref, args.size, args.threads, ref_switches, 1)
            for label, switches in settings:
                out = os.path.join(tmp, "%s-%s-%s.exr" % (knob, renderer, re.sub(r"\W", "_", label)))
                t = render(renderer, scene, out, args.size, args.threads, switches, args.runs)
                rmse, db = error(out, ref)
                rows.append({"knob": knob, "scene": scene_name, "setting": label,
                             "renderer": renderer, "median_s": round(t, 4),
                             "rmse": "%.6g" % rmse, "psnr_db": "%.2f" % db})
                print("%-18s %-7s %-14s %8.3fs  RMSE %.5f  PSNR %6.2f dB" %
                      (knob, renderer, label, t, rmse, db), flush=True)
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def plot(rows, png, tmp):
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no plot", file=sys.stderr)
        return False
    series = {}
    for r in rows:
        db = float(r["psnr_db"])
        series.setdefault((r["knob"], r["renderer"]), []).append(
            (r["median_s"], 80.0 if math.isinf(db) else db))
    datafiles = []
    for i, ((knob, renderer), pts) in enumerate(sorted(series.items())):
        fn = os.path.join(tmp, "series%d.dat" % i)
        with open(fn, "w") as f:
            for t, db in sorted(pts):
                f.write("%g %g\n" % (t, db))
        style = "lines lw 2" if renderer == "snell" else "lines dt 2 lw 2"
        datafiles.append("'%s' using 1:2 with %s title '%s (%s)'" % (fn, style.replace("lines", "linespoints"),
                                                                       knob.replace("_", " "), renderer))
    script = """set terminal pngcairo size 1000,650 font ',10'
set output '%s'
set logscale x
set xlabel 'median wall time per render (s, log scale)'
set ylabel 'PSNR against the converged reference (dB; 80 = identical)'
set key outside right
set grid
plot %s
""" % (png, ", \\\n  ".join(datafiles))
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return True


def advice(rows):
    """One line per knob and renderer: what each step costs and buys."""
    lines = []
    groups = {}
    for r in rows:
        groups.setdefault((r["knob"], r["renderer"]), []).append(r)
    for (knob, renderer), rs in groups.items():
        if len(rs) < 2:
            continue
        base = rs[0]
        best = max(float(r["psnr_db"]) for r in rs)
        good = next(r for r in rs if float(r["psnr_db"]) >= min(best, 40.0) - 1e-9 or float(r["psnr_db"]) == best)
        steps = []
        for prev, cur in zip(rs, rs[1:]):
            cost = cur["median_s"] / prev["median_s"] if prev["median_s"] > 0 else float("nan")
            gain = float(cur["psnr_db"]) - float(prev["psnr_db"])
            steps.append("%s -> %s costs %.2fx and buys %s dB" %
                         (prev["setting"], cur["setting"], cost,
                          "%.1f" % gain if not math.isinf(gain) else "all remaining"))
        lines.append("- **%s, %s** (%s): the cheapest setting within reach of 40 dB (or the best) is "
                     "`%s` at %.2fx the time of `%s`. %s." %
                     (knob.replace("_", " "), renderer, base["scene"], good["setting"],
                      good["median_s"] / base["median_s"] if base["median_s"] else float("nan"),
                      base["setting"], "; ".join(steps)))
    return lines


def write_doc(rows, path, args, plotted):
    with open(path, "w") as f:
        f.write("# What accuracy costs in time\n\n")
        f.write("Generated by `bench/accuracy/run.py --size %dx%d --runs %d --threads %d` on %s "
                "(this file is overwritten by each run; machines are noisy, so compare ratios, not "
                "seconds).\n\n" % (args.size[0], args.size[1], args.runs, args.threads,
                                   time.strftime("%Y-%m-%d")))
        f.write("Each knob is swept on a scene chosen to stress it (`bench/accuracy/scenes/`). The "
                "error of each setting is measured against a converged reference rendered by the "
                "*same* renderer at extreme settings (antialiasing `+A0.0 +R6`, `max_trace_level 40` "
                "with `adc_bailout 0`, 33x33 area-light samples), as RMSE and PSNR of linear float EXR "
                "images. Times are median wall-clock times of whole runs, start-up included, with "
                "both renderers on the same machine in the same run.\n\n")
        if plotted:
            f.write("![error against time](accuracy.png)\n\n")
        f.write("## Advice, in numbers\n\n")
        f.write("\n".join(advice(rows)) + "\n\n")
        f.write("## All figures\n\n| knob | scene | setting | renderer | median s | RMSE | PSNR dB |\n"
                "|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| %s | %s | %s | %s | %.3f | %s | %s |\n" %
                    (r["knob"], r["scene"], r["setting"], r["renderer"], r["median_s"],
                     r["rmse"], r["psnr_db"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", default="480x360")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="two settings per knob, one run")
    ap.add_argument("--renderers", default="povray,snell", help="comma-separated subset")
    ap.add_argument("--out", default=os.path.join(TOP, "docs"))
    args = ap.parse_args()
    args.renderers = args.renderers.split(",")
    args.size = tuple(int(v) for v in args.size.lower().split("x"))
    if args.quick:
        args.runs = 1
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        rows = sweep(args, tmp)
        write_csv(rows, os.path.join(HERE, "results.csv"))
        plotted = plot(rows, os.path.join(args.out, "accuracy.png"), tmp)
        write_doc(rows, os.path.join(args.out, "accuracy.md"), args, plotted)
    print("wrote bench/accuracy/results.csv, %s/accuracy.md%s" %
          (args.out, " and accuracy.png" if plotted else ""))


if __name__ == "__main__":
    main()

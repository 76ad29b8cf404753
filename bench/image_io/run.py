#!/usr/bin/env python3
"""What writing a picture costs: start-up and peak memory, snell and povray.

PNG goes through libpng (src/io/image_png.c), so a render that writes one
should cost about what the same render without an output file (-F) costs.
This measures it (issue 15's goals):

  1. bench/scenes/empty.pov at 1x1 to a PNG, and again with -F: median
     wall time over --runs runs each (the two alternate, so machine load
     touches both alike); goal: the PNG render within 2x the -F one.
  2. peak memory (/usr/bin/time's maximum resident set) of that PNG render;
     goal: under 20 MB.
  3. examples/mirror.pov at 640x480 to a PNG, peak memory; goal: under
     40 MB.

Each is also measured for povray (+WT1 -D, its own defaults otherwise; it
reads /etc/povray/3.7/povray.ini as it always does). Prints a markdown
table and exits 1 when a goal of snell's is missed. A benchmark, not a
test: run it on a quiet machine.

Usage (from a build folder, or name the binary):

    bench/image_io/run.py [--snell PATH] [--runs 21]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
EMPTY = os.path.join(TOP, "bench", "scenes", "empty.pov")
MIRROR = os.path.join(TOP, "examples", "mirror.pov")


def find_snell(given):
    for p in [given, os.path.join(os.getcwd(), "src", "snell"), os.path.join(TOP, "src", "snell")]:
        if p and os.access(p, os.X_OK):
            return os.path.abspath(p)
    sys.exit("no snell binary: pass --snell PATH")


def wall(cmd, cwd):
    t = time.perf_counter()
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd))
    return dt


def peak_mb(cmd, cwd):
    """Maximum resident set in MB (the median of three runs)."""
    out = []
    for _ in range(3):
        r = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, cwd=cwd,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
        out.append(int(r.stderr.strip().splitlines()[-1]) / 1024.0)
    return statistics.median(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--snell")
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--runs", type=int, default=21)
    a = ap.parse_args()
    snell = find_snell(a.snell)
    tmp = tempfile.mkdtemp(prefix="snell-imgbench-")
    renderers = {
        "snell": lambda scene, w, h, extra: [snell, "+I" + scene, "+W%d" % w, "+H%d" % h, "-D"] + extra,
        "povray": lambda scene, w, h, extra: [a.povray, "+I" + scene, "+W%d" % w, "+H%d" % h, "-D",
                                              "+WT1"] + extra,
    }
    rows = {}
    for name, cmd in renderers.items():
        png, nofile = [], []
        for _ in range(a.runs):
            png.append(wall(cmd(EMPTY, 1, 1, ["+Oout.png"]), tmp))
            nofile.append(wall(cmd(EMPTY, 1, 1, ["-F"]), tmp))
        rows[name] = {
            "png": statistics.median(png) * 1000,
            "nofile": statistics.median(nofile) * 1000,
            "peak_empty": peak_mb(cmd(EMPTY, 1, 1, ["+Oout.png"]), tmp),
            "peak_mirror": peak_mb(cmd(MIRROR, 640, 480, ["+Omirror.png"]), tmp),
        }
    s = rows["snell"]
    ratio = s["png"] / s["nofile"]
    goals = [
        ("1x1 PNG within 2x the -F render's wall time", ratio <= 2.0, "%.2fx" % ratio),
        ("1x1 PNG peak memory under 20 MB", s["peak_empty"] < 20, "%.1f MB" % s["peak_empty"]),
        ("mirror.pov 640x480 PNG peak under 40 MB", s["peak_mirror"] < 40, "%.1f MB" % s["peak_mirror"]),
    ]
    print("| | snell | povray |")
    print("|---|---|---|")
    print("| empty scene, 1x1, to PNG: wall (median of %d) | %.1f ms | %.1f ms |"
          % (a.runs, s["png"], rows["povray"]["png"]))
    print("| the same with -F (no file) | %.1f ms | %.1f ms |" % (s["nofile"], rows["povray"]["nofile"]))
    print("| ratio PNG / -F | %.2f | %.2f |" % (ratio, rows["povray"]["png"] / rows["povray"]["nofile"]))
    print("| empty scene, 1x1, to PNG: peak memory | %.1f MB | %.1f MB |"
          % (s["peak_empty"], rows["povray"]["peak_empty"]))
    print("| examples/mirror.pov, 640x480, to PNG: peak memory | %.1f MB | %.1f MB |"
          % (s["peak_mirror"], rows["povray"]["peak_mirror"]))
    print()
    missed = 0
    for text, ok, fig in goals:
        print("- %s: %s (%s)" % (text, "met" if ok else "NOT met", fig))
        missed += not ok
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Hard cases stay numerically stable: the assertions of issue 6.

  check.py invariance   ref.pov moved by 1e4, 1e6, 1e7 and scaled by 1e-6,
                        1e-4, 1e5 (camera and lights included) stays within
                        40 dB PSNR of the untouched render
  check.py text         the same for text.pov (thick, mirror and glass text)
  check.py hfield       the same for hfield.pov (height fields)
  check.py sweep        the same for sweep.pov (sphere sweeps of the three
                        kinds, mirror and glass)
  check.py finite       no pixel is NaN or Inf in a float EXR render of any
                        hard case (every tests/stability/*.pov)
  check.py vanish       a sphere of ior 1, full transmit and no finish terms
                        leaves the image identical to the scene without it
  check.py mirrors      facing mirrors end at max_trace_level with the value
                        POV-Ray's rules predict: a*(1 + r + ... + r^(m-1))
  check.py poly_blob    the same for poly_blob.pov (the polynomial shapes and
                        a glass blob)
  check.py patch_fractal  the same for patch_fractal.pov (mesh2, bicubic
                        patches, julia fractals)
  check.py analytic     tiny_and_huge.pov, beyond POV-Ray's tolerances, matches
                        POV-Ray's picture of the same view at 1e5 times the size
  check.py doc FILE     run everything for snell and povray and write the
                        table of docs/stability.md

Renders use src/snell (or $SNELL) and, for `doc`, povray; images go to a
temporary folder. Exit status 0 when every assertion holds.
"""
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
SNELL = os.environ.get("SNELL") or os.path.join(os.environ.get("BUILDDIR", TOP), "src", "snell")
SIZE = ["+W160", "+H120"]

# (name, declares) applied to ref.pov; S scales, TX/TY/TZ translate
PLACEMENTS = [
    ("translated 1e4", ["Declare=TX=1e4", "Declare=TY=1e4", "Declare=TZ=1e4"]),
    ("translated 1e6", ["Declare=TX=1e6", "Declare=TY=-1e6", "Declare=TZ=1e6"]),
    ("translated 1e7", ["Declare=TX=1e7", "Declare=TY=1e7", "Declare=TZ=-1e7"]),
    ("scaled 1e-6", ["Declare=S=1e-6"]),
    ("scaled 1e-4", ["Declare=S=1e-4"]),
    ("scaled 1e5", ["Declare=S=1e5"]),
]
BAR_DB = 40.0


def render(renderer, scene, out, extra=()):
    exe = SNELL if renderer == "snell" else (shutil.which("povray") or "povray")
    cmd = [exe, "+I" + scene, "+O" + out, "+FE", "-D", "-A", "+WT1", "-GA",
           "+L" + HERE] + SIZE + list(extra)
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                       timeout=600)
    return r.returncode == 0 and os.path.exists(out), r.stderr


def psnr(a, b):
    r = subprocess.run(["idiff", a, b], capture_output=True, text=True)
    m = re.search(r"Peak SNR = ([0-9.eE+-]+|inf|nan)", r.stdout)
    rms = re.search(r"RMS error = ([0-9.eE+-]+)", r.stdout)
    if rms and float(rms.group(1)) == 0.0:
        return float("inf")
    return float(m.group(1)) if m else float("inf")


def max_error(a, b):
    r = subprocess.run(["idiff", a, b], capture_output=True, text=True)
    m = re.search(r"Max error\s*=\s*([0-9.eE+-]+)", r.stdout)
    return float(m.group(1)) if m else 0.0


def nonfinite(img):
    r = subprocess.run(["oiiotool", img, "--printstats"], capture_output=True, text=True)
    n = 0
    for key in ("NanCount", "InfCount"):
        m = re.search(key + r":\s*([0-9 ]+)", r.stdout)
        if not m:
            return None
        n += sum(int(v) for v in m.group(1).split())
    return n


def pixel(img, x, y):
    r = subprocess.run(["oiiotool", img, "--cut", "1x1+%d+%d" % (x, y), "--printstats"],
                       capture_output=True, text=True)
    m = re.search(r"Stats Avg:\s*([0-9.eE+-]+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)", r.stdout)
    return tuple(float(v) for v in m.groups()) if m else None


def invariance(renderer, tmp, rows, scene_name="ref.pov", check="invariance"):
    scene = os.path.join(HERE, scene_name)
    stem = os.path.splitext(scene_name)[0]
    base = os.path.join(tmp, "%s-%s.exr" % (renderer, stem))
    ok, err = render(renderer, scene, base)
    if not ok:
        rows.append((check, renderer, "untouched", "render failed: " + err.strip()[-200:], False))
        return False
    good = True
    for name, decl in PLACEMENTS:
        out = os.path.join(tmp, "%s-%s-%s.exr" % (renderer, stem, name.replace(" ", "_")))
        ok, err = render(renderer, scene, out, decl)
        if not ok:
            rows.append((check, renderer, name, "refused: " + err.strip().splitlines()[-1][:120]
                         if err.strip() else "refused", False))
            good = False
            continue
        db = psnr(out, base)
        passed = db >= BAR_DB
        good &= passed
        rows.append((check, renderer, name, "%.1f dB" % db if not math.isinf(db) else "identical",
                     passed))
    return good


def poly_blob(renderer, tmp, rows):
    """poly_blob.pov (quartic, sextic, cubic, glass blob) under the same
    placements as ref.pov stays within 40 dB of its untouched render."""
    return invariance(renderer, tmp, rows, "poly_blob.pov", "poly_blob")


def patch_fractal(renderer, tmp, rows):
    """patch_fractal.pov (mesh2, bicubic_patch, julia_fractal) under the same placements."""
    return invariance(renderer, tmp, rows, "patch_fractal.pov", "patch_fractal")


def text(renderer, tmp, rows):
    """text.pov (thick, mirror and glass text) under the same placements."""
    return invariance(renderer, tmp, rows, "text.pov", "text")


def sweep(renderer, tmp, rows):
    """sweep.pov (linear, Catmull-Rom and B-spline sphere sweeps, mirror and
    glass) under the same placements."""
    return invariance(renderer, tmp, rows, "sweep.pov", "sweep")


def hfield(renderer, tmp, rows):
    """hfield.pov (smooth, faceted, glass, mirror and cut height fields)
    under the same placements."""
    return invariance(renderer, tmp, rows, "hfield.pov", "hfield")


def finite(renderer, tmp, rows):
    good = True
    for scene in sorted(glob.glob(os.path.join(HERE, "*.pov"))):
        name = os.path.basename(scene)
        out = os.path.join(tmp, "%s-fin-%s.exr" % (renderer, name))
        ok, err = render(renderer, scene, out)
        if not ok:
            rows.append(("finite", renderer, name, "render failed", False))
            good = False
            continue
        n = nonfinite(out)
        passed = n == 0
        good &= passed
        rows.append(("finite", renderer, name, "%s NaN/Inf pixels" % n, passed))
    return good


def vanish(renderer, tmp, rows):
    a = os.path.join(tmp, renderer + "-vanish-with.exr")
    b = os.path.join(tmp, renderer + "-vanish-without.exr")
    scene = os.path.join(HERE, "vanish.pov")
    ok1, _ = render(renderer, scene, a, ["Declare=WITH=1"])
    ok2, _ = render(renderer, scene, b, ["Declare=WITH=0"])
    if not (ok1 and ok2):
        rows.append(("vanish", renderer, "vanish.pov", "render failed", False))
        return False
    e = max_error(a, b)
    passed = e == 0.0
    rows.append(("vanish", renderer, "ior 1, transmit 1 sphere", "max difference %g" % e, passed))
    return passed


def mirrors(renderer, tmp, rows):
    """Camera inside a mirror sphere: ambient a = 0.1, reflection r = 0.5.
    Each level adds a*r^k until max_trace_level m, so the pixel is
    a*(1 - r^m)/(1 - r) (pov-semantics §5.1; adc_bailout cuts at r^k < 1/255)."""
    scene = os.path.join(HERE, "mirrors.pov")
    good = True
    for m in (1, 2, 5, 7):
        out = os.path.join(tmp, "%s-mirror-%d.exr" % (renderer, m))
        ok, _ = render(renderer, scene, out, ["Declare=MTL=%d" % m])
        if not ok:
            rows.append(("mirrors", renderer, "max_trace_level %d" % m, "render failed", False))
            good = False
            continue
        want = 0.1 * (1 - 0.5 ** m) / (1 - 0.5)
        got = pixel(out, 80, 60)
        passed = got is not None and all(abs(c - want) < 1e-3 for c in got)
        good &= passed
        rows.append(("mirrors", renderer, "max_trace_level %d" % m,
                     "pixel %s, predicted %.5f" % ("%.5f" % got[0] if got else "?", want), passed))
    return good


def off_fraction(a, b, tol=0.02):
    r = subprocess.run(["idiff", "-fail", str(tol), "-failpercent", "100", a, b],
                       capture_output=True, text=True)
    m = re.search(r"([0-9]+) pixels \(([0-9.]+)%\) over " + re.escape(str(tol)), r.stdout)
    return float(m.group(2)) / 100 if m else 0.0


def analytic(renderer, tmp, rows):
    """tiny_and_huge.pov (a 1e-5 ball on a 1e5 ground, seen from 4e-5) is
    beyond POV-Ray's tolerances, so its expected picture is POV-Ray's render
    of tiny_and_huge_ref.pov: the same view at 1e5 times the size, with the
    ground as a plane. The reference differs in geometry only where the
    ground's curvature shows (the horizon, the terminator of the ball's
    shadow: about 0.2% of the pixels), hence 35 dB with the oracle's pixel
    bar rather than 40 dB."""
    ref = os.path.join(tmp, "tiny-ref.exr")
    out = os.path.join(tmp, renderer + "-tiny.exr")
    ok1, _ = render("povray", os.path.join(HERE, "tiny_and_huge_ref.pov"), ref)
    ok2, _ = render(renderer, os.path.join(HERE, "tiny_and_huge.pov"), out)
    if not (ok1 and ok2):
        rows.append(("analytic", renderer, "tiny_and_huge", "render failed", False))
        return False
    db, off = psnr(out, ref), off_fraction(out, ref)
    passed = db >= 35.0 and off <= 0.005
    rows.append(("analytic", renderer, "tiny_and_huge vs 1e5x reference",
                 "%.1f dB, %.2f%% of pixels off" % (db, 100 * off), passed))
    return passed


CHECKS = {"invariance": invariance, "poly_blob": poly_blob, "patch_fractal": patch_fractal,
          "text": text, "analytic": analytic, "finite": finite, "vanish": vanish, "mirrors": mirrors,
          "hfield": hfield, "sweep": sweep}


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in list(CHECKS) + ["doc"]:
        print(__doc__)
        return 2
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        if sys.argv[1] != "doc":
            good = CHECKS[sys.argv[1]]("snell", tmp, rows)
            for check, renderer, case, figure, passed in rows:
                print("%-4s %-10s %-30s %s" % ("ok" if passed else "FAIL", check, case, figure))
            return 0 if good else 1
        for name, fn in CHECKS.items():
            for renderer in ("snell", "povray"):
                fn(renderer, tmp, rows)
    marker = "<!-- figures"
    with open(sys.argv[2]) as f:
        prose = f.read()
    if marker in prose:
        prose = prose[:prose.index(marker)]
        prose += marker + ": everything below is written by tests/stability/check.py doc -->\n"
    with open(sys.argv[2], "w") as f:
        f.write(prose)
        f.write("\n## Figures\n\nGenerated by `tests/stability/check.py doc` on %s (160x120, no "
                "antialiasing, float EXR). \"ok\" means the assertion of the test suite holds.\n\n"
                "| check | case | snell | povray |\n|---|---|---|---|\n" % time.strftime("%Y-%m-%d"))
        by = {}
        for check, renderer, case, figure, passed in rows:
            by.setdefault((check, case), {})[renderer] = "%s (%s)" % (figure, "ok" if passed else "fails")
        for (check, case), v in by.items():
            f.write("| %s | %s | %s | %s |\n" % (check, case, v.get("snell", "-"), v.get("povray", "-")))
    return 0


if __name__ == "__main__":
    sys.exit(main())

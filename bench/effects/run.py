#!/usr/bin/env python3
"""snell pays only for the effects a scene uses: measure it.

Renders bench/effects/effects.pov once plain (the base) and then with one
effect switched on at a time, and with "dead" variants in which the
effect's coefficient is written but zero, with snell and with povray. Every
row names the row it adds to (its reference): a dead row must cast exactly
the rays of its reference, draw the same picture and cost the same time.

For each row: the median CPU time over --runs runs less the renderer's
start-up (the runs go round all rows in turn, so a change of machine load
touches every row alike), snell's ray counts and live effects (--stats),
POV-Ray's own counts from its statistics, and whether a dead row drew its
reference's picture. Writes docs/effects.md; every figure in it comes from
this run. Exits 1 when a dead row's rays or picture differ from its
reference's.

Usage (from anywhere; the snell binary defaults to ./src/snell, as in a
build folder, then to the source tree's src/snell):

    bench/effects/run.py [--snell PATH] [--size 640x480] [--runs 5] [--pov-runs 3]
                         [--threads 2] [--out docs/effects.md]
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(HERE, "effects.pov")

# (key, label, declares, extra switches, kind, reference key)
# kind: "base", "on" (an effect switched on) or "dead" (present but zero)
CASES = [
    ("base", "base: shadowless light, matte", {}, [], "base", None),
    ("shadows", "shadows (point light)", {"Shadows": 1}, [], "on", "base"),
    ("shadows0", "point light, every object no_shadow", {"Shadows": 1, "NoShadow": 1}, [],
     "dead", "base"),
    ("area", "area light 4x4", {"Shadows": 1, "Area": 4}, [], "on", "shadows"),
    ("area0", "area light 1x1", {"Shadows": 1, "Area": 1}, [], "dead", "shadows"),
    ("refl", "reflection 0.4", {"Reflection": 0.4}, [], "on", "base"),
    ("refl0", "reflection 0", {"Reflection": 0}, [], "dead", "base"),
    ("fresnel", "reflection { 0, 1 fresnel }, ior 1.5", {"Fresnel": 1, "Ior": 1.5}, [], "on",
     "base"),
    ("fresnel0", "reflection { 0, 0 fresnel }, ior 1.5", {"Fresnel": 0, "Ior": 1.5}, [], "dead",
     "base"),
    ("refr", "refraction: filter 0.8, ior 1.5", {"Filter": 0.8, "Ior": 1.5}, [], "on", "base"),
    ("refr0", "filter 0, ior 1.5", {"Filter": 0, "Ior": 1.5}, [], "dead", "base"),
    ("trans", "transmission: transmit 0.6", {"Transmit": 0.6}, [], "on", "base"),
    ("trans0", "transmit 0", {"Transmit": 0}, [], "dead", "base"),
    ("fade", "interior fade: fade_distance 1", {"Filter": 0.8, "Ior": 1.5, "Fade": 1}, [], "on",
     "refr"),
    ("fade0", "fade_distance 0", {"Filter": 0.8, "Ior": 1.5, "Fade": 0}, [], "dead", "refr"),
    ("phong", "phong 0.8", {"Shadows": 1, "Phong": 0.8}, [], "on", "shadows"),
    ("phong0", "phong 0", {"Shadows": 1, "Phong": 0}, [], "dead", "shadows"),
    ("spec", "specular 0.6", {"Shadows": 1, "Specular": 0.6}, [], "on", "shadows"),
    ("spec0", "specular 0", {"Shadows": 1, "Specular": 0}, [], "dead", "shadows"),
    ("metal", "metallic 1 (with phong 0.8)", {"Shadows": 1, "Phong": 0.8, "Metallic": 1}, [], "on",
     "phong"),
    ("metal0", "metallic 0 (with phong 0.8)", {"Shadows": 1, "Phong": 0.8, "Metallic": 0}, [],
     "dead", "phong"),
    ("brill", "brilliance 3", {"Brilliance": 3}, [], "on", "base"),
    ("brill0", "brilliance 1", {"Brilliance": 1}, [], "dead", "base"),
    ("emis", "emission 0.4", {"Emission": 0.4}, [], "on", "base"),
    ("emis0", "emission 0", {"Emission": 0}, [], "dead", "base"),
    ("aa", "antialiasing +A0.3", {}, ["+A0.3", "-J"], "on", "base"),
]
COUNTS = ("camera_rays", "shadow_rays", "reflected_rays", "refracted_rays", "transmitted_rays")
SHORT = {"camera_rays": "camera", "shadow_rays": "shadow", "reflected_rays": "reflected",
         "refracted_rays": "refracted", "transmitted_rays": "transmitted"}
# POV-Ray's statistics lines for the same counts (absent lines mean 0)
POV_LINES = {"rays": r"^Rays:\s+(\d+)", "shadow_rays": r"^Shadow Ray Tests:\s+(\d+)",
             "reflected_rays": r"^Reflected Rays:\s+(\d+)",
             "refracted_rays": r"^Refracted Rays:\s+(\d+)",
             "transmitted_rays": r"^Transmitted Rays:\s+(\d+)"}
# A row's cost against another is the median, over the rounds, of the ratio
# of their render CPU in the same round (paired, so that load which changes
# from round to round cancels). A dead row's time is "within noise" when that
# median ratio is within 1 +- the interquartile range of the ratios, and at
# least 1 +- NOISE_FLOOR.
NOISE_FLOOR = 0.05


def sh(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def load():
    try:
        return "%.2f" % os.getloadavg()[0]
    except OSError:
        return "?"


def timed(cmd):
    """Run cmd; its wall time, its CPU time (user + system, all threads) and
    its output."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read().decode(errors="replace")
    p.stdout.close()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise RuntimeError("failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), out[-2000:]))
    return wall, ru.ru_utime + ru.ru_stime, out


def pov_stats(text):
    out = {}
    for key, pat in POV_LINES.items():
        m = re.search(pat, text, re.M)
        out[key] = int(m.group(1)) if m else 0
    m = re.search(r"Trace Time:.*\(([0-9.]+) seconds\)", text)
    if not m:
        raise RuntimeError("no Trace Time in POV-Ray's output")
    out["trace_s"] = float(m.group(1))
    return out


def ppm_pixels(path):
    """(width, height, maxval, pixel bytes) of a binary PPM, comments skipped
    (POV-Ray writes its render time into one)."""
    with open(path, "rb") as f:
        data = f.read()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            i = data.index(b"\n", i) + 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    if fields[0] != b"P6":
        raise RuntimeError("%s: not a binary PPM" % path)
    return tuple(fields[1:]) + (data[i + 1:],)


def same_picture(a, b):
    return ppm_pixels(a) == ppm_pixels(b)


def paired(num, den, zero):
    """Per-round ratios of two rows' CPU times, less `zero` (the start-up)."""
    return [max(n - zero, 1e-9) / max(d - zero, 1e-9) for n, d in zip(num, den)]


def iqr(v):
    if len(v) < 2:
        return 0.0
    q = statistics.quantiles(v, n=4, method="inclusive")
    return q[2] - q[0]


def run_order():
    """CASES with each dead row run right after its reference."""
    order = []
    for c in CASES:
        if c[4] != "dead":
            order.append(c)
            order += [d for d in CASES if d[4] == "dead" and d[5] == c[0]]
    assert len(order) == len(CASES)
    return order


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--snell", default=os.environ.get("SNELL"))
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--runs", type=int, default=5, help="snell runs per row")
    ap.add_argument("--pov-runs", type=int, default=3, help="POV-Ray runs per row")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(TOP, "docs", "effects.md"))
    a = ap.parse_args()
    snell = a.snell
    if not snell:
        snell = next((p for p in ("src/snell", os.path.join(TOP, "src", "snell"))
                      if os.access(p, os.X_OK)), None)
    if not snell:
        sys.exit("no snell binary: build one and pass --snell PATH")
    shown = a.snell or os.path.relpath(snell)
    snell = os.path.abspath(snell)
    w, h = (int(v) for v in a.size.lower().split("x"))
    keys = [c[0] for c in CASES]
    assert len(set(keys)) == len(keys)
    for c in CASES:
        assert c[5] is None or keys.index(c[5]) < keys.index(c[0]), c[0]
    rounds = max(a.runs, a.pov_runs)

    started = time.monotonic()
    load0 = load()
    res = {c[0]: {"s_cpu": [], "s_trace": [], "p_cpu": [], "p_trace": []} for c in CASES}
    startup = {"s": [], "p": []}
    with tempfile.TemporaryDirectory() as tmp:
        for rnd in range(rounds):
            do_s, do_p = rnd < a.runs, rnd < a.pov_runs
            # start-up: the base scene at 1x1, so that only the per-pixel work is left
            tiny = ["+I" + SCENE, "+W1", "+H1", "-D", "+WT%d" % a.threads, "-A", "-F"]
            if do_s:
                startup["s"].append(timed([snell] + tiny)[1])
            if do_p:
                startup["p"].append(timed(["povray"] + tiny)[1])
            # snell goes through every row, then POV-Ray: a dead row and its
            # reference are then close in time for each renderer
            for who, on in (("s", do_s), ("p", do_p)):
                if not on:
                    continue
                for key, label, dec, extra, kind, ref in run_order():
                    common = ["+I" + SCENE, "+W%d" % w, "+H%d" % h, "-D", "+WT%d" % a.threads,
                              "+FP"] + ["Declare=%s=%g" % kv for kv in dec.items()] + \
                             (extra or ["-A"])
                    r = res[key]
                    img = os.path.join(tmp, "%s-%s.ppm" % (who, key))
                    # timed without an output file (-F): snell would load
                    # its image library, OpenImageIO, beside the render
                    # threads, and its interference is larger than many
                    # of the differences measured here; the pictures come
                    # from one more, untimed render of each row
                    exe = [snell] if who == "s" else ["povray"]
                    if rnd == 0:
                        timed(exe + common + ["+O" + img])
                    if who == "s":
                        stats = os.path.join(tmp, "s-%s.json" % key)
                        _, cpu, _ = timed(exe + common + ["-F", "--stats=" + stats])
                        with open(stats) as f:
                            st = json.load(f)
                        if "stats" in r and any(r["stats"][k] != st[k] for k in COUNTS):
                            raise RuntimeError("%s: snell's counts changed between runs" % key)
                        r["s_trace"].append(st["trace_s"])
                        r["stats"] = st
                    else:
                        _, cpu, text = timed(exe + common + ["-F"])
                        ps = pov_stats(text)
                        r["p_trace"].append(ps["trace_s"])
                        r["pov"] = ps
                    r[who + "_cpu"].append(cpu)
                    if rnd == 0 and ref:
                        r[who + "_same_image"] = same_picture(
                            img, os.path.join(tmp, "%s-%s.ppm" % (who, ref)))
            print("round %d of %d done, %.0f s, load %s" % (rnd + 1, rounds,
                                                          time.monotonic() - started, load()),
                  flush=True)
    elapsed = time.monotonic() - started
    load1 = load()

    zero = {"s": statistics.median(startup["s"]), "p": statistics.median(startup["p"])}
    label_of = {c[0]: c[1] for c in CASES}

    def cpu(key, who):
        """Median render CPU: the process's CPU time less the renderer's start-up."""
        return max(statistics.median(res[key][who + "_cpu"]) - zero[who], 0.0)

    def trace(key, who):
        return statistics.median(res[key][who + "_trace"])

    def ratios(key, ref, who):
        return paired(res[key][who + "_cpu"], res[ref][who + "_cpu"], zero[who])

    def x(key, ref, who):
        return statistics.median(ratios(key, ref, who))

    def xs(key, ref, who):
        return "%.2f" % x(key, ref, who) if ref else "-"

    def xn(key, ref, who):
        """x ref with its noise (see NOISE_FLOOR)."""
        if not ref:
            return "-"
        return "%.2f ±%.0f%%" % (x(key, ref, who),
                                 100 * max(iqr(ratios(key, ref, who)), NOISE_FLOOR))

    def pov_diff(st, ps):
        """'same' when POV-Ray counted the rays snell did, else what POV-Ray counted."""
        diffs = []
        if ps["rays"] != st["rays"]:
            diffs.append("rays %d" % ps["rays"])
        for k in COUNTS[1:]:
            if ps[k] != st[k]:
                diffs.append("%s %d" % (SHORT[k], ps[k]))
        return "same" if not diffs else ", ".join(diffs)

    # the dead-effect checks, from the data
    dead = []
    for key, label, dec, extra, kind, ref in CASES:
        if kind != "dead":
            continue
        r, rr = res[key], res[ref]
        d = {"key": key, "label": label, "ref": ref,
             "counts": all(r["stats"][k] == rr["stats"][k] for k in COUNTS + ("rays", "samples"))
                       and r["stats"]["effects"] == rr["stats"]["effects"],
             "s_img": r["s_same_image"], "p_img": r["p_same_image"],
             "p_counts": all(r["pov"][k] == rr["pov"][k] for k in POV_LINES)}
        for who in ("s", "p"):
            q = ratios(key, ref, who)
            d[who + "_x"] = statistics.median(q)
            d[who + "_noise"] = max(iqr(q), NOISE_FLOOR)
            d[who + "_time"] = abs(d[who + "_x"] - 1) <= d[who + "_noise"]
            d[who + "_dir"] = "" if d[who + "_time"] else (
                " (slower)" if d[who + "_x"] > 1 else " (faster)")
        dead.append(d)

    cmd = "bench/effects/run.py --snell %s --size %dx%d --runs %d --pov-runs %d --threads %d" % (
        shown, w, h, a.runs, a.pov_runs, a.threads)
    commit = sh(["git", "-C", TOP, "rev-parse", "--short", "HEAD"]) or "unknown"
    dirty = sh(["git", "-C", TOP, "status", "--porcelain", "--untracked-files=no", "--", "src"])
    pov_ver = (re.search(r"POV-Ray (\d\S*)", sh_all(["povray", "--version"])) or [None, "?"])[1]

    L = []
    L.append("# What each effect costs\n")
    L.append("Generated by `bench/effects/run.py`; every figure below comes from one run of it, "
             "and the next run overwrites this file: do not edit it by hand. From a build "
             "folder:\n")
    L.append("    %s\n" % cmd)
    L.append("Run on %s: %s, %d logical CPUs, %s; load average %s at the start and %s at the "
             "end (the machine is shared); the whole run took %.0f s. snell built from commit "
             "%s%s; POV-Ray %s.\n"
             % (time.strftime("%Y-%m-%d %H:%M %Z"), cpu_model(), os.cpu_count() or 0,
                platform.system() + " " + platform.machine(), load0, load1, elapsed, commit,
                " (with uncommitted changes under src/)" if dirty else "", pov_ver))
    L.append("## How\n")
    L.append(
        "One scene, `bench/effects/effects.pov`: nine spheres on a checker floor, one light, "
        "matte finishes (`ambient 0.15 diffuse 0.7` everywhere). The base row has a shadowless "
        "light and nothing else. Each other row writes one or two coefficients into that scene "
        "(`Declare=Name=value`; the names are listed at the top of the scene) and names the row "
        "it adds to, its *reference*: highlights need a light that is not shadowless, so they "
        "add to the shadow row; metallic adds to phong; interior fade adds to refraction. A "
        "*dead* row writes the effect's keyword with a value that does nothing "
        "(`reflection 0`, `phong 0`, `transmit 0`, an `area_light` of 1x1 lights, "
        "`brilliance 1`, ...): it must draw its reference's picture, cast exactly its "
        "reference's rays and cost its reference's time.\n")
    L.append(
        "Every row is rendered at %dx%d with %d threads, `-A` unless the row says otherwise, "
        "without an output file (`-F`): %d times by snell and %d times by POV-Ray, in rounds; in each round snell "
        "renders every row and then POV-Ray does, each dead row straight after its reference. The cost is *render CPU*: the CPU "
        "time (user + system, all threads) of the whole process less the renderer's start-up, "
        "the median CPU time of rendering the base scene at 1x1 (snell %.3f s, POV-Ray "
        "%.3f s). CPU time, because on a shared machine a process's wall-clock time mostly "
        "measures how long it waited for a core. No timed render writes a file: snell would load "
        "OpenImageIO, its image library (about 0.4 s of CPU), on a thread beside the render "
        "threads, which disturbs them more than many of the differences measured here; the "
        "pictures compared come from one more, untimed render of each row, written as PPM. "
        "*CPU s* is the median render CPU; *x ref* and "
        "*x base* are medians of the ratio of render CPU to the reference's or the base's in "
        "the same round. *trace s* is the renderer's own median wall-clock trace time (snell's "
        "`trace_s` from `--stats`, POV-Ray's \"Trace Time\"), for reference only. Ray counts "
        "are snell's, exact and the same on every run; *POV-Ray's counts* says `same` when "
        "POV-Ray's statistics report the same total, shadow, reflected, refracted and "
        "transmitted rays, and otherwise what POV-Ray counted.\n"
        % (w, h, a.threads, a.runs, a.pov_runs, zero["s"], zero["p"]))

    L.append("## Effects switched on\n")
    L.append("| row | adds to | snell CPU s | x ref | x base | POV-Ray CPU s | x ref | x base | "
             "snell trace s | POV-Ray trace s | "
             + " | ".join(SHORT[k] for k in COUNTS) + " | live effects | POV-Ray's counts |")
    L.append("|---|---|" + "---:|" * 8 + "---:|" * len(COUNTS) + "---|---|")
    for key, label, dec, extra, kind, ref in CASES:
        if kind == "dead":
            continue
        st = res[key]["stats"]
        L.append("| %s | %s | %.3f | %s | %s | %.3f | %s | %s | %.3f | %.3f | %s | %s | %s |" % (
            label, ref or "-", cpu(key, "s"), xn(key, ref, "s"), xs(key, "base", "s"),
            cpu(key, "p"), xn(key, ref, "p"), xs(key, "base", "p"), trace(key, "s"),
            trace(key, "p"), " | ".join(str(st[k]) for k in COUNTS),
            ", ".join(st["effects"]) or "-", pov_diff(st, res[key]["pov"])))
    L.append("")
    L.append("*x ref* is against the row named in *adds to* (`shadows` is the point-light row, "
             "`refr` the refraction row), with its noise as defined under the next table; "
             "*x base* is against the base row.\n")

    L.append("## Dead effects\n")
    L.append("| row | reference | snell CPU s | x ref | noise | POV-Ray CPU s | x ref | noise | "
             + " | ".join(SHORT[k] for k in COUNTS) + " | live effects | "
             "rays as reference | picture as reference (snell / POV-Ray) | "
             "time within noise (snell / POV-Ray) | POV-Ray's counts |")
    L.append("|---|---|" + "---:|" * 6 + "---:|" * len(COUNTS) + "---|---|---|---|---|")
    yn = {True: "yes", False: "**no**"}
    for d in dead:
        k, ref = d["key"], d["ref"]
        st = res[k]["stats"]
        L.append("| %s | %s | %.3f | %.2f | %.0f%% | %.3f | %.2f | %.0f%% | %s | %s | %s | "
                 "%s / %s | %s / %s | %s |"
                 % (d["label"], label_of[ref], cpu(k, "s"), d["s_x"], 100 * d["s_noise"],
                    cpu(k, "p"), d["p_x"], 100 * d["p_noise"],
                    " | ".join(str(st[c]) for c in COUNTS), ", ".join(st["effects"]) or "-",
                    yn[d["counts"]], yn[d["s_img"]], yn[d["p_img"]],
                    yn[d["s_time"]] + d["s_dir"], yn[d["p_time"]] + d["p_dir"],
                    pov_diff(st, res[k]["pov"])))
    L.append("")
    L.append("*Rays as reference*: the total, camera, shadow, reflected, refracted and "
             "transmitted rays, the antialiasing samples and the list of live effects all equal "
             "the reference row's. *Picture as reference*: every pixel of the PPM file is byte "
             "for byte the reference's. *Noise*: the interquartile range of the per-round "
             "ratios behind *x ref*, at least %d%%. *Time within noise*: *x ref* is within 1 "
             "plus or minus the noise.\n" % round(NOISE_FLOOR * 100))

    outcome = len(L)
    L.append("## Outcome\n")
    bad_counts = [d for d in dead if not d["counts"]]
    if not bad_counts:
        L.append("- Every one of the %d dead rows cast exactly the rays of its reference and "
                 "switched on no effect that the reference lacks." % len(dead))
    else:
        L.append("- **%d dead row(s) cast other rays than their reference**: %s." % (
            len(bad_counts), "; ".join(d["label"] for d in bad_counts)))
    for who, k in (("snell", "s_img"), ("POV-Ray", "p_img")):
        bad = [d for d in dead if not d[k]]
        if not bad:
            L.append("- %s drew every dead row's picture identical to its reference's." % who)
        else:
            L.append("- **%s's picture differs from the reference** for: %s." %
                     (who, "; ".join(d["label"] for d in bad)))
    for who, name in (("s", "snell"), ("p", "POV-Ray")):
        lo, hi = min(d[who + "_x"] for d in dead), max(d[who + "_x"] for d in dead)
        slow = [d for d in dead if not d[who + "_time"] and d[who + "_x"] > 1]
        fast = [d for d in dead if not d[who + "_time"] and d[who + "_x"] < 1]

        def listed(rows):
            return "; ".join("%s (x%.2f, noise %.0f%%)" % (d["label"], d[who + "_x"],
                                                            100 * d[who + "_noise"]) for d in rows)
        if not slow and not fast:
            L.append("- %s's time for every dead row is its reference's within noise "
                     "(x ref from %.2f to %.2f)." % (name, lo, hi))
            continue
        text = "- %s's time (x ref from %.2f to %.2f): " % (name, lo, hi)
        if slow:
            text += "**slower than the reference beyond noise**: %s. " % listed(slow)
        else:
            text += "no dead row is slower than its reference beyond noise. "
        if fast:
            text += ("Faster than the reference beyond noise, which no dead effect can cause, "
                     "so the noise is larger than its estimate: %s." % listed(fast))
        L.append(text.rstrip())
    pov_more = [d for d in dead if not d["p_counts"]]
    if pov_more:
        L.append("- POV-Ray casts other rays than for the reference in: %s." %
                 "; ".join("%s (%s)" % (d["label"], pov_diff(res[d["ref"]]["stats"],
                                                           res[d["key"]]["pov"]))
                           for d in pov_more))
    on = [c for c in CASES if c[4] == "on"]
    ranked = sorted(on, key=lambda c: -x(c[0], c[5], "s"))
    L.append("- Cost of each effect against its reference, snell (POV-Ray): " + "; ".join(
        "%s x%.2f (x%.2f)" % (c[1], x(c[0], c[5], "s"), x(c[0], c[5], "p")) for c in ranked)
        + ".")
    L.append("- snell's base render CPU is %.2f of POV-Ray's; with start-up, %.2f."
             % (cpu("base", "s") / cpu("base", "p"),
                statistics.median(res["base"]["s_cpu"]) / statistics.median(res["base"]["p_cpu"])))
    L.append("")
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(L))
    print("\n".join(L[outcome:]))
    print("wrote %s in %.0f s" % (a.out, elapsed))
    # exit status: the exact checks only (times are reported, not judged by it)
    return 1 if bad_counts or any(not d["s_img"] for d in dead) else 0


def sh_all(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
        return r.stdout + r.stderr
    except OSError:
        return ""


if __name__ == "__main__":
    sys.exit(main())

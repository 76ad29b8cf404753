#!/usr/bin/env python3
"""Ray-count tests: render a scene with snell --stats and check the counts.

A case is a .pov file whose leading comment lines say what to run and what
to expect; the counts are deterministic, so the expectations are exact:

  // snell-test: +W40 +H30          switches for snell (always -D -A unless given)
  // expect: reflected_rays == 0    a JSON key compared with a number or a key
  // expect: camera_rays == pixels
  // expect: isect_tests.CSG_Union == 0   one entry of a table (_ for space;
                                    an entry the table omits counts 0)
  // expect: effects has shadows    / effects lacks reflection
  // base: other.cnt                render another case (with its own switches)
  // same-as-base: camera_rays shadow_rays       these counts must be equal (table entries too)
  // more-than-base: reflected_rays              these must be larger
  // fewer-than-base: rad_gathered                these must be smaller
  // threads-agree: 1 2             every count equal for +WT1 and +WT2

Usage: driver.py SNELL case.cnt (a .cnt file is a POV-Ray scene)   (exit 0 pass, 1 fail, 99 hard error)
"""
import json
import os
import re
import subprocess
import sys
import tempfile

COUNTS = ("pixels", "samples", "camera_rays", "shadow_rays", "reflected_rays",
          "refracted_rays", "transmitted_rays", "rays", "function_evals", "normal_perturbs",
          "rad_queries", "rad_gathered", "rad_stored", "rad_reused", "rad_rays",
          "media_samples", "media_intervals")


def directives(path):
    out = []
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*//\s*([a-z-]+):\s*(.*?)\s*$", line)
            if m:
                out.append((m.group(1), m.group(2)))
    return out


def case_switches(d):
    """A case's own snell-test switches; -A unless it asks for antialiasing."""
    switches = []
    for k, v in d:
        if k == "snell-test":
            switches += v.split()
    if not any(s.lower().startswith(("+a", "-a")) and not s.lower().startswith(("+am", "+ag"))
               for s in switches):
        switches.append("-A")
    return switches


def render(snell, scene, switches, extra=()):
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.json")
        cmd = [snell, "+I" + scene, "+L" + (os.path.dirname(scene) or "."), "-F", "-D", "-V",
               "--stats=" + stats]
        cmd += switches + list(extra)
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            sys.stderr.write("snell failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stderr))
            sys.exit(99)
        with open(stats) as f:
            return json.load(f)


def value(stats, word):
    if re.fullmatch(r"-?[0-9.]+", word):
        return float(word)
    if "." in word:
        table, entry = word.split(".", 1)
        if table not in stats:
            raise KeyError("no key %r in the statistics" % table)
        return stats[table].get(entry.replace("_", " "), 0)
    if word not in stats:
        raise KeyError("no key %r in the statistics" % word)
    return stats[word]


def main():
    snell, scene = sys.argv[1], sys.argv[2]
    d = directives(scene)
    switches = case_switches(d)
    stats = render(snell, scene, switches)
    failures = []
    base = None
    for k, v in d:
        if k == "expect":
            m = re.fullmatch(r"([\w./]+)\s+(==|!=|>|<|>=|<=|has|lacks)\s+(\S+)", v)
            if not m:
                failures.append("bad expectation: " + v)
                continue
            lhs, op, rhs = m.groups()
            a = value(stats, lhs)
            if op in ("has", "lacks"):
                ok = (rhs in a) == (op == "has")
                b = rhs
            else:
                b = value(stats, rhs)
                ok = {"==": a == b, "!=": a != b, ">": a > b, "<": a < b,
                      ">=": a >= b, "<=": a <= b}[op]
            if not ok:
                failures.append("%s: got %s %s %s" % (v, a, op, b))
        elif k == "base":
            path = os.path.join(os.path.dirname(scene), v)
            base = render(snell, path, case_switches(directives(path)))
        elif k in ("same-as-base", "more-than-base", "fewer-than-base"):
            if base is None:
                failures.append(k + " without base")
                continue
            for key in v.split():
                a, b = value(stats, key), value(base, key)
                ok = a == b if k == "same-as-base" else a > b if k == "more-than-base" else a < b
                if not ok:
                    failures.append("%s %s: this %s, base %s" % (k, key, a, b))
        elif k == "threads-agree":
            runs = [render(snell, scene, switches, ["+WT" + n]) for n in v.split()]
            for key in COUNTS:
                vals = [r.get(key) for r in runs]
                if len(set(map(str, vals))) != 1:
                    failures.append("%s differs across thread counts: %s" % (key, vals))
    for f in failures:
        print("FAIL " + os.path.basename(scene) + ": " + f)
    print(json.dumps({k: stats.get(k) for k in COUNTS + ("effects",)}))
    return 1 if failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (KeyError, OSError, ValueError, subprocess.TimeoutExpired) as e:
        print("ERROR: %s" % e)
        sys.exit(99)

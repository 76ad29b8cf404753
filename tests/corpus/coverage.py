#!/usr/bin/env python3
"""coverage.py: how much of POV-Ray's sample scenes snell handles.

Writes docs/coverage.md from one sweep over the sample scenes of the
povray-examples package: each scene is parsed with `snell --parse-only`
(from its own folder, as POV-Ray runs); each one that parses is rendered by
both renderers at 160x120 through snell-compare (linear 16-bit PSNR, the
oracle tests' way) and counted at >= 30 and >= 40 dB. The scenes snell
refuses are grouped by the first "... is not supported yet" message each
one gets, and every warning snell prints while parsing is listed.

    tests/corpus/coverage.py --build BUILD_DIR [--jobs 2] [--out docs/coverage.md]

The render-and-compare part can take an hour; run it with `nice`. --quick
skips it (parse counts only).
"""
import argparse
import collections
import concurrent.futures
import datetime
import os
import re
import subprocess
import sys
import time

SCENES = '/usr/share/povray-3.7/scenes'
HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))


def scenes(root):
    out = []
    for d, _, files in os.walk(root, followlinks=True):
        out += [os.path.relpath(os.path.join(d, f), root) for f in files if f.endswith('.pov')]
    return sorted(out)


def povray_failures():
    with open(os.path.join(HERE, 'povray-failures.txt')) as f:
        return {line.split('\t')[0] for line in f if line.strip()}


def feature(msg):
    """The unsupported feature an error message names."""
    m = re.search(r'error: (a patterned texture)', msg)
    if m:
        return 'patterned texture (texture { pattern texture_map })'
    names = re.findall(r'`([^`]+)`', msg.split('is not supported yet')[0])
    if not names:
        return msg.split('error: ', 1)[-1]
    return names[-1].lstrip('#') if names[-1].startswith('#') else names[-1]


def warning_text(line):
    """A warning without its location, so equal warnings group."""
    return re.sub(r'^.*?warning: ', '', line).strip()


def parse(snell, root, f):
    d, b = os.path.split(os.path.join(root, f))
    try:
        r = subprocess.run([snell, '--parse-only', b], cwd=d, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=300)
        err = r.stderr.decode(errors='replace').splitlines()
        rc = r.returncode
    except subprocess.TimeoutExpired:
        err, rc = ['error: did not finish parsing within 300 s'], 124
    first = next((l for l in err if ': error: ' in l or l.startswith('snell: error')), '')
    warns = [warning_text(l) for l in err if ': warning: ' in l]
    return rc, first, warns


def compare(tool, root, f, cache, timeout):
    d, b = os.path.split(os.path.join(root, f))
    cmd = [tool, '--cache', cache, '--timeout', str(timeout), b, '+W160', '+H120']
    try:
        r = subprocess.run(cmd, cwd=d, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=2 * timeout + 60)
        out = r.stdout.decode(errors='replace')
        rc = r.returncode
    except subprocess.TimeoutExpired:
        return 'timeout', None
    m = re.search(r'PSNR (inf|[0-9.]+) dB', out)
    if m:
        return 'compared', float('inf') if m.group(1) == 'inf' else float(m.group(1))
    if rc == 3:
        return 'povray failed', None
    if 'snell' in out and 'fail' in out.lower():
        return 'snell failed', None
    return 'no result', None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', required=True, help='the build folder (holds src/snell)')
    ap.add_argument('--scenes', default=SCENES)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--timeout', type=int, default=600, help='seconds per renderer and scene')
    ap.add_argument('--out', default=os.path.join(TOP, 'docs', 'coverage.md'))
    ap.add_argument('--quick', action='store_true', help='parse only, no renders')
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    snell = os.path.join(build, 'src', 'snell')
    tool = os.path.join(build, 'src', 'snell-compare')
    cache = os.path.join(build, 'tests', 'corpus-cache')
    os.makedirs(cache, exist_ok=True)
    t0 = time.time()

    all_scenes = scenes(a.scenes)
    pov_fails = povray_failures()
    results = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        for f, r in zip(all_scenes, ex.map(lambda f: parse(snell, a.scenes, f), all_scenes)):
            results[f] = r
    parsed = [f for f in all_scenes if results[f][0] == 0]
    refused = collections.defaultdict(list)
    other = []
    for f in all_scenes:
        rc, first, _ = results[f]
        if rc == 0:
            continue
        if 'is not supported yet' in first:
            refused[feature(first)].append(f)
        else:
            other.append((f, first))
    warnings = collections.defaultdict(set)
    for f in all_scenes:
        for w in results[f][2]:
            warnings[w].add(f)

    psnr = {}
    if not a.quick:
        env_jobs = max(1, a.jobs)
        with concurrent.futures.ThreadPoolExecutor(env_jobs) as ex:
            for f, r in zip(parsed, ex.map(lambda f: compare(tool, a.scenes, f, cache, a.timeout),
                                           parsed)):
                psnr[f] = r
    minutes = (time.time() - t0) / 60

    rel = os.path.relpath(build, TOP) if build.startswith(TOP) else build
    L = []
    L.append('# Coverage: POV-Ray\'s own sample scenes')
    L.append('')
    L.append('Generated by `tests/corpus/coverage.py --build %s%s` on %s (%.0f minutes,'
             % (rel if not build.startswith('/tmp') else 'BUILD_DIR', ' --quick' if a.quick else '',
                datetime.datetime.utcnow().strftime('%Y-%m-%d %H:%M UTC'), minutes))
    L.append('%d jobs). Do not edit by hand: rerun it when features land.' % a.jobs)
    L.append('')
    L.append('The scenes are those of Debian\'s `povray-examples` (POV-Ray 3.7.0.10),')
    L.append('`%s`, each parsed and rendered from its own folder. POV-Ray itself' % a.scenes)
    L.append('refuses %d of them (`tests/corpus/povray-failures.txt`).' % len(pov_fails))
    L.append('`make check-corpus` holds snell to this: every scene parses, or is refused')
    L.append('by name, or is one POV-Ray refuses too.')
    L.append('')
    L.append('| | scenes |')
    L.append('|---|---|')
    L.append('| sample scenes | %d |' % len(all_scenes))
    L.append('| POV-Ray refuses | %d |' % len(pov_fails))
    L.append('| snell parses | %d |' % len(parsed))
    L.append('| snell refuses by name ("... is not supported yet") | %d |'
             % sum(len(v) for v in refused.values()))
    L.append('| snell refuses otherwise | %d |' % len(other))
    if not a.quick:
        comp = {f: v for f, (s, v) in psnr.items() if s == 'compared'}
        L.append('| parsed, and both renderers drew it at 160x120 | %d |' % len(comp))
        L.append('| ... matching POV-Ray at >= 30 dB | %d |'
                 % sum(1 for v in comp.values() if v >= 30))
        L.append('| ... matching POV-Ray at >= 40 dB (the oracle tests\' bar) | %d |'
                 % sum(1 for v in comp.values() if v >= 40))
        bad = collections.Counter(s for s, _ in psnr.values() if s != 'compared')
        for s, n in sorted(bad.items()):
            L.append('| parsed, but %s | %d |' % (s, n))
    L.append('')
    L.append('PSNR is snell-compare\'s: linear 16-bit, `+W160 +H120 -A -J`, POV-Ray\'s picture')
    L.append('as the reference.')
    L.append('')
    L.append('## What blocks the rest')
    L.append('')
    L.append('Each refused scene counted once, under the first "not supported yet" it meets')
    L.append('(a scene often lacks more than one feature).')
    L.append('')
    L.append('| feature | scenes |')
    L.append('|---|---|')
    for k, v in sorted(refused.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        L.append('| `%s` | %d |' % (k, len(v)))
    if other:
        L.append('')
        L.append('## Refused otherwise')
        L.append('')
        for f, first in other:
            mark = ' (POV-Ray refuses it too)' if f in pov_fails else ''
            L.append('- `%s`%s: %s' % (f, mark, first.split('error: ', 1)[-1]))
    if not a.quick:
        L.append('')
        L.append('## The scenes that parse')
        L.append('')
        L.append('| scene | PSNR (dB) |')
        L.append('|---|---|')
        for f in parsed:
            s, v = psnr[f]
            L.append('| `%s` | %s |' % (f, ('%.1f' % v if v != float('inf') else 'identical')
                                       if s == 'compared' else s))
    L.append('')
    L.append('## Warnings snell prints on the sample scenes')
    L.append('')
    L.append('Every distinct warning of the parse (the location left out), with the')
    L.append('number of scenes that get it and some of them. A scene\'s own `#warning`')
    L.append('directives are among them, printed as POV-Ray prints them.')
    L.append('')
    L.append('| warning | scenes | for example |')
    L.append('|---|---|---|')
    for w, fs in sorted(warnings.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        L.append('| %s | %d | %s |' % (w.replace('|', '\\|'), len(fs),
                                      ', '.join('`%s`' % f for f in sorted(fs)[:3])))
    with open(a.out, 'w') as f:
        f.write('\n'.join(L) + '\n')
    print('wrote %s: %d scenes, %d parse' % (a.out, len(all_scenes), len(parsed)))
    return 0


if __name__ == '__main__':
    sys.exit(main())

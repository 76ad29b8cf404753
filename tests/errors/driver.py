#!/usr/bin/env python3
"""driver.py SNELL CASE.err: one case of the error catalogue.

A case file is the scene's bytes, then marker lines of the form
"==== ... ====":
    ==== file NAME ====      the following bytes are another file, NAME
    ==== args A B ... ====   extra snell arguments (replace +W8 +H6)
    ==== readonly ====       the directory is made read-only before snell
                             runs (skipped, status 77, where that does not
                             stop writes, as for root)
    ==== expect exit N ====  the rest is exactly what snell prints on stderr
The scene is written as case.pov in a fresh directory, next to an existing
out.png holding a sentinel. snell runs there as
    snell +Icase.pov +Oout.png -D +WT1 +W8 +H6 [args]
and must exit with N, print exactly the expected text, and, when it fails,
leave out.png byte-identical; whatever the outcome, no other file may
appear in the directory (no temporary left behind) and no signal may end
snell. A "@DIR@" in the expected text stands for the case's directory.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

MARK = re.compile(rb'^==== (file (.+)|args(.*)|readonly|expect exit (\d+)) ====\n?$')
SENTINEL = b'not an image: snell must leave this file alone\n'


def split_case(data):
    files, args, status, expected = {}, None, None, None
    readonly = False
    name, chunk = 'case.pov', []
    lines = data.splitlines(keepends=True)
    for i, line in enumerate(lines):
        m = MARK.match(line)
        if not m:
            chunk.append(line)
            continue
        files[name] = b''.join(chunk)
        chunk = []
        if m.group(2) is not None:
            name = m.group(2).decode()
        elif m.group(3) is not None:
            args = m.group(3).decode().split()
            name = None
        elif m.group(4) is None:
            readonly = True
            name = None
        else:
            status = int(m.group(4))
            expected = b''.join(lines[i + 1:])
            break
    files.pop(None, None)
    return files, args, status, expected, readonly


def main():
    snell, case = os.path.abspath(sys.argv[1]), sys.argv[2]
    with open(case, 'rb') as f:
        files, args, status, expected, readonly = split_case(f.read())
    if status is None:
        print(f'{case}: no "==== expect exit N ====" line')
        return 99
    d = tempfile.mkdtemp(prefix='snell-err.')
    try:
        for name, body in files.items():
            with open(os.path.join(d, name), 'wb') as f:
                f.write(body)
        with open(os.path.join(d, 'out.png'), 'wb') as f:
            f.write(SENTINEL)
        before = set(os.listdir(d))
        if readonly:
            os.chmod(d, 0o555)
            if os.access(d, os.W_OK):
                print('SKIP: a read-only directory does not stop this user writing')
                return 77
        cmd = [snell, '+Icase.pov', '+Oout.png', '-D', '+WT1']
        cmd += args if args is not None else ['+W8', '+H6']
        try:
            r = subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, timeout=120)
        except subprocess.TimeoutExpired:
            print('snell did not finish within 120 s')
            return 1
        ok = True
        if r.returncode < 0:
            print(f'snell was killed by signal {-r.returncode}')
            ok = False
        elif r.returncode != status:
            print(f'exit status {r.returncode}, expected {status}')
            ok = False
        want = expected.replace(b'@DIR@', d.encode())
        if r.stderr != want:
            print('stderr differs:\n--- expected\n' + want.decode(errors='replace') +
                  '--- actual\n' + r.stderr.decode(errors='replace') + '---')
            ok = False
        with open(os.path.join(d, 'out.png'), 'rb') as f:
            out = f.read()
        if r.returncode != 0 and out != SENTINEL:
            print('the existing out.png was changed by a failed run')
            ok = False
        quiet = '-F' in (args or []) or '--parse-only' in (args or [])
        if r.returncode == 0 and out == SENTINEL and not quiet:
            print('snell succeeded but did not write out.png')
            ok = False
        if '--parse-only' in (args or []) and out != SENTINEL:
            print('--parse-only wrote out.png')
            ok = False
        extra = sorted(set(os.listdir(d)) - before)
        if extra:
            print('files left behind: ' + ' '.join(extra))
            ok = False
        return 0 if ok else 1
    finally:
        os.chmod(d, 0o700)
        shutil.rmtree(d, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())

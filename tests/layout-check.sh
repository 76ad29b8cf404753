#!/bin/sh
# layout-check.sh: the folders of src/ and tools/ include only what their
# README's "May include:" line allows, and those lines form no cycle
# (src/README.md). main.c, above the folders, may include any of them.
top=${srcdir:-.}
exec python3 - "$top" <<'PY'
import os, re, sys

top = sys.argv[1]
folders = {}                       # "src/lang" -> set of allowed folder names
for base in ("src", "tools"):
    for name in sorted(os.listdir(os.path.join(top, base))):
        path = os.path.join(top, base, name)
        if not os.path.isdir(path) or not any(
                f.endswith((".c", ".h", ".cc")) for f in os.listdir(path)):
            continue
        readme = os.path.join(path, "README.md")
        allowed = None
        if os.path.exists(readme):
            for line in open(readme, encoding="utf-8"):
                m = re.match(r"May include:\s*(.*)", line)
                if m:
                    words = m.group(1).strip()
                    allowed = set() if words.startswith("(nothing)") else \
                        {w.strip() for w in words.split(",") if w.strip()}
        folders[base + "/" + name] = allowed

fail = []
src_names = {f.split("/", 1)[1] for f in folders if f.startswith("src/")}
for f, allowed in folders.items():
    if allowed is None:
        fail.append(f"{f}: no README.md with a 'May include:' line")
    elif allowed - src_names:
        fail.append(f"{f}/README.md: no such folder in src/: {', '.join(sorted(allowed - src_names))}")

# no cycle among src/'s folders (depth-first search on the allowed edges)
state = {}
def visit(n, path):
    if state.get(n) == 1:
        fail.append("include cycle: " + " -> ".join(path + [n]))
        return
    if state.get(n) == 2:
        return
    state[n] = 1
    for m in sorted(folders.get("src/" + n) or ()):
        visit(m, path + [n])
    state[n] = 2
for n in sorted(src_names):
    visit(n, [])

inc = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
def check(path, own, allowed):
    for lineno, line in enumerate(open(path, encoding="utf-8"), 1):
        m = inc.match(line)
        if not m:
            continue
        target = m.group(1)
        if target == "config.h":
            continue
        folder = target.split("/", 1)[0] if "/" in target else None
        where = f"{os.path.relpath(path, top)}:{lineno}"
        if folder is None or folder not in src_names:
            fail.append(f"{where}: #include \"{target}\" does not name a folder of src/")
        elif allowed is not None and folder != own and folder not in allowed:
            fail.append(f"{where}: {own or 'this folder'} may not include {target}")

for f, allowed in folders.items():
    own = f.split("/", 1)[1] if f.startswith("src/") else None
    for name in sorted(os.listdir(os.path.join(top, f))):
        if name.endswith((".c", ".h", ".cc")):
            check(os.path.join(top, f, name), own, allowed or set())
for name in sorted(os.listdir(os.path.join(top, "src"))):
    if name.endswith((".c", ".h")):
        check(os.path.join(top, "src", name), None, None)   # main.c: anything

for line in fail:
    print("layout-check:", line)
print(f"layout-check: {len(folders)} folders, {len(fail)} problems")
sys.exit(1 if fail else 0)
PY

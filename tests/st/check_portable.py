#!/usr/bin/env python3
"""Checks one example of `stc --portable` (tests/st/portable/<check>_bad.st or <check>_good.st).

A `_bad` file carries `(* EXPECT warning L:C text *)` annotations: `stc --check --portable` must print
exactly those portability warnings (same line, column, message containing the text), every one tagged
`[portable:<check>]` with the file's check name, and exit 0; `--portable=error` must print them as errors
and exit 1. A `_good` file (the portable spelling of the same thing) must pass `--portable=error` with no
portability finding.
"""
import os
import re
import subprocess
import sys

EXPECT = re.compile(r"\(\*\s*EXPECT\s+(warning)\s+(\d+):(\d+)\s+(.*?)\s*\*\)")
DIAG = re.compile(r"^(.*?):(\d+):(\d+): (error|warning): (.*)$")


def diags(stc, path, flag):
    proc = subprocess.run([stc, "--check", "-Wno-unused", flag, path], capture_output=True, text=True, timeout=60)
    out = []
    for line in proc.stderr.splitlines():
        m = DIAG.match(line)
        if m and "[portable:" in m.group(5):
            out.append((m.group(4), int(m.group(2)), int(m.group(3)), m.group(5)))
    return proc.returncode, out, proc.stderr


def main() -> int:
    stc, path = sys.argv[1], sys.argv[2]
    stem = os.path.basename(path)[:-3]
    kind = "bad" if stem.endswith("_bad") else "good"
    check = stem.rsplit("_", 1)[0].replace("_", "-")
    text = open(path, encoding="utf-8").read()
    ok = True
    if kind == "good":
        rc, found, err = diags(stc, path, "--portable=error")
        if rc != 0 or found:
            print(f"{path}: the portable spelling is reported (exit {rc}):\n{err}")
            ok = False
        return 0 if ok else 1
    expected = [(int(m.group(2)), int(m.group(3)), m.group(4)) for m in EXPECT.finditer(text)]
    if not expected:
        print(f"{path}: no EXPECT annotation")
        return 1
    rc, found, err = diags(stc, path, "--portable")
    if rc != 0:
        print(f"{path}: --portable (warnings) exited {rc}:\n{err}")
        ok = False
    for line, col, msg in expected:
        if not any(s == "warning" and l == line and c == col and msg in m for s, l, c, m in found):
            print(f"{path}: missing warning {line}:{col} {msg}")
            ok = False
    for s, l, c, m in found:
        if not re.search(r"; portable: \S", m):
            print(f"{path}: {l}:{c}: no portable spelling in: {m}")
            ok = False
        if f"[portable:{check}]" not in m:
            print(f"{path}: {l}:{c}: finding of another check: {m}")
            ok = False
        if not any(line == l and col == c for line, col, _ in expected):
            print(f"{path}: unexpected {s} {l}:{c}: {m}")
            ok = False
    rc, as_errors, err = diags(stc, path, "--portable=error")
    if rc != 1 or [(l, c) for _, l, c, _ in as_errors] != [(l, c) for _, l, c, _ in found] or \
            any(s != "error" for s, *_ in as_errors):
        print(f"{path}: --portable=error must report the same findings as errors and exit 1 (exit {rc}):\n{err}")
        ok = False
    if not ok:
        print("stc printed:\n" + err)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

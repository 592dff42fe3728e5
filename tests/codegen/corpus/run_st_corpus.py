#!/usr/bin/env python3
"""Runs a peer's ST test corpus through `stc test` and prints the figures (not a ctest: the corpus lives
outside the checkout).

    run_st_corpus.py STC CORPUS_DIR [--keep-going] [-v]

CORPUS_DIR holds pairs `<name>.st` + `test_<name>.st` in sub-folders (STruC++'s `tests/st-validation`
layout). Pairs that use object-oriented ST (METHOD, INTERFACE, EXTENDS, PROPERTY, THIS, SUPER, ABSTRACT,
FINAL, REF_TO) are not counted: stc implements the 2nd edition without OOP. For each other pair: does it
compile, how many tests pass and fail. A pair whose compile fails prints stc's first error.
"""
import os
import re
import subprocess
import sys
import tempfile

OOP = re.compile(r"\b(METHOD|INTERFACE|EXTENDS|IMPLEMENTS|PROPERTY|THIS|SUPER|ABSTRACT|FINAL|REF_TO)\b")
SUMMARY = re.compile(r"(\d+) passed, (\d+) failed")


def strip_comments(text: str) -> str:
    text = re.sub(r"\(\*.*?\*\)", " ", text, flags=re.S)
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def main() -> int:
    args = [a for a in sys.argv[1:] if not a.startswith("-")]
    verbose = "-v" in sys.argv
    if len(args) != 2:
        print(__doc__)
        return 2
    stc, corpus = os.path.abspath(args[0]), args[1]
    pairs = []
    for root, _, files in os.walk(corpus):
        for f in sorted(files):
            if f.startswith("test_") and f.endswith(".st") and os.path.exists(os.path.join(root, f[5:])):
                pairs.append((os.path.join(root, f[5:]), os.path.join(root, f)))
    pairs.sort()
    counted = compiled = passed = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for src, test in pairs:
            text = open(src, encoding="utf-8", errors="replace").read() + open(test, encoding="utf-8", errors="replace").read()
            if OOP.search(strip_comments(text).upper()):
                continue
            counted += 1
            name = os.path.relpath(src, corpus)
            try:
                proc = subprocess.run([stc, "test", src, test], capture_output=True, text=True, cwd=tmp, timeout=300)
            except subprocess.TimeoutExpired:
                print(f"TIMEOUT  {name}")
                continue
            out = proc.stdout + proc.stderr
            m = SUMMARY.search(out)
            if not m:
                first = next((l for l in out.splitlines() if ": error:" in l), out.strip().splitlines()[:1])
                print(f"NO-BUILD {name}: {first}")
                continue
            compiled += 1
            p, f = int(m.group(1)), int(m.group(2))
            passed += p
            failed += f
            status = "ok" if f == 0 else "FAILS"
            print(f"{status:8} {name}: {p} passed, {f} failed")
            if verbose and f:
                print(out)
    print(f"\n{compiled} of {counted} non-OOP pairs compile; {passed} tests pass, {failed} fail")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Issue 14: a checkout without ../shared (the PLCopen schema) must not silently lose the schema
tests. Configures this source tree (compiler-only, quick) with DELTAPLC_SHARED_DIR pointing at an
empty folder: the configure step warns, the three schema tests are still registered, and they fail
with the reason.  usage: test_schema_tests_required.py SOURCE_DIR"""
import os
import subprocess
import sys
import tempfile

SRC = sys.argv[1]
SCHEMA_TESTS = ("plcopen_fixture_schema", "plcopen_st_lib_schema", "plc_plcopen_xml_schema")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


with tempfile.TemporaryDirectory() as tmp:
    build, shared = os.path.join(tmp, "build"), os.path.join(tmp, "no-shared")
    os.makedirs(shared)
    cfg = subprocess.run(["cmake", "-S", SRC, "-B", build, "-G", "Ninja", "-DDELTAPLC_COMPILER_ONLY=ON",
                          "-DDELTAPLC_BENCH=OFF", f"-DDELTAPLC_SHARED_DIR={shared}"],
                         capture_output=True, text=True, timeout=300)
    check(cfg.returncode == 0, f"configure without the schema succeeds ({cfg.stderr[-500:]})")
    check("schema tests will FAIL" in cfg.stderr and "plc_plcopen_xml_schema will FAIL" in cfg.stderr,
          "configure warns that the schema tests will fail")
    listed = subprocess.run(["ctest", "--test-dir", build, "-N"], capture_output=True, text=True).stdout
    for t in SCHEMA_TESTS:
        check(t in listed, f"{t} is still registered")
    # -FA: without their export fixtures (stc is not built here); they fail on the missing schema alone.
    run = subprocess.run(["ctest", "--test-dir", build, "-j3", "-FA", ".*", "--output-on-failure", "-R",
                          "|".join(SCHEMA_TESTS)], capture_output=True, text=True, timeout=120)
    check(run.returncode != 0 and run.stdout.count("***Failed") == 3, f"the three schema tests fail ({run.stdout[-800:]})")
    check("put shared/ beside the checkout or set DELTAPLC_SHARED_DIR" in run.stdout, "with the reason and the remedy")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

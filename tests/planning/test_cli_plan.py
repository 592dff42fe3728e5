#!/usr/bin/env python3
"""`deltaplc plan`: JSON keys, --Af, exit statuses, and the --csv / --png files (the CSV's torques
are the full dynamics of the compiled ST sampled every 1 ms: they must respect the limit).
usage: test_cli_plan.py DELTAPLC"""
import csv
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

D = sys.argv[1]
PATH1 = ["--from", "0.2,0.2,0.75", "--to", "-0.2,-0.2,0.75", "--height", "0.025"]
PATH1_NOFRICTION = PATH1
passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


def plan(*args):
    return subprocess.run([D, "plan", *args], capture_output=True, text=True)


r = plan(*PATH1, "--json")
check(r.returncode == 0, "exit 0")
j = json.loads(r.stdout)
check(all(k in j for k in ("a", "Af", "T", "peak_torque", "binding_constraint")), "JSON keys")
check(j["a"] == 0.125 and 0.1 <= j["Af"] <= 0.9 and 0.2 < j["T"] < 0.5, "plausible a, Af, T")
check(len(j["peak_torque"]) == 3 and max(j["peak_torque"]) <= 54.537, "peak torque per axis within the limit")
check(j["binding_constraint"] in ("torque_max", "torque_min"), "torque binds")

r = plan(*PATH1, "--Af", "0.5", "--json")
jf = json.loads(r.stdout)
check(jf["Af"] == 0.5 and jf["T"] > j["T"], "--Af fixes Af, slower than the optimum")

r = plan(*PATH1)
check(r.returncode == 0 and "Af =" in r.stdout and "T  =" in r.stdout, "text output")

r = plan("--from", "0.2,0.2,0.75", "--to", "-0.2,-0.2,1.5", "--height", "0.025", "--json")
check(r.returncode == 1 and json.loads(r.stdout)["error"] == "PathUnreachable", "unreachable: exit 1")
r = plan("--from", "0.2,0.2,0.75", "--to", "-0.2,-0.2,0.75", "--height", "0.025", "--a", "0", "--json")
check(r.returncode == 1 and json.loads(r.stdout)["error"] == "BadInput", "a = 0: BadInput")
r = plan("--from", "0.2,0.2", "--to", "0,0,0.7", "--height", "0.02")
check(r.returncode == 2 and r.stdout == "", "usage error: exit 2, nothing on stdout")
r = plan("--to", "0,0,0.7", "--height", "0.02")
check(r.returncode == 2, "missing --from")

# Issue 14: a plan shorter than one motion-task cycle is refused; error texts name the parameter.
r = plan("--from", "0.15,0,0.75", "--to", "0.1500001,0,0.75", "--height", "0", "--json")
jt = json.loads(r.stdout)
check(r.returncode == 1 and jt["error"] == "BadInput" and "shorter than one 1 ms cycle" in jt["message"],
      f"a 0.1 ms plan is refused ({r.returncode}: {r.stdout})")
r = plan("--from", "0.15,0,0.75", "--to", "0.1500001,0,0.75", "--height", "0")
check(r.returncode == 1 and r.stdout == "" and "--from and --to are 1e-07 m apart" in r.stderr, "... in text too")
for args, words in (((*PATH1, "--a", "0"), "--a 0"), ((*PATH1, "--Af", "2"), "--Af 2"),
                    (("--from", "0.2,0.2,0.75", "--to", "-0.2,-0.2,1.5", "--height", "0.025"), "--to -0.2,-0.2,1.5"),
                    (("--from", "2,0,0.75", "--to", "-0.2,-0.2,0.75", "--height", "0.025"), "--from 2,0,0.75"),
                    (("--from", "0.1,0,0.75", "--to", "0.1,0,0.75", "--height", "0"), "--from and --to are the same point"),
                    ((*PATH1[:4], "--height", "-0.01"), "--height -0.01")):
    r = plan(*args, "--json")
    msg = json.loads(r.stdout).get("message", "") if r.stdout else ""
    check(r.returncode == 1 and words in msg, f"{args}: the message names {words!r} ({msg!r})")
r = plan("--help")
check("TableFull" in r.stdout and "Infeasible" in r.stdout, "plan --help lists every E_PlanError")

with tempfile.TemporaryDirectory() as tmp:
    c, p = os.path.join(tmp, "m.csv"), os.path.join(tmp, "m.png")
    r = plan(*PATH1, "--friction", "--csv", c, "--png", p, "--json")
    jj = json.loads(r.stdout)
    with open(c) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == math.ceil(jj["T"] / 0.001 - 1e-9) + 1, "one row per ms, and one at T")
    check(abs(float(rows[-1]["t_s"]) - jj["T"]) < 1e-6, "last row at T")
    peak = max(abs(float(r[f"tau{i}_Nm"])) for r in rows for i in (1, 2, 3))
    check(peak <= 54.537, f"torques of the full dynamics within the limit ({peak:.3f})")
    check(peak > 0.99 * 54.537, f"and the limit is reached ({peak:.3f})")
    check(abs(float(rows[0]["x_m"]) - 0.2) < 1e-12 and abs(float(rows[-1]["x_m"]) + 0.2) < 1e-9, "P1 to P2")
    with open(p, "rb") as f:
        png = f.read()
    check(png[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature")
    w, h = struct.unpack(">II", png[16:24])
    check(w >= 600 and h >= 400, f"PNG size {w} x {h}")
    check(10_000 < len(png) < 300_000, f"PNG drawn and compressed ({len(png)} bytes)")

# --profile spline (FB_SplineTimeScaling): T, peaks, the 32 coefficients (the TOPP-RA ratio is checked
# by test_toppra.py; --no-bound keeps this test fast)
r = plan(*PATH1_NOFRICTION, "--profile", "spline", "--torque-rate", "2000", "--no-bound", "--json")
jj = json.loads(r.stdout)
check(r.returncode == 0 and jj["ok"] and jj["profile"] == "spline", "spline: ok")
check(0.2 < jj["T"] <= 0.246, f"spline: T = {jj['T']:.4f} s <= 0.246 s (issue 12)")
check(max(jj["peak_torque"]) <= 54.537 * 1.0005 and max(jj["peak_torque_rate"]) <= 2000 * 1.0005, "spline: peaks")
check(len(jj["coefficients"]) == 32 and jj["coefficients"][:3] == [0, 0, 0] and jj["coefficients"][-3:] == [1, 1, 1],
      "spline: 32 coefficients, rest to rest")
check(jj["T_bound"] is None and "no-bound" in jj["bound_message"], "spline: --no-bound")
r = plan(*PATH1_NOFRICTION, "--profile", "spline", "--torque-rate", "1000", "--no-bound", "--json")
check(json.loads(r.stdout)["T"] > jj["T"] * 1.05, "spline: a lower torque-rate bound gives a longer T")
r = plan(*PATH1_NOFRICTION, "--profile", "spline", "--friction")
check(r.returncode == 2 and "friction" in r.stderr, "spline + --friction: usage error")
r = plan(*PATH1_NOFRICTION, "--profile", "bangbang")
check(r.returncode == 2 and "--profile" in r.stderr, "unknown profile: usage error")
r = plan(*PATH1_NOFRICTION, "--profile", "spline", "--torque-rate", "-5")
check(r.returncode == 2, "negative torque rate: usage error")
r = plan(*PATH1_NOFRICTION, "--torque-rate", "2000")
check(r.returncode == 2, "--torque-rate without --profile spline: usage error")
# the spline branch refuses a motion shorter than one motion-task cycle and names the wrong option, as the
# modified sine does (T of a 1e-10 m stroke: ~0.11 ms, set by the torque-rate bound)
r = plan("--from", "0.15,0,0.75", "--to", "0.1500000001,0,0.75", "--height", "0", "--profile", "spline", "--no-bound",
         "--json")
jt = json.loads(r.stdout)
check(r.returncode == 1 and jt["error"] == "BadInput" and jt["profile"] == "spline"
      and "shorter than one 1 ms cycle" in jt["message"], f"spline: a 0.1 ms plan is refused ({r.stdout})")
for args, words in ((("--from", "0.2,0.2,0.75", "--to", "-0.2,-0.2,1.5", "--height", "0.025"), "--to -0.2,-0.2,1.5"),
                    (("--from", "2,0,0.75", "--to", "-0.2,-0.2,0.75", "--height", "0.025"), "--from 2,0,0.75"),
                    (("--from", "0.1,0,0.75", "--to", "0.1,0,0.75", "--height", "0"), "--from and --to are the same point"),
                    ((*PATH1[:4], "--height", "-0.01"), "--height -0.01")):
    r = plan(*args, "--profile", "spline", "--no-bound", "--json")
    msg = json.loads(r.stdout).get("message", "") if r.stdout else ""
    check(r.returncode == 1 and words in msg, f"spline {args}: the message names {words!r} ({msg!r})")
r = plan(*PATH1[:4], "--height", "-0.01", "--profile", "spline", "--no-bound")
check(r.returncode == 1 and r.stdout == "" and "--height -0.01" in r.stderr, "spline: ... in text too")

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)

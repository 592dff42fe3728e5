#!/usr/bin/env python3
"""T of the smooth time-optimal plan (deltaplc plan, i.e. FB_TimeOptimalPickPlace of st_lib/planning)
against the time-optimal bound of TOPP-RA on the same geometric path, dynamics and limits.

The dynamics come from the compiled ST, never from Python: `deltaplc plan --export-coef` writes, on a
grid of s, q(s), q'(s), q''(s) and the coefficients of eq. 3-52..3-55 (Ms, Cs, Ns with the Coulomb
part Fc*sgn(q'), and Ds = Kv*q' for the viscous part), so that along the path
    tau = Ms*sdd + Cs*sd^2 + Ds*sd + Ns,   qd = q'*sd,   qdd = q'*sdd + q''*sd^2.
TOPP-RA (reachability analysis) gives the fastest rest-to-rest motion on that path (bang-bang in
the binding constraint): no profile, and least of all a smooth one, can be faster, so T >= T_bound
must hold; otherwise a model or a limit disagrees between the two.

The viscous term Ds*sd is not of TOPP-RA's form (linear in sdd and sd^2). It is relaxed soundly:
with 0 <= sd <= sd_up(s) the term lies between min(0, Ds*sd_up) and max(0, Ds*sd_up), and the
torque band is widened by that range, so the relaxed feasible set contains the true one and its
optimum stays a lower bound. sd_up starts from the joint-speed limit and is tightened by the
relaxed solution itself (the time-optimal profile dominates every feasible profile pointwise).

Issue 12 adds the torque-rate limited spline plans (`deltaplc plan --profile spline`): their T against
the same bound, the ratio the command prints, and the goals.

usage: test_toppra.py DELTAPLC [WORKDIR]   (the interpreter of the project venv: toppra is pinned there)
"""
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "deltaplc"))
import toppra_bound as toppra_bound_mod  # noqa: E402  (the bound itself: tools/deltaplc/toppra_bound.py)

toppra_bound = toppra_bound_mod.toppra_bound

PATHS = {
    "path 1": ("0.2,0.2,0.75", "-0.2,-0.2,0.75"),
    "path 2": ("-0.05,0.2,0.75", "0.05,-0.2,0.75"),
}
SPLINE_PATHS = dict(PATHS, **{"25/305/25": ("0.1525,0,0.75", "-0.1525,0,0.75")})
SPLINE_GOALS = {"path 1": 0.246, "path 2": 0.216, "25/305/25": 0.193}  # issue 12, s
HEIGHT = "0.025"
SAMPLES = 1000


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out.stdout


def load_coef(deltaplc, p1, p2, friction, workdir, tag):
    fname = os.path.join(workdir, f"coef_{tag}.csv")
    cmd = [deltaplc, "plan", "--from", p1, "--to", p2, "--height", HEIGHT, "--export-coef", fname,
           "--samples", str(SAMPLES), "--json"] + (["--friction"] if friction else [])
    run(cmd)
    return toppra_bound_mod.load_coef(fname)


def main():
    deltaplc = sys.argv[1]
    workdir = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="toppra_")
    os.makedirs(workdir, exist_ok=True)
    failures, rows = 0, []
    for name, (p1, p2) in PATHS.items():
        for friction in (False, True):
            tag = f"{name.replace(' ', '')}{'_friction' if friction else ''}"
            bound = toppra_bound(*load_coef(deltaplc, p1, p2, friction, workdir, tag))
            cases = [("a=0.125", ["--a", "0.125"]), ("a=0.25", ["--a", "0.25"]), ("a=0.5", ["--a", "0.5"]),
                     ("a=0.125 Af=0.5", ["--a", "0.125", "--Af", "0.5"])]
            if friction:
                cases = cases[:1]
            for label, extra in cases:
                cmd = [deltaplc, "plan", "--from", p1, "--to", p2, "--height", HEIGHT, "--json"] + extra
                if friction:
                    cmd.append("--friction")
                r = json.loads(run(cmd))
                ratio = r["T"] / bound
                ok = r["T"] >= bound
                failures += not ok
                rows.append((name, "friction" if friction else "no friction", label, r["Af"], r["T"], bound, ratio, ok))
    # issue 12: the torque-rate limited B-spline time scaling (frictionless): T >= the bound, the ratio
    # that `deltaplc plan --profile spline` prints equals T / T_bound here, and T within the goal.
    # The thesis profile's T (modified sine, optimised Af) is printed beside it.
    for name, (p1, p2) in SPLINE_PATHS.items():
        bound = toppra_bound(*load_coef(deltaplc, p1, p2, False, workdir, name.replace(" ", "").replace("/", "_")))
        thesis = json.loads(run([deltaplc, "plan", "--from", p1, "--to", p2, "--height", HEIGHT, "--json"]))["T"]
        r = json.loads(run([deltaplc, "plan", "--from", p1, "--to", p2, "--height", HEIGHT, "--profile", "spline",
                            "--torque-rate", "2000", "--json"]))
        ratio = r["T"] / bound
        why = []
        if not r["T"] >= bound:
            why.append("T < T_bound")
        if r["ratio_to_bound"] is None or abs(r["ratio_to_bound"] - ratio) > 1e-3 * ratio:
            why.append(f"printed ratio {r['ratio_to_bound']} != {ratio:.4f}")
        if r["T"] > SPLINE_GOALS[name]:
            why.append(f"T > goal {SPLINE_GOALS[name]}")
        failures += bool(why)
        rows.append((name, "no friction", f"spline 2000 N·m/s (thesis {thesis:.3f} s)", math.nan, r["T"], bound, ratio,
                     not why, "; ".join(why)))
    print(f"{'path':11} {'model':12} {'case':34} {'Af':>7} {'T (s)':>8} {'T_bound (s)':>11} {'T/T_bound':>9}")
    for row in rows:
        name, model, label, af, t, b, ratio, ok = row[:8]
        note = row[8] if len(row) > 8 else "T < T_bound"
        print(f"{name:11} {model:12} {label:34} {af:7.4f} {t:8.4f} {b:11.4f} {ratio:9.4f}{'' if ok else '  FAIL: ' + note}")
    print(f"{len(rows) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

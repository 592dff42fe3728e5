#!/usr/bin/env python3
"""ctest integration.deltaplc_cli: the `deltaplc` host tool from the outside.

--json output parses (exactly one object, no NaN), ik∘fk and fk∘ik round trips through the CLI,
unreachable / non-finite input gives the error code and exit status 1, malformed arguments give
exit status 2 with a message on stderr and nothing on stdout, and --help works.
Usage: test_cli.py /path/to/deltaplc
"""
import json
import math
import subprocess
import sys

EXE = sys.argv[1] if len(sys.argv) > 1 else "deltaplc"
failures = []


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=30)
    return p.returncode, p.stdout, p.stderr


def check(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAIL: {what}")


def strict_json(text):
    """Exactly one JSON object; NaN / Infinity literals are rejected."""
    def no_constants(c):
        raise ValueError(f"non-standard JSON constant {c}")
    obj = json.loads(text, parse_constant=no_constants)
    if not isinstance(obj, dict):
        raise ValueError("not an object")
    return obj


def json_call(*args, expect_rc=0):
    rc, out, err = run(*args, "--json")
    check(rc == expect_rc, f"{args}: exit status {rc}, expected {expect_rc} (stderr: {err.strip()})")
    check(out.count("\n") == 1, f"{args}: --json must print exactly one line, got {out!r}")
    try:
        return strict_json(out)
    except ValueError as e:
        failures.append(f"{args}: output is not one strict JSON object: {e}: {out!r}")
        print(f"FAIL: {failures[-1]}")
        return {}


def all_finite(obj):
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(all_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(all_finite(v) for v in obj)
    return True


def fmt(v):
    return ",".join(repr(float(x)) for x in v)  # repr round-trips doubles


# --- help --------------------------------------------------------------------------------------
rc, out, err = run("--help")
check(rc == 0 and "kin" in out and "dyn" in out, "deltaplc --help lists kin and dyn")
for cmd in (["kin", "--help"], ["dyn", "--help"], ["help", "kin"]):
    rc, out, _ = run(*cmd)
    check(rc == 0 and "usage" in out, f"{cmd} prints usage")

# --- JSON shape and values at the thesis origin -------------------------------------------------
ik = json_call("kin", "ik", "0,0,0.7")
check(ik.get("ok") is True and ik.get("error") == "Ok", "ik at the origin is ok")
check(ik.get("command") == "kin ik", "ik command field")
theta = ik.get("theta_rad", [0, 0, 0])
check(len(theta) == 3 and max(theta) - min(theta) < 1e-15, "origin pose is symmetric")
check(0.0 < theta[0] < 0.5 * math.pi, "arm below the horizontal at the origin")

# --- round trips through the CLI -----------------------------------------------------------------
points = [(0.0, 0.0, 0.7), (0.15, 0.0, 0.75), (-0.15, 0.0, 0.75), (0.2, 0.2, 0.75),
          (-0.05, 0.2, 0.75), (0.05, -0.2, 0.75), (0.3, -0.1, 0.9), (-0.25, -0.25, 0.62)]
worst_pos = 0.0
for X in points:
    ik = json_call("kin", "ik", fmt(X))
    fk = json_call("kin", "fk", fmt(ik.get("theta_rad", [0, 0, 0])))
    back = fk.get("position_m", [math.inf] * 3)
    err = max(abs(a - b) for a, b in zip(back, X))
    worst_pos = max(worst_pos, err)
    check(err < 1e-9, f"fk(ik({X})) = {back}, error {err:.3e} m")
worst_q = 0.0
for q in [(0.2, 0.3, 0.4), (0.5, 0.1, -0.1), (0.0, 0.0, 0.0), (0.9, 0.8, 0.7)]:
    fk = json_call("kin", "fk", fmt(q))
    ik = json_call("kin", "ik", fmt(fk.get("position_m", [0, 0, 0])))
    err = max(abs(a - b) for a, b in zip(ik.get("theta_rad", [math.inf] * 3), q))
    worst_q = max(worst_q, err)
    check(err < 1e-9, f"ik(fk({q})) error {err:.3e} rad")
print(f"CLI round trips: worst position error {worst_pos:.3e} m, worst angle error {worst_q:.3e} rad")

# --json may also come first
rc, out, _ = run("--json", "kin", "ik", "0,0,0.7")
check(rc == 0 and strict_json(out)["theta_rad"] == theta, "deltaplc --json kin ik ...")

# three separate arguments and negative numbers without quoting
rc, out, _ = run("kin", "ik", "-0.15", "0", "0.75", "--json")
check(rc == 0 and strict_json(out)["ok"], "kin ik -0.15 0 0.75 (three arguments)")

# --- jacobian and dyn ------------------------------------------------------------------------------
jac = json_call("kin", "jacobian", "0.15,0,0.75")
check(len(jac.get("J_m_per_rad", [])) == 3 and all(len(r) == 3 for r in jac.get("J_m_per_rad", [])),
      "jacobian is 3x3")
check(0 < jac.get("parallel_measure", 0) <= 1 and 0 < jac.get("serial_measure", 0) <= 1,
      "singularity measures in (0, 1]")
check(all_finite(jac), "jacobian output finite")

d = json_call("dyn", "--q", "0.3,0.3,0.3", "--qd", "1,0,-1", "--qdd", "50,0,0", "--friction")
tau, parts = d.get("tau_Nm", []), [d.get(k, []) for k in ("inertial_Nm", "bias_Nm", "gravity_Nm", "friction_Nm")]
check(len(tau) == 3 and all(abs(tau[i] - sum(p[i] for p in parts)) < 1e-12 for i in range(3)),
      "dyn: tau is the sum of its parts")
check(d.get("friction") is True and d.get("friction_Nm", [0])[0] > 0, "dyn --friction adds friction")
d0 = json_call("dyn", "--q", "0.3,0.3,0.3", "--qd", "1,0,-1", "--qdd", "50,0,0")
check(d0.get("friction_Nm") == [0, 0, 0], "dyn without --friction has no friction")
# task space form with the platform motion the joint form reports: same torques
dt = json_call("dyn", "--x", fmt(d["position_m"]), "--xd", fmt(d["velocity_m_s"]),
               "--xdd", fmt(d["acceleration_m_s2"]), "--friction")
check(max(abs(a - b) for a, b in zip(dt.get("tau_Nm", [1e9] * 3), tau)) < 1e-9,
      "dyn: task-space form agrees with the joint-space form through the CLI")
ds = json_call("dyn", "--x", "0,0,0.7", "--simplified", "--params", "sim-plant")
check(ds.get("model") == "simplified" and ds.get("params") == "sim-plant", "dyn --simplified --params")
for ps in ("robot", "sim-controller", "sim-plant"):
    check(json_call("dyn", "--q", "0.2,0.2,0.2", "--params", ps).get("ok") is True, f"--params {ps}")

# --- error codes: exit 1, the code in the JSON, never NaN ------------------------------------------
for args, code in [(("kin", "ik", "2,0,0.7"), "Unreachable"),
                   (("kin", "jacobian", "0,0,3"), "Unreachable"),
                   (("kin", "ik", "nan,0,0.7"), "NotFinite"),
                   (("kin", "ik", "0,inf,0.7"), "NotFinite"),
                   (("kin", "fk", "nan,0,0"), "NotFinite"),
                   (("dyn", "--x", "1.5,0,0.7"), "Unreachable"),
                   (("dyn", "--q", "0,0,0", "--qd", "inf,0,0"), "NotFinite")]:
    o = json_call(*args, expect_rc=1)
    check(o.get("ok") is False and o.get("error") == code, f"{args}: error {o.get('error')}, expected {code}")
    check("tau_Nm" not in o and "message" in o, f"{args}: no results, a message on error")
    check(args[:2] != ("kin", "ik") or "theta_rad" not in o, f"{args}: no angles on error")
rc, out, err = run("kin", "ik", "2,0,0.7")
check(rc == 1 and out == "" and "Unreachable" in err, "text mode: unreachable -> stderr, exit 1")

# --- malformed command lines: exit 2, message on stderr, nothing on stdout --------------------------
for args in [("kin", "ik", "1,x,0.7"), ("kin", "ik", "1,0"), ("kin", "ik", "1,2,3,4"), ("kin", "ik"),
             ("kin", "ik", "1,,3"), ("kin", "ik", "1", "2"), ("kin", "fk", "a,b,c"), ("kin",),
             ("kin", "nope", "1,2,3"), ("nope",), (), ("kin", "ik", "0,0,0.7", "--bogus"),
             ("dyn",), ("dyn", "--q", "1,2"), ("dyn", "--q"), ("dyn", "--q", "0,0,0", "--params", "x"),
             ("dyn", "--q", "0,0,0", "--x", "0,0,0.7"), ("dyn", "--x", "0,0,0.7", "--qd", "1,1,1"),
             ("dyn", "--q", "0,0,0", "--q", "0,0,0"), ("dyn", "--q", "0,0,0", "stray"),
             ("kin", "ik", "0,0,0.7e"), ("kin", "ik", "0x,0,0.7"), ("--json",)]:
    for extra in ((), ("--json",)):
        rc, out, err = run(*args, *extra)
        check(rc == 2, f"{args + extra}: exit status {rc}, expected 2")
        check(out == "", f"{args + extra}: nothing on stdout, got {out!r}")
        check(err.strip() != "", f"{args + extra}: a message on stderr")

# --- issue 14: near-singular poses, every error code in --help, checked writes ----------------------
for args in (("dyn", "--x", "0,0,1.1432", "--xd", "1,0,0"), ("dyn", "--x", "0,0,1.1432"),
             ("dyn", "--q", "1.699,1.699,1.699")):
    o = json_call(*args, expect_rc=1)
    check(o.get("error") == "Singular" and "near-singular pose" in o.get("message", ""),
          f"{args}: the workspace boundary is near-singular ({o.get('error')}: {o.get('message')})")
    check("tau_Nm" not in o and o.get("serial_measure", 1) < 0.1, f"{args}: no torques, the measures reported")
    rc, out, err = run(*args)
    check(rc == 1 and out == "" and "near-singular pose" in err, f"{args} text mode: stderr, exit 1")
o = json_call("dyn", "--x", "0,0,0.7", "--xd", "1,0,0")
check(o.get("ok") is True and 0.1 < o.get("serial_measure", 0) <= 1, "dyn at the origin: ok, with its measures")
rc, out, _ = run("--help")
for code in ("Ok", "Unreachable", "NotFinite", "Singular", "WrongAssemblyMode", "BadInput", "PathUnreachable",
             "PathSingular", "Infeasible", "TableFull"):
    check(code in out, f"deltaplc --help lists the error code {code}")
for cmd in ("kin", "dyn"):
    rc, out, _ = run(cmd, "--help")
    check("WrongAssemblyMode" in out, f"deltaplc {cmd} --help lists WrongAssemblyMode")
for args in (("kin", "ik", "0,0,0.7"), ("kin", "ik", "0,0,0.7", "--json"), ("--help",), ("dyn", "--help"),
             ("plan", "--from", "0.15,0,0.75", "--to", "-0.15,0,0.75", "--height", "0.025")):
    with open("/dev/full", "w") as full:
        p = subprocess.run([EXE, *args], stdout=full, stderr=subprocess.PIPE, text=True, timeout=30)
    check(p.returncode == 4 and "cannot write to stdout: No space left on device" in p.stderr,
          f"{args} > /dev/full: exit 4 and the reason on stderr (got {p.returncode}: {p.stderr!r})")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all CLI checks passed")

#!/usr/bin/env python3
"""deltaplc-runtime headless: --io sim --clock simulated --run-for ... --auto prints a JSON summary
(exit 0, picks > 0, the fields the issue lists); a --pick the PLC refuses exits 3 with its ErrorID;
a malformed one exits 2 before anything runs."""
import json
import subprocess
import sys

EXE = sys.argv[1]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=50)
    return p.returncode, p.stdout, p.stderr


rc, out, err = run("--io", "sim", "--clock", "simulated", "--run-for", "20s", "--auto", "--pick", "0.15,0,0.75",
                   "--place", "-0.15,0,0.75", "--height", "0.025", "--period", "optimal", "--json")
check(rc == 0, f"normal run exits 0 (got {rc}: {err})")
d = json.loads(out)
check(d["application"] == "delta", "the default application is delta")
a = d["application_summary"]
for k in ("group_state", "phase", "picks_completed", "motion_cycles", "tracking_error_mm", "peak_torque_percent",
          "overruns", "faults"):
    check(k in a, f"field {k}")
check(a["picks_completed"] > 0, f"picks > 0 ({a['picks_completed']})")
check(a["motion_cycles"] >= 20000, "20 s of 1 ms cycles")
check(0 < a["tracking_error_mm"]["max"] < 20, f"tracking error bounded ({a['tracking_error_mm']})")
check(a["tracking_error_mm"]["mean"] <= a["tracking_error_mm"]["max"], "mean <= max")
check(0 < a["peak_torque_percent"] <= 150.0001, f"peak torque within the drive limit ({a['peak_torque_percent']})")
check(a["overruns"] == 0 and d["fault"] is None, "no overrun, no runtime fault")
check(a["faults"]["error_stops"] == 0, "no error stop")
check(a["host_step"] == "off" and not a["powered"], "controlled stop then power off at the end")
check(d["shutdown"]["controlled_stop"] == "done" and d["shutdown"]["outputs_safe"], "graceful shutdown")
check(d["wall_time_ns"] > 0, "wall time")

# Refused by the PLC (unreachable): exit 3, the ErrorID in the summary, the robot never moved.
rc, out, err = run("--run-for", "30s", "--auto", "--pick", "0.1,0,1.3", "--json")
check(rc == 3, f"unreachable --pick exits 3 (got {rc})")
a = json.loads(out)["application_summary"]
check(a["refused"] == "ErrTargetUnreachable", f"refused with ErrTargetUnreachable ({a['refused']})")
check(a["picks_completed"] == 0 and a["tracking_error_mm"]["samples"] == 0, "nothing moved in auto")

rc, out, err = run("--run-for", "30s", "--auto", "--pick", "nan,0,0.75", "--json")
check(rc == 3 and json.loads(out)["application_summary"]["refused"] == "ErrNotFinite", "NaN --pick: ErrNotFinite")
rc, out, err = run("--run-for", "30s", "--auto", "--height", "0.5", "--json")
check(rc == 3 and json.loads(out)["application_summary"]["refused"] == "ErrHeightOutOfRange", "--height 0.5 refused")

# Malformed: usage error before the runtime starts.
for bad in (["--pick", "0.1,0"], ["--pick", "a,b,c"], ["--period", "fast"], ["--friction", "maybe"]):
    rc, out, err = run("--run-for", "1s", "--auto", *bad)
    check(rc == 2 and out == "" and "deltaplc-runtime:" in err, f"{bad} exits 2 with a message (got {rc}: {err})")

# Real-time clock with the simulated robot (virtual commissioning): the plant follows the wall clock
# in the I/O task; 3 s are enough to enable the drives and start the reference search (the arms rise
# towards their negative limit switches: the platform moves up, z decreases). CI machines are shared
# and not real-time capable, so the watchdog is relaxed: this checks the plant's clock, not jitter
# (bench/runtime measures that).
rc, out, err = run("--io", "sim", "--clock", "realtime", "--run-for", "3s", "--auto", "--json",
                   "--watchdog", "100ms", "--overrun-limit", "0")
check(rc == 0, f"real-time run exits 0 (got {rc}: {err})")
d = json.loads(out)
a = d["application_summary"]
check(d["clock"] == "realtime" and d["realtime"]["plant_gaps_clamped"] == 0, "real-time clock, no plant gap")
check(2.5 < a["plant"]["time_s"] < 4.5, f"the plant follows the wall clock ({a['plant']['time_s']} s in a 3 s run)")
check(d["fault"] is None and a["faults"]["error_stops"] == 0, f"no fault in real time ({d['fault']}, {a['faults']})")
check(a["position_m"][2] < 0.695, f"homing moved the arms up (z {a['position_m'][2]})")
check(d["shutdown"]["controlled_stop"] == "done" and d["shutdown"]["outputs_safe"], "graceful real-time shutdown")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

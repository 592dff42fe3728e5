#!/usr/bin/env python3
"""deltaplc-runtime headless: --io sim --clock simulated --run-for ... --auto prints a JSON summary
(exit 0, round trips > 0, the fields the issue lists); a --pick the PLC's check refuses and a
malformed one exit 2 before anything runs."""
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
check(a["round_trips_completed"] == a["picks_completed"], "round trips are reported as such")
check(d["shutdown"]["controlled_stop"] == "done" and d["shutdown"]["outputs_safe"], "graceful shutdown")
check(d["wall_time_ns"] > 0, "wall time")

# Refused at start by the PLC's own check (F_CheckPickPlace, compiled ST), before homing: exit 2,
# the ErrorID named, no summary (issue 14: it used to be refused after ~12 s of homing, exit 3).
for bad, err_id in ((["--pick", "0.1,0,1.3"], "ErrTargetUnreachable"), (["--height", "0.5"], "ErrHeightOutOfRange")):
    rc, out, err = run("--run-for", "30s", "--auto", *bad, "--json")
    check(rc == 2 and out == "" and err_id in err, f"{bad} refused at start with {err_id} (got {rc}: {err})")
rc, out, err = run("--run-for", "30s", "--auto", "--pick", "nan,0,0.75", "--json")
check(rc == 2 and out == "" and "not a finite number" in err, f"NaN --pick refused at start ({rc}: {err})")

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

#!/usr/bin/env python3
"""`make run` (scripts/demo.sh): the robot paced to the wall clock with a status line until Ctrl-C.
Runs it twice against the build under test: with DEMO_SECONDS (stops by itself) and with SIGINT, as a
user's Ctrl-C; both must end with the controlled stop, drives disabled and the summary, exit 0."""
import os
import signal
import subprocess
import sys
import time

DEMO, BUILD = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def finished_cleanly(out, what):
    check("controlled stop done" in out, f"{what}: controlled stop reported")
    check("drives disabled" in out, f"{what}: drives disabled")
    check("MotionTask" in out and "robot:" in out, f"{what}: statistics and robot summary printed")
    lines = [l for l in out.splitlines() if l.startswith("[") and "round trips" in l]
    check(len(lines) >= 4, f"{what}: status lines every 250 ms ({len(lines)})")
    check(all("E-STOP" not in l for l in lines), f"{what}: no e-stop")


env = dict(os.environ, DEMO_SECONDS="2")
t0 = time.monotonic()
p = subprocess.run([DEMO, BUILD], capture_output=True, text=True, timeout=60, env=env)
wall = time.monotonic() - t0
check(p.returncode == 0, f"DEMO_SECONDS run exits 0 (got {p.returncode}: {p.stderr[-500:]})")
check(wall >= 1.9, f"paced to the wall clock: 2 s of robot time took {wall:.2f} s")
finished_cleanly(p.stdout + p.stderr, "DEMO_SECONDS=2")

env = dict(os.environ)
env.pop("DEMO_SECONDS", None)
p = subprocess.Popen([DEMO, BUILD], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
time.sleep(2.0)
p.send_signal(signal.SIGINT)  # what Ctrl-C sends to the foreground process
try:
    out, _ = p.communicate(timeout=30)
except subprocess.TimeoutExpired:
    p.kill()
    out, _ = p.communicate()
    check(False, "SIGINT ends the demo within 30 s")
check(p.returncode == 0, f"Ctrl-C exits 0 (got {p.returncode})")
finished_cleanly(out, "Ctrl-C")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

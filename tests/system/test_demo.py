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

# Issue 14: the first `make run` on a fresh clone builds only what it runs — the runtime and its
# dependencies, not every test and benchmark (`make -n` prints the recipe without running it).
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(DEMO)))
dry = subprocess.run(["make", "-n", "-C", ROOT, "run", f"BUILD={BUILD}"], capture_output=True, text=True, timeout=60)
builds = [l for l in dry.stdout.splitlines() if "cmake --build" in l]
check(dry.returncode == 0 and len(builds) == 1 and builds[0].rstrip().endswith("--target deltaplc-runtime"),
      f"make run builds the target deltaplc-runtime only ({builds})")
n_run = subprocess.run(["ninja", "-C", BUILD, "-t", "commands", "deltaplc-runtime"], capture_output=True, text=True)
n_all = subprocess.run(["ninja", "-C", BUILD, "-t", "commands", "all"], capture_output=True, text=True)
if n_run.returncode == 0 and n_all.returncode == 0:  # a Ninja build (CI's); the Makefile generator has no -t
    a, b = len(n_run.stdout.splitlines()), len(n_all.stdout.splitlines())
    print(f"make run builds {a} of the {b} build commands")
    check(a < 0.5 * b, f"the runtime needs far fewer build commands than everything ({a} of {b})")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

#!/usr/bin/env python3
"""SocketCAN in a real kernel: boots user-mode Linux (Debian's user-mode-linux, the host's file system
as root) once, runs the scenarios of guest.sh in it (runtime and drive simulator as two processes on
vcan0, candump captures, python-canopen cross-checks), then checks what they wrote.

usage: uml_test.py BUILD_DIR [--scenarios a,b,...] [--out DIR] [--timeout S]"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
ALL = "robot,heartbeat,drivefault,rpdoloss,masterloss,garbage,linkdown,pymaster,pyslaves"
FAILS = []


def check(cond, what):
    print(("  ok   " if cond else "  FAIL ") + what, flush=True)
    if not cond:
        FAILS.append(what)
    return cond


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        check(False, f"{path}: {e}")
        return None


def rc_of(d):
    try:
        rc, ms = open(os.path.join(d, "rc")).read().split()
        return int(rc), int(ms)
    except (OSError, ValueError):
        return None, None


LINE = re.compile(r"^\((\d+\.\d+)\)\s+\S+\s+([0-9A-Fa-f]+)#(R|[0-9A-Fa-f]*)")


def capture(path):
    frames = []
    for line in open(path):
        m = LINE.match(line)
        if m:
            data = m.group(3)
            frames.append((float(m.group(1)), int(m.group(2), 16), len(m.group(2)) > 3,
                           0 if data == "R" else len(data) // 2, data))
    return frames


def rt_summary(d, scenario):
    rc, ms = rc_of(d)
    print(f"{scenario}: runtime exit {rc}, {ms} ms wall in the VM", flush=True)
    j = load(os.path.join(d, "rt.json"))
    if j is None:
        print(open(os.path.join(d, "rt.err")).read()[-2000:] if os.path.exists(os.path.join(d, "rt.err")) else "")
        return None
    return j["application_summary"]


def check_robot(d):
    a = rt_summary(d, "robot")
    if a is None:
        return
    bus = a["bus"]
    check(a["picks_completed"] == 10, f"10 pick-and-place round trips over the bus (got {a['picks_completed']})")
    check(a["faults"]["error_stops"] == 0 and not a["command_errors"], f"no error stop, no command error ({a['faults']})")
    check(a["group_state"] == "GroupDisabled" and a["host_step"] == "off", f"stopped and powered off ({a['group_state']}, {a['host_step']})")
    t = bus["transport"]
    check(bus["malformed"] == 0 and bus["unknown_cob_id"] == 0 and bus["error_frames"] == 0, "no malformed / unknown / error frames at the master")
    check(t["rx_dropped"] == 0 and t["send_errors"] == 0, f"no frame dropped or refused ({t})")
    for n in bus["nodes"]:
        check(n["phase"] == "operational" and n["mode_confirmed"] and n["comm_faults_raised"] == 0,
              f"node {n['id']}: operational, 0x6061 = 10 confirmed, no communication fault")
    sim = load(os.path.join(d, "sim.json"))
    if sim:
        check(sim["syncs"] == bus["syncs"], f"the drive simulator saw every SYNC ({sim['syncs']} of {bus['syncs']})")
        check(sim["transport"]["rx_dropped"] == 0, "the drive simulator dropped nothing")
        check(all(n["rpdo_timeouts"] == 0 and n["sync_timeouts"] == 0 for n in sim["nodes"]),
              "no drive saw a communication loss (lock-stepped SYNC: 0x1006 = 0, no SYNC timeout)")
    frames = capture(os.path.join(d, "candump.log"))
    drops = open(os.path.join(d, "candump.log.err")).read() if os.path.exists(os.path.join(d, "candump.log.err")) else ""
    check("DROPCOUNT" not in drops and "DROPCOUNT" not in open(os.path.join(d, "candump.log")).read(), "candump lost no frame")
    allowed = {0x000, 0x080}
    for n in (1, 2, 3):
        allowed |= {0x80 + n, 0x180 + n, 0x280 + n, 0x380 + n, 0x480 + n, 0x200 + n, 0x300 + n, 0x580 + n, 0x600 + n, 0x700 + n}
    ids = {f[1] for f in frames if not f[2]}
    check(all(not f[2] for f in frames), "no error frames (or 29-bit frames) in the capture")
    check(ids <= allowed, f"only the COB-IDs of the configured connection set ({sorted(hex(i) for i in ids - allowed)} extra)")
    syncs = [i for i, f in enumerate(frames) if f[1] == 0x080]
    check(len(syncs) == bus["syncs"], f"capture holds every SYNC ({len(syncs)} of {bus['syncs']})")
    check(all(frames[i][3] == 0 for i in syncs), "SYNC frames carry no data (no counter configured)")
    # Every SYNC answered by all three drives' synchronous TPDO (the default compact mapping: TPDO1
    # statusword/position/torque, no TPDO2) before the next SYNC.
    want = {0x181, 0x182, 0x183}
    check(not any(f[1] in (0x281, 0x282, 0x283) for f in frames), "no TPDO2 on the bus (compact mapping)")
    unanswered = 0
    # The last two: the runtime's shutdown writes the safe outputs once more right after its last
    # cycle (RPDOs + SYNC without a read in between).
    for k, i in enumerate(syncs[:-2]):
        end = syncs[k + 1]
        got = {f[1] for f in frames[i + 1:end] if f[1] in want}
        # a drive missing; not: two answers in one interval (the late one of a lock-step timeout
        # and the next, which the count per COB-ID below still checks)
        if got != want:
            unanswered += 1
    counts = {i: sum(1 for f in frames if f[1] == i) for i in want}
    check(all(c == len(syncs) for c in counts.values()), f"every SYNC answered by TPDO1 of all three drives ({counts}, {len(syncs)} SYNCs)")
    # Before the next SYNC, unless the master's lock-step wait timed out (a VM stall over 200 ms).
    check(unanswered <= bus["lockstep_timeouts"], f"answers before the next SYNC ({unanswered} late, {bus['lockstep_timeouts']} lock-step timeouts)")
    # SYNC period: one SYNC per MotionTask cycle (task time 1 ms; on the simulated clock the bus is
    # lock-stepped, so wall-clock intervals in the VM say nothing about the period).
    check(abs(bus["syncs"] - a["motion_cycles"]) <= 2, f"one SYNC per 1 ms task cycle ({bus['syncs']} SYNCs, {a['motion_cycles']} cycles)")
    # Bus load at 1 Mbit/s if these frames per cycle came every 1 ms (47 + 8·DLC bits, no stuffing).
    cyc = frames[syncs[0]:syncs[-1]] if len(syncs) > 1 else []
    bits = sum(47 + 8 * f[3] for f in cyc)
    load_pct = 100.0 * bits / (1000.0 * (len(syncs) - 1)) if len(syncs) > 1 else 0.0
    check(0 < load_pct <= 70.0, f"bus load at 1 kHz, 1 Mbit/s of the default mapping <= 70 %: {load_pct:.1f} % "
          f"({bits / max(len(syncs) - 1, 1):.0f} bits per cycle)")
    with open(os.path.join(d, "busload.json"), "w") as f:
        json.dump({"bus_load_percent_1khz_1mbit": load_pct, "bits_per_cycle": bits / max(len(syncs) - 1, 1)}, f)


def first_error_t(a):
    return min((c["t_s"] for c in a["command_errors"]), default=None)


# A node whose TPDOs stop leaves its last position standing while the arm moves: the PLC's standing-count check
# (ErrEncoderImplausible, issue 14) may stop before the bus supervision does; stale=True accepts either.
def drive_fault_stop(a, what="GroupErrorStop, ErrDriveFault", stale=False):
    ids = ("ErrDriveFault", "ErrEncoderImplausible") if stale else ("ErrDriveFault",)
    return check(a["group_state"] == "GroupErrorStop" and a["error_id"] in ids, f"{what} ({a['group_state']}, {a['error_id']})")


def check_heartbeat(d):
    a = rt_summary(d, "heartbeat")
    if a is None:
        return
    n2 = a["bus"]["nodes"][1]
    drive_fault_stop(a, "GroupErrorStop, ErrDriveFault or ErrEncoderImplausible", stale=True)
    check(n2["comm_fault"] == 0x8130, f"node 2 raised 0x8130 heartbeat error (got {n2['comm_fault']:#x})")
    t = first_error_t(a)
    check(t is not None and 1.2 <= t <= 1.2 + 0.200 + 0.050 + 0.005,
          f"error stop within the 200 ms consumer time (+ one 50 ms heartbeat period) of the loss at 1.2 s (at {t} s)")


def drive_reported(d, scenario, node, code, t0, t1, what):
    """A fault the drive itself reports (statusword + EMCY), not the master: error stop in [t0, t1] s."""
    a = rt_summary(d, scenario)
    if a is None:
        return None
    n = a["bus"]["nodes"][node - 1]
    drive_fault_stop(a)
    check(n["last_emcy"] == code and n["comm_fault"] == 0, f"EMCY {code:#06x} from node {node}, no master-side fault ({n['last_emcy']:#x}, {n['comm_fault']:#x})")
    t = first_error_t(a)
    check(t is not None and t0 <= t <= t1, f"error stop within {what} (at {t} s)")
    check(n["emcy_count"] >= 1, f"EMCY received ({n['emcy_count']})")
    return a


def check_drivefault(d):
    drive_reported(d, "drivefault", 1, 0x2310, 1.2, 1.2 + 0.005, "5 ms of the drive fault at 1.2 s")


def check_rpdoloss(d):
    # drive 2 faulted itself: RPDO timeout
    if drive_reported(d, "rpdoloss", 2, 0x8250, 1.2 + 0.010, 1.2 + 0.010 + 0.005, "the 10 ms RPDO deadline (+ 5 ms) of the loss at 1.2 s") is None:
        return
    sim = load(os.path.join(d, "sim.json"))
    if sim:
        check([n["rpdo_timeouts"] for n in sim["nodes"]] == [0, 1, 0], f"only drive 2 detected the loss ({[n['rpdo_timeouts'] for n in sim['nodes']]})")


def check_masterloss(d):
    rc, _ = rc_of(d)
    print(f"masterloss: runtime exit {rc} (SIGKILL)", flush=True)
    check(rc == 137, f"the runtime was killed (exit {rc})")
    sim = load(os.path.join(d, "sim.json"))
    frames = capture(os.path.join(d, "candump.log"))
    syncs = [f[0] for f in frames if f[1] == 0x080]
    # The kill's silence is detected, and no SYNC loss without a silence: at most one more detection per
    # gap over 150 ms before the kill (a VM whose CPU is stolen can hold the real-time task that long).
    # Such a stall need not be detected: the whole user-mode kernel stalls with it, and whether the
    # simulator or the runtime runs first when it resumes decides whether the drive saw the silence.
    gaps = [b - a for a, b in zip(syncs, syncs[1:])]
    lo, hi = 1, 1 + sum(g > 0.15 for g in gaps)
    if sim:
        got = [n["sync_timeouts"] for n in sim["nodes"]]
        check(sim["syncs"] > 100 and all(lo <= n <= hi for n in got) and all(n["nmt"] == "operational" for n in sim["nodes"]),
              f"every drive detected the SYNC loss, none without a silence ({got}, {lo}..{hi} expected; {sim['syncs']} SYNCs, "
              f"longest gap before the kill {max(gaps, default=0):.3f} s)")
    emcy = {f[1]: f[0] for f in frames if f[1] in (0x081, 0x082, 0x083) and f[4].upper().startswith("008111")}
    check(bool(syncs) and sorted(emcy) == [0x081, 0x082, 0x083], f"EMCY 0x8100 (error register 0x11) from all three drives ({sorted(hex(i) for i in emcy)})")
    if syncs and emcy and sim:
        late = [round(t - syncs[-1], 3) for t in emcy.values()]
        # never before the drive simulator's 200 ms timeout; after it, within its 5 ms poll plus the
        # longest time the simulator went unscheduled (it reports that gap) and 50 ms of slack
        stall = sim.get("longest_tick_gap_s", 0.0)
        check(all(0.2 <= x <= 0.2 + 0.055 + stall for x in late),
              f"EMCYs 200 ms after the last SYNC (after {late} s; the simulator's longest stall {stall:.3f} s)")


def check_garbage(d):
    a = rt_summary(d, "garbage")
    if a is None:
        return
    b = a["bus"]
    check(a["faults"]["error_stops"] == 0 and not a["command_errors"], "garbage does not stop the robot")
    check(b["unknown_cob_id"] >= 100 and b["malformed"] >= 100, f"garbage counted (unknown COB-ID {b['unknown_cob_id']}, malformed {b['malformed']})")
    check(all(n["comm_fault"] == 0 for n in b["nodes"]), "no node faulted by the garbage")


def check_linkdown(d):
    a = rt_summary(d, "linkdown")
    if a is None:
        return
    b = a["bus"]
    drive_fault_stop(a, "interface down: GroupErrorStop", stale=True)
    check(all(n["comm_fault"] == 0x8140 for n in b["nodes"]), f"every node raised 0x8140 ({[hex(n['comm_fault']) for n in b['nodes']]})")
    check(b["transport"]["send_errors"] > 0, f"sends refused while down ({b['transport']['send_errors']})")


def check_pymaster(d):
    rc, ms = rc_of(d)
    out = open(os.path.join(d, "out.txt")).read() if os.path.exists(os.path.join(d, "out.txt")) else ""
    print(out[-3000:])
    check(rc == 0 and "PYMASTER-OK" in out, f"python-canopen as master of the drive simulator (exit {rc}, {ms} ms)")


def check_pyslaves(d):
    a = rt_summary(d, "pyslaves")
    out = open(os.path.join(d, "slaves.txt")).read() if os.path.exists(os.path.join(d, "slaves.txt")) else ""
    print(out[-3000:])
    if a is None:
        return
    b = a["bus"]
    for n in b["nodes"]:
        check(n["phase"] == "operational" and n["mode_confirmed"] and n["comm_fault"] == 0 and n["tpdo_received"] > 0,
              f"our master configured and runs python-canopen LocalNode {n['id']} ({n['phase']}, TPDOs {n['tpdo_received']})")
    check("PYSLAVES-OK" in out, "the LocalNodes saw their PDO mapping and the RPDOs")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--scenarios", default=ALL)
    ap.add_argument("--out", default=None)
    ap.add_argument("--timeout", type=float, default=600)
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    out = os.path.abspath(args.out or os.path.join(build, "tests", "canopen", "uml"))
    uml = shutil.which("linux.uml") or "/usr/bin/linux.uml"
    if not os.path.exists(uml):
        print("uml_test: linux.uml not found: run scripts/install-deps.sh (user-mode-linux)")
        return 1
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    py = os.path.join(build, "venv", "bin", "python")
    cmd = [uml, "mem=768M", "rootfstype=hostfs", "rw", f"init={HERE}/guest.sh", "quiet", "con=null", "con0=fd:0,fd:1",
           f"DELTAPLC_BUILD={build}", f"DELTAPLC_SRC={SRC}", f"DELTAPLC_OUT={out}", f"DELTAPLC_PY={py}",
           f"DELTAPLC_SCENARIOS={args.scenarios}"]
    t0 = time.time()
    with open(os.path.join(out, "console.log"), "w") as log:
        p = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, timeout=args.timeout, cwd="/")
    console = open(os.path.join(out, "console.log"), errors="replace").read()
    print(f"uml: exit {p.returncode}, {time.time() - t0:.1f} s wall (boot and every scenario)")
    if not check("DELTAPLC-UML-DONE" in console, "the VM ran every scenario"):
        print(console[-3000:])
    for line in console.splitlines():
        if line.startswith("DELTAPLC-UML:") and "scenario" not in line:
            check(False, line)
    for s in args.scenarios.split(","):
        globals()["check_" + s](os.path.join(out, s))
    print("uml_test: " + ("all checks passed" if not FAILS else f"{len(FAILS)} check(s) failed"))
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())

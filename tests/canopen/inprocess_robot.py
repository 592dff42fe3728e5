#!/usr/bin/env python3
"""The whole robot over the CANopen stack in one process (--io canopen-sim: master, in-process bus,
drive simulator) against the in-process plant (--io sim): power-up, homing, 10 pick-and-place
cycles, stop. The PLC must see the same numbers through the bus, so the runs must agree exactly."""
import json
import subprocess
import sys

RT = sys.argv[1]
ARGS = ["--run-for", "20s", "--auto", "--cycles", "10", "--json"]


def run(io, *extra):
    p = subprocess.run([RT, "--io", io] + ARGS + list(extra), capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, (io, p.returncode, p.stderr)
    return json.loads(p.stdout)["application_summary"]


bus, sim = run("canopen-sim"), run("sim")
for k in ["picks_completed", "time_to_ready_s", "stroke_time_s", "motion_cycles", "error_id",
          "commanded_position_m", "group_state", "command_errors"]:
    assert bus[k] == sim[k], (k, bus[k], sim[k])
assert bus["picks_completed"] == 10, bus["picks_completed"]
assert bus["faults"]["error_stops"] == 0 and bus["faults"]["command_errors"] == 0, bus["faults"]
b = bus["bus"]
assert b["malformed"] == 0 and b["unknown_cob_id"] == 0 and b["lockstep_timeouts"] == 0, b
assert b["transport"]["send_errors"] == 0 and b["transport"]["rx_dropped"] == 0, b
for n in b["nodes"]:
    assert n["phase"] == "operational" and n["mode_confirmed"] and n["comm_fault"] == 0, n
    # two synchronous TPDOs per SYNC answered (the first SYNC went out before the mode check)
    assert n["tpdo_received"] >= 2 * (b["syncs"] - 1), (n, b["syncs"])
# The compact mapping (one TPDO per drive and SYNC, velocity derived from 0x6064 by the master):
# not bit-identical (the velocity is a 1 ms instead of a 125 us difference), but the same sequence.
c = run("canopen-sim", "--can-mapping", "compact")
assert c["picks_completed"] == 10 and c["faults"]["error_stops"] == 0 and not c["command_errors"], c
assert abs(c["time_to_ready_s"] - sim["time_to_ready_s"]) < 0.05, (c["time_to_ready_s"], sim["time_to_ready_s"])
assert all(n["tpdo_received"] < 1.2 * c["bus"]["syncs"] + 100 for n in c["bus"]["nodes"]), "TPDO2 must not be configured"
print("ok: ready at %.3f s, %d picks, %d SYNCs, identical to --io sim" % (bus["time_to_ready_s"], bus["picks_completed"], b["syncs"]))

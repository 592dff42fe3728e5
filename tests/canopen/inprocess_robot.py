#!/usr/bin/env python3
"""The whole robot over the CANopen stack in one process (--io canopen-sim: master, in-process bus,
drive simulator) against the in-process plant (--io sim): power-up, homing, 10 pick-and-place
cycles, stop. With --can-mapping full (0x606C in TPDO2) the PLC sees the same numbers through the
bus, so the runs must agree exactly; the default compact mapping (one TPDO per drive and SYNC, the
master derives the velocity from 0x6064) runs the same sequence with its own tracking cost."""
import json
import subprocess
import sys

RT = sys.argv[1]
ARGS = ["--run-for", "20s", "--auto", "--cycles", "10", "--json"]


def run(io, *extra):
    p = subprocess.run([RT, "--io", io] + ARGS + list(extra), capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, (io, p.returncode, p.stderr)
    return json.loads(p.stdout)["application_summary"]


def bus_clean(s, tpdos_per_sync):
    assert s["picks_completed"] == 10, s["picks_completed"]
    assert s["faults"]["error_stops"] == 0 and s["faults"]["command_errors"] == 0, s["faults"]
    b = s["bus"]
    assert b["malformed"] == 0 and b["unknown_cob_id"] == 0 and b["lockstep_timeouts"] == 0, b
    assert b["transport"]["send_errors"] == 0 and b["transport"]["rx_dropped"] == 0, b
    for n in b["nodes"]:
        assert n["phase"] == "operational" and n["mode_confirmed"] and n["comm_fault"] == 0, n
        # every SYNC answered (the first went out before the mode check); the on-change TPDOs
        # (inputs, probe) add a few, but never another synchronous one per SYNC
        assert tpdos_per_sync * (b["syncs"] - 1) <= n["tpdo_received"] < (tpdos_per_sync + 0.2) * b["syncs"] + 100, (n, b["syncs"])
    return b


sim, full, compact = run("sim"), run("canopen-sim", "--can-mapping", "full"), run("canopen-sim")
for k in ["picks_completed", "time_to_ready_s", "stroke_time_s", "motion_cycles", "error_id",
          "commanded_position_m", "group_state", "command_errors", "tracking_error_mm"]:
    assert full[k] == sim[k], (k, full[k], sim[k])
b = bus_clean(full, 2)
bus_clean(compact, 1)
assert compact["tracking_error_mm"]["samples"] == sim["tracking_error_mm"]["samples"] > 1000, compact["tracking_error_mm"]
# The derived velocity is a 1 ms instead of the drive's 125 us difference: measured 0.96 vs 0.80 mm
# max, 0.204 vs 0.194 mm mean (the same as the PLC's own VelFromPosition). Bound it with margin.
ct, st = compact["tracking_error_mm"], sim["tracking_error_mm"]
assert ct["max"] <= 1.3 * st["max"] and ct["mean"] <= 1.1 * st["mean"], (ct, st)
assert abs(compact["time_to_ready_s"] - sim["time_to_ready_s"]) < 0.05, (compact["time_to_ready_s"], sim["time_to_ready_s"])
print("ok: full mapping identical to --io sim (ready at %.3f s, %d picks, %d SYNCs, tracking max %.3f mm); "
      "compact (default) tracking max %.3f mean %.3f mm vs %.3f / %.3f" %
      (full["time_to_ready_s"], full["picks_completed"], b["syncs"], st["max"], ct["max"], ct["mean"], st["max"], st["mean"]))

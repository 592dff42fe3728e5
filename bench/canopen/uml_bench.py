#!/usr/bin/env python3
"""bench_canopen_bus: boots user-mode Linux once (vcan0, hostfs root), runs guest_bench.sh — the
master on the real-time clock for DELTAPLC_CAN_BENCH_CYCLES (default 10000) cycles of 1 ms with the
SYNC from the task and from CAN_BCM, each against the drive simulator in its own process, and
cyclictest for as many loops — and writes Google Benchmark JSON for bench/run_all.py: SYNC period
jitter |Δt − 1 ms| and SYNC → last synchronous TPDO (p50/p99/max, µs, kernel receive timestamps),
cyclictest's latency in the same kernel, their ratios, and the bus load at 1 Mbit/s of the default
(compact) mapping (goal ≤ 70 %) and, for comparison, of the full one.
usage: uml_bench.py BUILD [--benchmark_out=FILE]"""
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    build = os.path.abspath(sys.argv[1])
    out_file = None
    for a in sys.argv[2:]:
        if a.startswith("--benchmark_out="):
            out_file = a.split("=", 1)[1]
    cycles = int(os.environ.get("DELTAPLC_CAN_BENCH_CYCLES", "10000"))
    out = os.path.join(build, "bench", "canopen-uml")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    uml = shutil.which("linux.uml") or "/usr/bin/linux.uml"
    cmd = [uml, "mem=768M", "rootfstype=hostfs", "rw", f"init={HERE}/guest_bench.sh", "quiet", "con=null", "con0=fd:0,fd:1",
           f"DELTAPLC_BUILD={build}", f"DELTAPLC_OUT={out}", f"DELTAPLC_CYCLES={cycles}"]
    t0 = time.time()
    with open(os.path.join(out, "console.log"), "w") as log:
        subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, timeout=1800, cwd="/")
    rows = [json.loads(l) for l in open(os.path.join(out, "bench.jsonl")) if l.strip()]
    res = {r.get("mode", "cyclictest"): r for r in rows}
    ct = res["cyclictest"]["cyclictest"]
    print(f"bench_canopen_bus: {time.time() - t0:.0f} s in user-mode Linux, {cycles} cycles per mode")
    bench = []

    def add(name, value, unit="us"):
        # one measurement of N cycles, reported as the median of one repetition (what run_all.py reads)
        bench.append({"name": name + "_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
                      "repetitions": 1, "threads": 1, "iterations": 1, "real_time": value, "cpu_time": value, "time_unit": unit})
        print(f"  {name:40s} {value:10.1f} {unit}")

    for mode in ("task", "bcm"):
        r = res.get(mode, {"error": "no result: " + json.dumps(rows)[:300]})
        if "error" in r:
            print(f"  {mode}: {r['error']}")
            continue
        m = mode.capitalize()
        for k in ("p50", "p99", "max"):
            add(f"BM_CanSyncJitter{m}_{k}", r["sync_jitter"][k + "_us"])
        for k in ("p50", "p99", "max"):
            add(f"BM_CanSyncToLastTpdo{m}_{k}", r["sync_to_last_tpdo"][k + "_us"])
        # Bus load in % expressed as ns so run_all's GOALS (ns per iteration) can hold it: 70 % → 70.
        add(f"BM_CanBusLoad1kHz{m}_percent", r["bus_load_percent_1mbit"], "ns")
        print(f"  {mode}: {r['syncs']} SYNCs, {r['unanswered_syncs']} not fully answered, task overruns {r['task_overruns']}, "
              f"SCHED_FIFO {r['sched_fifo']}")
    if "full" in res and "bus_load_percent_1mbit" in res["full"]:  # informational: not the default
        add("BM_CanBusLoad1kHzFull_percent", res["full"]["bus_load_percent_1mbit"], "ns")
    for k in ("p50", "p99", "max"):
        add(f"BM_CyclictestUml_{k}", ct[k + "_us"])
    for mode in ("task", "bcm"):
        if "sync_jitter" in res[mode] and ct["p99_us"] > 0:
            print(f"  ratio {mode} SYNC jitter / cyclictest: p99 {res[mode]['sync_jitter']['p99_us'] / ct['p99_us']:.2f}, "
                  f"max {res[mode]['sync_jitter']['max_us'] / max(ct['max_us'], 1):.2f}")
    if out_file:
        with open(out_file, "w") as f:
            json.dump({"context": {"executable": "bench_canopen_bus", "deltaplc_canopen": res,
                                   "note": "user-mode Linux on a shared host: absolute times are the VM's; compare ratios"},
                       "benchmarks": bench}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Runs every benchmark of the project (the list CMake wrote to build/bench/benchmarks.txt), merges
their Google Benchmark JSON into build/bench/results.json and prints the medians and the ratios the
issues set goals for. Ratios compare benchmarks measured in the same run (this machine is shared).
Exit status 1 when a goal is missed, a declared goal could not be measured (its benchmark is
missing) or a benchmark failed; results.json is written in every case, with each goal's verdict."""
import json
import os
import subprocess
import sys

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
OUT_DIR = os.path.join(BUILD, "bench")
REPS = os.environ.get("DELTAPLC_BENCH_REPETITIONS", "5")

# (numerator, denominator, goal): the ratio of median real times must stay at or below the goal.
RATIOS = [
    ("BM_Solve3_Stc", "BM_Solve3_Hand", 1.1),
    # issue 3: the compiled ST library vs the Eigen reference (bench/st_lib, same ring of inputs)
    ("BM_St_IK", "BM_RefSt_IK", 1.2),
    ("BM_St_FK", "BM_RefSt_FK", 1.2),
    ("BM_St_Jacobian", "BM_RefSt_Jacobian", 1.2),
    ("BM_St_JointDynamics", "BM_RefSt_JointDynamics", 1.2),
    ("BM_St_TaskDynamics", "BM_RefSt_TaskDynamics", 1.2),
    # issue 4: one time-optimal plan (path 1, a = 0.125, friction) within 0.1 ms of CPU, measured
    # against a 100 us busy wait on the CPU clock in the same run (bench/st_lib_planning)
    ("BM_Plan_TimeOptimal_Friction", "BM_Plan_Budget100us", 1.0),
    # issue 6: release jitter of the runtime's 1 ms task vs cyclictest run the same way (bench/runtime)
    ("BM_RuntimeJitter1ms_p99", "BM_CyclictestJitter1ms_p99", 1.2),
    ("BM_RuntimeJitter1ms_max", "BM_CyclictestJitter1ms_max", 1.2),
    # issue 14: the plant (DeltaRobot, RK4 125 us) >= 20x faster than MuJoCo (PyPI wheel's C library) on the
    # same Delta robot at equal or better accuracy, per simulated ms (bench/mujoco)
    ("BM_DeltaPlant_SimMs", "BM_MuJoCo_SimMs", 0.05),
    # issue 15: the motion task with the LCM bridge at 1 kHz + gateway + browser vs without (bench/hmi)
    ("BM_HmiMotionExecP99_WithHmi", "BM_HmiMotionExecP99_NoHmi", 1.05),
    ("BM_HmiMotionJitterP99_WithHmi", "BM_HmiMotionJitterP99_NoHmi", 1.05),
    # issue 10: CANopen SYNC period jitter (task / CAN_BCM) vs cyclictest in the same user-mode Linux
    ("BM_CanSyncJitterTask_p99", "BM_CyclictestUml_p99", 1.2),
    ("BM_CanSyncJitterBcm_p99", "BM_CyclictestUml_p99", 1.2),
    # issue 14: stc's checker scales linearly: twice the CASE labels / unused variables, about twice the
    # time (quadratic would be 4) (bench/codegen)
    ("BM_StcCaseLabels/50000", "BM_StcCaseLabels/25000", 3.0),
    ("BM_StcUnusedVariables/100000", "BM_StcUnusedVariables/50000", 3.0),
]

# (benchmark, goal in ns of CPU time per iteration): absolute goals the issues set.
GOALS = [
    # issue 5: one CTC cycle with trajectory sampling (bench/st_lib_control or bench/closed_loop)
    ("BM_CtcCycle", 2000.0),
    # (issue 5's >= 500x real time for BM_ClosedLoop1ms / BM_RuntimeClosedLoop1ms is withdrawn by issue 14:
    # RK4 at 125 us stays; what counts is the plant against MuJoCo, the ratio above. Both are still
    # measured and reported.)
    # issue 6: the motion program's full scan (I/O, FK, trajectory, CTC, safety) in auto mode (bench/plc)
    ("BM_PlcMotionScan", 5000.0),
    # issue 15 (bench/hmi): status at 1 kHz for 60 s, none lost (a count), runtime -> browser p99 <= 50 ms
    ("BM_HmiStatusLost", 0.0),
    ("BM_HmiLatencyP99", 50e6),
    # issue 10: bus load of the default (compact) PDO mapping at 1 kHz with three drives, % of 1 Mbit/s
    # (the value is stored as "ns": 70 % -> 70), from the capture of bench/canopen
    ("BM_CanBusLoad1kHzTask_percent", 70.0),
    # issue 12: one torque-rate limited spline plan (FB_SplineTimeScaling, path 1) within 5 ms of CPU
    ("BM_Plan_Spline", 5.0e6),
]
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def main() -> int:
    with open(os.path.join(OUT_DIR, "benchmarks.txt")) as f:
        exes = [line.strip() for line in f if line.strip()]
    merged = None
    failed = []  # benchmark executables that failed: the others still run and are reported
    for exe in exes:
        name = os.path.basename(exe)
        out = os.path.join(OUT_DIR, name + ".json")
        print(f"== {name}", flush=True)
        cmd = [exe, f"--benchmark_out={out}", "--benchmark_out_format=json",
               f"--benchmark_repetitions={REPS}", "--benchmark_report_aggregates_only=true"]
        rc = subprocess.run(cmd).returncode
        if rc != 0:
            print(f"{name} FAILED with status {rc}")
            failed.append(name)
            continue
        with open(out) as f:
            data = json.load(f)
        if merged is None:
            merged = data
        else:
            merged["benchmarks"].extend(data["benchmarks"])
    if merged is None:
        merged = {"context": {}, "benchmarks": []}
    medians = {}
    for b in merged["benchmarks"]:  # one repetition has no aggregates: its single run is the median
        if b.get("run_type", "iteration") == "iteration":
            medians.setdefault(b.get("run_name", b["name"]), b)
    for b in merged["benchmarks"]:
        if b.get("aggregate_name") == "median":
            medians[b["run_name"]] = b
    summary = []
    for num, den, goal in RATIOS:
        if num in medians and den in medians:
            r = medians[num]["cpu_time"] / medians[den]["cpu_time"]  # CPU time: robust to a loaded machine
            verdict = "ok" if r <= goal else "ABOVE GOAL"
            summary.append({"ratio": f"{num}/{den}", "value": r, "goal": goal, "verdict": verdict})
            print(f"ratio {num} / {den} = {r:.3f} (goal <= {goal}) {verdict}")
        else:
            summary.append({"ratio": f"{num}/{den}", "value": None, "goal": goal, "verdict": "NOT MEASURED"})
            print(f"ratio {num} / {den} (goal <= {goal}) NOT MEASURED: benchmark missing")
    for name, goal_ns in GOALS:
        # a benchmark that times only part of its loop (UseManualTime) is judged on that manual time
        manual = name + "/manual_time"
        if name in medians or manual in medians:
            b = medians.get(name) or medians[manual]
            t = b["real_time"] if b is medians.get(manual) else b["cpu_time"]
            v = t * UNIT_NS[b.get("time_unit", "ns")]
            verdict = "ok" if v <= goal_ns else "ABOVE GOAL"
            summary.append({"benchmark": name, "value_ns": v, "goal_ns": goal_ns, "verdict": verdict})
            print(f"{name} = {v:.0f} ns CPU (goal <= {goal_ns:.0f} ns) {verdict}")
        else:
            summary.append({"benchmark": name, "value_ns": None, "goal_ns": goal_ns, "verdict": "NOT MEASURED"})
            print(f"{name} (goal <= {goal_ns:.0f} ns) NOT MEASURED: benchmark missing")
    missed = [g for g in summary if g["verdict"] != "ok"]
    ctx = merged.setdefault("context", {})
    ctx["deltaplc_ratios"] = summary
    ctx["deltaplc_failed_benchmarks"] = failed
    with open(os.path.join(OUT_DIR, "results.json"), "w") as f:
        json.dump(merged, f, indent=1)
    print(f"wrote {os.path.join(OUT_DIR, 'results.json')} ({len(merged['benchmarks'])} entries)")
    if missed or failed:
        print(f"bench: {len(missed)} of {len(summary)} goals missed or not measured"
              + (f", {len(failed)} benchmark(s) failed: {', '.join(failed)}" if failed else ""), file=sys.stderr)
        return 1
    print(f"bench: all {len(summary)} goals met")
    return 0


if __name__ == "__main__":
    sys.exit(main())

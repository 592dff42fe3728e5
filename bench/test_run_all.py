#!/usr/bin/env python3
"""bench/run_all.py (issue 14): `make bench` exits non-zero when a goal is missed, a declared goal
was not measured or a benchmark failed — and still writes results.json with every verdict. Runs
run_all.main() on stand-in benchmark executables that write Google Benchmark JSON."""
import importlib.util
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def fake_bench(path, medians, rc=0):
    """An executable that writes the given {name: cpu_time_ns} as median aggregates."""
    runs = [{"name": f"{n}_median", "run_name": n, "aggregate_name": "median", "run_type": "aggregate",
             "cpu_time": t, "real_time": t, "time_unit": "ns"} for n, t in medians.items()]
    doc = json.dumps({"context": {"host_name": "test"}, "benchmarks": runs})
    with open(path, "w") as f:
        f.write(f"#!{sys.executable}\nimport sys\n")
        f.write(f"out = [a.split('=', 1)[1] for a in sys.argv if a.startswith('--benchmark_out=')][0]\n")
        f.write(f"open(out, 'w').write({doc!r})\nsys.exit({rc})\n")
    os.chmod(path, 0o755)


def run(build, ratios, goals):
    spec = importlib.util.spec_from_file_location("run_all", os.path.join(HERE, "run_all.py"))
    m = importlib.util.module_from_spec(spec)
    saved = sys.argv
    sys.argv = ["run_all.py", build]
    try:
        spec.loader.exec_module(m)
        m.RATIOS, m.GOALS, m.REPS = ratios, goals, "1"
        rc = m.main()
    finally:
        sys.argv = saved
    with open(os.path.join(build, "bench", "results.json")) as f:
        return rc, json.load(f)


with tempfile.TemporaryDirectory() as build:
    os.makedirs(os.path.join(build, "bench"))
    a, b = os.path.join(build, "bench_a"), os.path.join(build, "bench_b")
    fake_bench(a, {"BM_Fast": 100.0, "BM_Ref": 200.0})
    fake_bench(b, {"BM_Cycle": 1500.0})
    with open(os.path.join(build, "bench", "benchmarks.txt"), "w") as f:
        f.write(f"{a}\n{b}\n")

    rc, res = run(build, [("BM_Fast", "BM_Ref", 1.0)], [("BM_Cycle", 2000.0)])
    check(rc == 0, f"every goal met: exit 0 (got {rc})")
    check([g["verdict"] for g in res["context"]["deltaplc_ratios"]] == ["ok", "ok"], "verdicts ok")

    rc, res = run(build, [("BM_Fast", "BM_Ref", 0.4)], [("BM_Cycle", 2000.0)])
    check(rc == 1, f"a missed ratio goal: exit 1 (got {rc})")
    check(res["context"]["deltaplc_ratios"][0]["verdict"] == "ABOVE GOAL", "results.json has the missed verdict")
    check(len(res["benchmarks"]) == 3, "results.json still has every benchmark")

    rc, res = run(build, [], [("BM_Cycle", 1000.0)])
    check(rc == 1 and res["context"]["deltaplc_ratios"][0]["verdict"] == "ABOVE GOAL", "a missed absolute goal: exit 1")

    rc, res = run(build, [("BM_Gone", "BM_Ref", 1.0)], [])
    check(rc == 1 and res["context"]["deltaplc_ratios"][0]["verdict"] == "NOT MEASURED", "a goal not measured: exit 1")

    fake_bench(b, {"BM_Cycle": 1500.0}, rc=3)  # a crashing benchmark: the others are still reported
    rc, res = run(build, [("BM_Fast", "BM_Ref", 1.0)], [])
    check(rc == 1 and res["context"]["deltaplc_failed_benchmarks"] == ["bench_b"], "a failed benchmark: exit 1")
    check(res["context"]["deltaplc_ratios"][0]["verdict"] == "ok", "... and the other goals still judged")

    # One repetition (DELTAPLC_BENCH_REPETITIONS=1): no aggregates, the single run is judged.
    with open(a, "w") as f:
        runs = [{"name": n, "run_name": n, "run_type": "iteration", "cpu_time": t, "real_time": t, "time_unit": "ns"}
                for n, t in (("BM_Fast", 100.0), ("BM_Ref", 200.0))]
        doc = json.dumps({"context": {}, "benchmarks": runs})
        f.write(f"#!{sys.executable}\nimport sys\n")
        f.write("out = [a.split('=', 1)[1] for a in sys.argv if a.startswith('--benchmark_out=')][0]\n")
        f.write(f"open(out, 'w').write({doc!r})\n")
    fake_bench(b, {"BM_Cycle": 1500.0})
    rc, res = run(build, [("BM_Fast", "BM_Ref", 1.0)], [])
    check(rc == 0 and res["context"]["deltaplc_ratios"][0]["value"] == 0.5, "one repetition: the single runs are judged")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

#!/usr/bin/env python3
"""bench/hmi — the LCM host interface and the web HMI under load (issue 15), in a private network
namespace (tests/hmi/in_netns.sh). Two phases on the real-time clock, the same robot sequence each
(--auto: power, homing, pick-and-place):

  A  deltaplc-runtime alone
  B  deltaplc-runtime --lcm, status at 1 kHz, the gateway (deltaplc hmi serve, 60 Hz to browsers) and
     a headless chromium showing the page

Measured: status messages lost between the runtime and the gateway (sequence gaps; goal 0), latency
runtime -> browser (the cycle's wall-clock time in the status vs the page's clock when it arrives;
median and p99, goal p99 <= 50 ms), the motion task's exec time and release jitter p99 in B vs A
(goal <= 1.05), the gateway's CPU (% of one core).

Called by bench/run_all.py like a Google Benchmark executable (--benchmark_out=FILE); writes one
aggregate entry per figure. DELTAPLC_HMI_BENCH_SECONDS (default 60) is the length of each phase.
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
NETNS = os.path.join(ROOT, "tests", "hmi", "in_netns.sh")


def args_out():
    out = None
    for a in sys.argv[1:]:
        if a.startswith("--benchmark_out="):
            out = a.split("=", 1)[1]
    return out


def runtime_cmd(build, seconds, extra):
    return [os.path.join(build, "runtime", "deltaplc-runtime"), "--clock", "realtime", "--auto",
            "--pick", "0.15,0,0.75", "--place", "-0.15,0,0.75", "--height", "0.025", "--period", "optimal",
            "--dwell", "0.05", "--run-for", f"{seconds}s", "--json",
            "--watchdog", "off", *extra]  # the shared VM stalls for ms at times: measure, do not fault


def motion_task(summary):
    t = [x for x in summary["tasks"] if x["name"] == "MotionTask"][0]
    return t["exec_ns"]["p99"], t["jitter_ns"]["p99"], t["overruns"]


def phase_a(build, seconds, log):
    r = subprocess.run(runtime_cmd(build, seconds, []), capture_output=True, text=True)
    log.write(r.stderr)
    if r.returncode != 0:
        raise RuntimeError("runtime (phase A) failed: " + r.stderr[-2000:])
    return json.loads(r.stdout)


def phase_b(build, seconds, log_dir):
    from playwright.sync_api import sync_playwright
    tool = os.path.join(build, "tools", "deltaplc", "deltaplc")
    users = os.path.join(log_dir, "bench-users.json")
    subprocess.run([tool, "hmi", "adduser", "bench", "--role", "viewer", "--users", users, "--password-stdin"],
                   input="bench-password\n", text=True, check=True, capture_output=True)
    gw_log = open(os.path.join(log_dir, "bench-gateway.log"), "w")
    gw = subprocess.Popen([tool, "hmi", "serve", "--port", "8090", "--users", users, "--audit",
                           os.path.join(log_dir, "bench-audit.jsonl"), "--lcm",
                           "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"], stdout=gw_log,
                          stderr=subprocess.STDOUT)
    try:
        import urllib.request
        for _ in range(100):
            try:
                urllib.request.urlopen("http://127.0.0.1:8090/login", timeout=1)
                break
            except OSError:
                time.sleep(0.1)
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True)
            page = b.new_page(viewport={"width": 1500, "height": 1100})
            page.goto("http://127.0.0.1:8090/")
            page.fill("#user", "bench")
            page.fill("#password", "bench-password")
            page.click("#login")
            page.wait_for_function("window.__hmi && window.__hmi.connected")
            rt = subprocess.Popen(runtime_cmd(build, seconds, ["--lcm", "default", "--lcm-status-rate", "1000"]),
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            page.wait_for_function("window.__hmi.status > 100", timeout=30000)
            page.evaluate("window.__hmi.latency_ms = []")
            cpu0 = page.evaluate("fetch('/api/stats').then(r => r.json())")
            t0 = time.time()
            f0 = page.evaluate("[window.__hmi.plotDraws, window.__hmi.rafFrames, performance.now()]")
            out, err = rt.communicate(timeout=seconds + 60)
            f1 = page.evaluate("[window.__hmi.plotDraws, window.__hmi.rafFrames, performance.now()]")
            wall = time.time() - t0
            time.sleep(0.5)
            lat = page.evaluate("window.__hmi.latency_ms")
            stats = page.evaluate("fetch('/api/stats').then(r => r.json())")
            b.close()
        with open(os.path.join(log_dir, "bench-runtime-b.log"), "w") as f:
            f.write(err)
        if rt.returncode != 0:
            raise RuntimeError("runtime (phase B) failed: " + err[-2000:])
        secs = (f1[2] - f0[2]) / 1000
        return (json.loads(out), lat, stats, (stats["cpu_s"] - cpu0["cpu_s"]) / wall * 100.0,
                (f1[0] - f0[0]) / 3 / secs)
    finally:
        gw.terminate()
        gw.wait(10)
        gw_log.close()


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))] if xs else float("nan")


def main():
    out = args_out()
    build = os.environ.get("DELTAPLC_BUILD") or os.path.abspath(os.path.join(os.path.dirname(out or "."), ".."))
    venv = os.path.join(build, "venv", "bin", "python")
    if os.path.exists(venv) and not os.environ.get("DELTAPLC_BENCH_VENV"):
        os.environ["DELTAPLC_BENCH_VENV"] = "1"  # the venv's Python: lcm, playwright
        os.environ["DELTAPLC_BUILD"] = build
        os.execv(venv, [venv, os.path.abspath(__file__), *sys.argv[1:]])
    if not os.environ.get("DELTAPLC_IN_NETNS"):
        os.execv(NETNS, [NETNS, sys.executable, os.path.abspath(__file__), *sys.argv[1:]])
    sys.path.insert(0, os.path.join(build, "lcmtypes", "python"))
    seconds = int(os.environ.get("DELTAPLC_HMI_BENCH_SECONDS", "60"))
    log_dir = os.path.join(build, "bench")
    os.makedirs(log_dir, exist_ok=True)
    with open(os.path.join(log_dir, "bench-runtime-a.log"), "w") as log:
        a = phase_a(build, seconds, log)
    b, lat, gw, gw_cpu, plot_fps = phase_b(build, seconds, log_dir)
    ea, ja, oa = motion_task(a)
    eb, jb, ob = motion_task(b)
    figures = {
        "BM_HmiStatusLost": gw.get("status_lost", 0),
        "BM_HmiStatusReceived": gw.get("status_in", 0),
        "BM_HmiLatencyMedian": pct(lat, 50) * 1e6,
        "BM_HmiLatencyP99": pct(lat, 99) * 1e6,
        "BM_HmiLatencyToGatewayMean": gw.get("lcm_latency_us_sum", 0) / max(1, gw.get("status_in", 1)) * 1e3,
        "BM_HmiMotionExecP99_NoHmi": ea, "BM_HmiMotionExecP99_WithHmi": eb,
        "BM_HmiMotionJitterP99_NoHmi": ja, "BM_HmiMotionJitterP99_WithHmi": jb,
        "BM_HmiGatewayCpuPercent": gw_cpu,
        "BM_HmiPagePlotFps": plot_fps,
        "BM_HmiDroppedTicks": gw.get("dropped_ticks", 0),
    }
    print(f"bench_hmi: {seconds} s per phase; status received {figures['BM_HmiStatusReceived']}, lost "
          f"{figures['BM_HmiStatusLost']}; latency runtime->browser median {pct(lat, 50):.1f} ms, p99 {pct(lat, 99):.1f} ms "
          f"({len(lat)} samples; runtime->gateway mean {figures['BM_HmiLatencyToGatewayMean'] / 1e6:.2f} ms); motion task exec p99 {ea} -> {eb} ns ({eb / ea:.3f}x), jitter p99 {ja} -> {jb} ns "
          f"({(jb / ja) if ja else float('nan'):.3f}x), overruns {oa} / {ob}; gateway CPU {gw_cpu:.1f} % of a core; "
          f"page plots {plot_fps:.1f} fps; slow-browser ticks dropped {figures['BM_HmiDroppedTicks']}", flush=True)
    bench = []
    for name, v in figures.items():
        bench.append({"name": name + "_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
                      "repetitions": 1, "iterations": 1, "real_time": v, "cpu_time": v, "time_unit": "ns"})
    if out:
        with open(out, "w") as f:
            json.dump({"context": {"executable": __file__, "seconds_per_phase": seconds}, "benchmarks": bench}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""bench/hmi — the LCM host interface and the web HMI under load (issue 15), in a private network
namespace (tests/hmi/in_netns.sh). Phases on the real-time clock, the same robot sequence each
(--auto: power, homing, pick-and-place):

  A  deltaplc-runtime alone
  L  deltaplc-runtime --lcm, status at 1 kHz, nobody listening (what the bridge costs)
  G  the same with the gateway (deltaplc hmi serve) listening, no browser
  B  the same with the gateway and a headless chromium showing the page (60 Hz)

The machine is shared and its load drifts: each phase runs in DELTAPLC_HMI_BENCH_ROUNDS rounds
(default 3), in the order A L G B, then B G L A, ...; a phase's figure is the median over its rounds
of the runtime's p99, and each round's figures are printed.

Placement (DELTAPLC_HMI_BENCH_PLACEMENT): "shared" (the default) pins nothing (every process
anywhere); "split" gives the motion task a CPU of its own — deltaplc-runtime --cpu LAST (its task
threads there, its watchdog and LCM bridge threads on the others) — and runs the gateway and chromium,
which on a real cell live on the host computer, on the other CPUs (sched_setaffinity, inherited by
their children). On a quiet 2-core VM both met the motion-task goal (B/A exec p99 0.96x shared, 0.91x
split), but split starves the software-rendered page on one CPU (latency p99 114 ms, 34 fps vs 39 ms,
59 fps shared), so shared is what judges all goals at once. The same placement holds in every phase.

Measured: status messages lost between the runtime and the gateway (sequence gaps; goal 0), latency
runtime -> browser (the cycle's wall-clock time in the status vs the page's clock when it arrives;
median and p99, goal p99 <= 50 ms), the motion task's exec time and release jitter p99 in B vs A
(goal <= 1.05), the same for L and G, the bridge's own time on the motion task's
thread per cycle (p99, from the runtime's stderr), the gateway's CPU (% of one core), the load
average before and after.

Called by bench/run_all.py like a Google Benchmark executable (--benchmark_out=FILE); writes one
aggregate entry per figure. DELTAPLC_HMI_BENCH_SECONDS (default 60) is the length of each phase (all
its rounds together).
"""
import collections
import json
import os
import re
import statistics
import subprocess
import sys
import time
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
NETNS = os.path.join(ROOT, "tests", "hmi", "in_netns.sh")
LCM_1KHZ = ["--lcm", "default", "--lcm-status-rate", "1000"]
GATEWAY_PORT = 8090
PHASES = "ALGB"
PHASE_NAMES = {"A": "A alone", "L": "L --lcm 1 kHz", "G": "G + gateway", "B": "B + gateway + browser"}


def args_out():
    out = None
    for a in sys.argv[1:]:
        if a.startswith("--benchmark_out="):
            out = a.split("=", 1)[1]
    return out


class Placement:
    """Which CPUs the motion task and the host side (gateway, browser) run on."""

    def __init__(self, mode):
        self.all = sorted(os.sched_getaffinity(0))
        if mode not in ("split", "shared"):
            raise SystemExit(f"bench_hmi: DELTAPLC_HMI_BENCH_PLACEMENT must be split or shared, not '{mode}'")
        if mode == "split" and len(self.all) < 2:
            mode = "shared"  # one CPU: nothing to split
        self.mode = mode
        self.rt_cpu = self.all[-1] if mode == "split" else None
        self.host = self.all[:-1] if mode == "split" else self.all

    def runtime_args(self):
        return ["--cpu", str(self.rt_cpu)] if self.rt_cpu is not None else []

    def enter_host_side(self):
        """This process and what it starts from now on (gateway, playwright, chromium) on the host CPUs."""
        os.sched_setaffinity(0, self.host)

    def runtime_preexec(self):
        all_cpus = self.all
        return lambda: os.sched_setaffinity(0, all_cpus)  # the runtime places its own threads

    def describe(self):
        cpus = ",".join(map(str, self.host))
        if self.mode == "split":
            return (f"split: motion task on CPU {self.rt_cpu} (deltaplc-runtime --cpu {self.rt_cpu}; its watchdog and "
                    f"LCM bridge threads on CPU {cpus}), gateway and chromium on CPU {cpus}")
        return f"shared: nothing pinned (CPU {cpus} for every process)"


def runtime_cmd(build, seconds, extra, placement):
    return [os.path.join(build, "runtime", "deltaplc-runtime"), "--clock", "realtime", "--auto",
            "--pick", "0.15,0,0.75", "--place", "-0.15,0,0.75", "--height", "0.025", "--period", "optimal",
            "--dwell", "0.05", "--run-for", f"{seconds * 1000:.0f}ms", "--json",
            "--watchdog", "off", *placement.runtime_args(), *extra]  # the shared VM stalls for ms at times


def start_runtime(build, seconds, extra, placement):
    return subprocess.Popen(runtime_cmd(build, seconds, extra, placement), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=placement.runtime_preexec())


def finish_runtime(rt, seconds, name, log_dir):
    out, err = rt.communicate(timeout=seconds + 60)
    with open(os.path.join(log_dir, f"bench-runtime-{name}.log"), "w") as f:
        f.write(err)
    if rt.returncode != 0:
        raise RuntimeError(f"runtime (phase {name}) failed: " + err[-2000:])
    summary = json.loads(out)
    hook = re.search(r"LCM bridge on the motion task's thread: \d+ cycles, p50 (\d+) ns, p99 (\d+) ns, max (\d+) ns", err)
    summary["bridge_hook_ns"] = [int(x) for x in hook.groups()] if hook else None
    return summary


def motion_task(summary):
    t = [x for x in summary["tasks"] if x["name"] == "MotionTask"][0]
    return {"exec": t["exec_ns"]["p99"], "jitter": t["jitter_ns"]["p99"], "overruns": t["overruns"],
            "hook": summary["bridge_hook_ns"]}


def run_alone(build, seconds, extra, placement, name, log_dir):
    return finish_runtime(start_runtime(build, seconds, extra, placement), seconds, name, log_dir)


def start_gateway(tool, users, log_dir, name):
    log = open(os.path.join(log_dir, f"bench-gateway-{name}.log"), "w")
    gw = subprocess.Popen([tool, "hmi", "serve", "--port", str(GATEWAY_PORT), "--users", users, "--audit",
                           os.path.join(log_dir, "bench-audit.jsonl"), "--lcm",
                           "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"], stdout=log,
                          stderr=subprocess.STDOUT)
    for _ in range(100):
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{GATEWAY_PORT}/login", timeout=1)
            break
        except OSError:
            time.sleep(0.1)
    return gw, log


def stop_gateway(gw, log):
    gw.terminate()
    gw.wait(10)
    log.close()


def phase_gateway(build, seconds, placement, log_dir, tool, users, name):
    gw, log = start_gateway(tool, users, log_dir, name)
    try:
        return run_alone(build, seconds, LCM_1KHZ, placement, name, log_dir)
    finally:
        stop_gateway(gw, log)


def phase_browser(build, seconds, placement, log_dir, tool, users, name):
    from playwright.sync_api import sync_playwright
    gw, log = start_gateway(tool, users, log_dir, name)
    try:
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True)
            page = b.new_page(viewport={"width": 1500, "height": 1100})
            page.goto(f"http://127.0.0.1:{GATEWAY_PORT}/")
            page.fill("#user", "bench")
            page.fill("#password", "bench-password")
            page.click("#login")
            page.wait_for_function("window.__hmi && window.__hmi.connected")
            rt = start_runtime(build, seconds, LCM_1KHZ, placement)
            page.wait_for_function("window.__hmi.status > 10", timeout=30000)
            page.evaluate("window.__hmi.latency_ms = []")
            cpu0 = page.evaluate("fetch('/api/stats').then(r => r.json())")
            t0 = time.time()
            f0 = page.evaluate("[window.__hmi.plotDraws, window.__hmi.rafFrames, performance.now()]")
            summary = finish_runtime(rt, seconds, name, log_dir)
            f1 = page.evaluate("[window.__hmi.plotDraws, window.__hmi.rafFrames, performance.now()]")
            wall = time.time() - t0
            time.sleep(0.5)
            lat = page.evaluate("window.__hmi.latency_ms")
            stats = page.evaluate("fetch('/api/stats').then(r => r.json())")
            b.close()
        secs = (f1[2] - f0[2]) / 1000
        return (summary, lat, stats, (stats["cpu_s"] - cpu0["cpu_s"]) / wall * 100.0, (f1[0] - f0[0]) / 3 / secs)
    finally:
        stop_gateway(gw, log)


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))] if xs else float("nan")


def ratio(a, b):
    return a / b if b else float("nan")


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
    placement = Placement(os.environ.get("DELTAPLC_HMI_BENCH_PLACEMENT", "shared"))
    placement.enter_host_side()
    log_dir = os.path.join(build, "bench")
    os.makedirs(log_dir, exist_ok=True)
    tool = os.path.join(build, "tools", "deltaplc", "deltaplc")
    users = os.path.join(log_dir, "bench-users.json")
    subprocess.run([tool, "hmi", "adduser", "bench", "--role", "viewer", "--users", users, "--password-stdin"],
                   input="bench-password\n", text=True, check=True, capture_output=True)
    rounds = int(os.environ.get("DELTAPLC_HMI_BENCH_ROUNDS", "3"))
    if not 1 <= rounds <= seconds / 5:
        raise SystemExit("bench_hmi: DELTAPLC_HMI_BENCH_ROUNDS must be in 1..DELTAPLC_HMI_BENCH_SECONDS / 5 (5 s a round)")
    each = seconds / rounds
    print(f"bench_hmi: placement {placement.describe()}; {seconds} s per phase in {rounds} rounds of {each:g} s "
          "(order A L G B, then B G L A, ...)", flush=True)
    load0 = os.getloadavg()
    runs = {k: [] for k in PHASES}
    lat, gw, gw_cpu, plot_fps = [], collections.Counter(), [], []
    for r in range(rounds):
        for k in (PHASES if r % 2 == 0 else PHASES[::-1]):
            name = f"{k}{r + 1}"
            if k == "A":
                runs[k].append(motion_task(run_alone(build, each, [], placement, name, log_dir)))
            elif k == "L":
                runs[k].append(motion_task(run_alone(build, each, LCM_1KHZ, placement, name, log_dir)))
            elif k == "G":
                runs[k].append(motion_task(phase_gateway(build, each, placement, log_dir, tool, users, name)))
            else:
                b, l, stats, cpu, fps = phase_browser(build, each, placement, log_dir, tool, users, name)
                runs[k].append(motion_task(b))
                lat += l
                for c in ("status_lost", "status_in", "lcm_latency_us_sum", "dropped_ticks"):
                    gw[c] += stats.get(c, 0)
                gw_cpu.append(cpu)
                plot_fps.append(fps)
    load1 = os.getloadavg()
    med = {k: {f: statistics.median(x[f] for x in runs[k]) for f in ("exec", "jitter")} for k in PHASES}
    hooks = [x["hook"] for x in runs["B"] if x["hook"]]
    figures = {
        "BM_HmiStatusLost": gw["status_lost"],
        "BM_HmiStatusReceived": gw["status_in"],
        "BM_HmiLatencyMedian": pct(lat, 50) * 1e6,
        "BM_HmiLatencyP99": pct(lat, 99) * 1e6,
        "BM_HmiLatencyToGatewayMean": gw["lcm_latency_us_sum"] / max(1, gw["status_in"]) * 1e3,
        "BM_HmiMotionExecP99_NoHmi": med["A"]["exec"], "BM_HmiMotionExecP99_WithHmi": med["B"]["exec"],
        "BM_HmiMotionJitterP99_NoHmi": med["A"]["jitter"], "BM_HmiMotionJitterP99_WithHmi": med["B"]["jitter"],
        "BM_HmiMotionExecP99_LcmOnly": med["L"]["exec"], "BM_HmiMotionJitterP99_LcmOnly": med["L"]["jitter"],
        "BM_HmiMotionExecP99_Gateway": med["G"]["exec"], "BM_HmiMotionJitterP99_Gateway": med["G"]["jitter"],
        "BM_HmiBridgeHookP99": statistics.median(h[1] for h in hooks) if hooks else float("nan"),
        "BM_HmiBridgeHookMax": max(h[2] for h in hooks) if hooks else float("nan"),
        "BM_HmiGatewayCpuPercent": statistics.median(gw_cpu),
        "BM_HmiPagePlotFps": statistics.median(plot_fps),
        "BM_HmiDroppedTicks": gw["dropped_ticks"],
        # The noise the 1.05x goal is judged against: the runtime alone, its slowest round's p99 over its
        # fastest's (a ratio, not ns). Above 1.05 the machine cannot tell a 5 % effect of the HMI.
        "BM_HmiMotionExecP99_NoHmiRoundSpread": max(x["exec"] for x in runs["A"]) / max(1, min(x["exec"] for x in runs["A"])),
        "BM_HmiMotionJitterP99_NoHmiRoundSpread": max(x["jitter"] for x in runs["A"]) / max(1, min(x["jitter"] for x in runs["A"])),
    }
    base = med["A"]
    for k in PHASES:
        per_round = ", ".join(f"{x['exec']}/{x['jitter']}" for x in runs[k])
        hooks_k = [x["hook"] for x in runs[k] if x["hook"]]
        hook = (f"; bridge on the task's thread p50/p99/max {statistics.median(h[0] for h in hooks_k):.0f}/"
                f"{statistics.median(h[1] for h in hooks_k):.0f}/{max(h[2] for h in hooks_k)} ns") if hooks_k else ""
        print(f"bench_hmi: {PHASE_NAMES[k]:24s} exec p99 {med[k]['exec']:8.0f} ns ({ratio(med[k]['exec'], base['exec']):.3f}x),"
              f" jitter p99 {med[k]['jitter']:8.0f} ns ({ratio(med[k]['jitter'], base['jitter']):.3f}x), overruns "
              f"{sum(x['overruns'] for x in runs[k])} (medians over rounds; exec/jitter per round {per_round}){hook}",
              flush=True)
    print(f"bench_hmi: status received {figures['BM_HmiStatusReceived']}, lost {figures['BM_HmiStatusLost']}; latency "
          f"runtime->browser median {pct(lat, 50):.1f} ms, p99 {pct(lat, 99):.1f} ms ({len(lat)} samples; "
          f"runtime->gateway mean {figures['BM_HmiLatencyToGatewayMean'] / 1e6:.2f} ms); with the HMI vs alone: exec p99 "
          f"{ratio(med['B']['exec'], base['exec']):.3f}x, jitter p99 {ratio(med['B']['jitter'], base['jitter']):.3f}x; "
          f"gateway CPU {figures['BM_HmiGatewayCpuPercent']:.1f} % of a core; page plots {figures['BM_HmiPagePlotFps']:.1f} "
          f"fps; slow-browser ticks dropped {figures['BM_HmiDroppedTicks']}; noise: the runtime alone's rounds spread "
          f"{figures['BM_HmiMotionExecP99_NoHmiRoundSpread']:.2f}x (exec p99), "
          f"{figures['BM_HmiMotionJitterP99_NoHmiRoundSpread']:.2f}x (jitter p99); load average {load0[0]:.2f} before, "
          f"{load1[0]:.2f} after", flush=True)
    bench = []
    for name, v in figures.items():
        bench.append({"name": name + "_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
                      "repetitions": 1, "iterations": 1, "real_time": v, "cpu_time": v, "time_unit": "ns"})
    if out:
        with open(out, "w") as f:
            json.dump({"context": {"executable": __file__, "seconds_per_phase": seconds, "rounds": rounds,
                                   "placement": placement.describe(), "loadavg_before": load0, "loadavg_after": load1},
                       "benchmarks": bench}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())

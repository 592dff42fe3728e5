"""RETAIN power-cut campaign: SIGKILL deltaplc-runtime at random instants and check every restart.

    powercut.py RUNTIME COUNTER.dplc WORKDIR --kills N [--period-ms 100] [--save-delay-ms 20] [--json OUT]

Each round reads the two copies (retain_format.py, independent of the runtime's code), starts the
runtime on the real-time clock with the counter program (counter.st), waits for its warm/cold-start
line, lets it run for a uniformly random 0..350 ms and kills it with SIGKILL. --save-delay-ms pauses
every retain write in its middle (a slow medium) so that many kills land during a save; a copy found
invalid after the kill proves one did. Checked after every kill: a valid copy exists; the runtime
restored the newest valid copy (its sequence); the copy is consistent (G_CountA = G_CountB); the
counts never go backwards and every start that saved was counted; the copy is no older than two
save periods at the instant of the kill (or nothing ran since the last copy's program start).
Exit status 0 when no round failed."""
import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import retain_format  # noqa: E402

START = re.compile(rb"retain: (warm start from \S+ sequence=(\d+)|cold start)")
SAVE = re.compile(rb"retain: save sequence=(\d+) slot=(\d+) late_us=(-?\d+) duration_us=(\d+)")


def percentile(sorted_values, p):
    return sorted_values[min(len(sorted_values) - 1, int(len(sorted_values) * p))] if sorted_values else None


BEGIN = re.compile(rb"retain: save begin slot=(\d+) wall_ns=(\d+) late_us=(-?\d+)")


def drain(stream, durations, late, begins):
    """The runtime's --retain-trace lines: every completed save's duration and lateness, and when
    each save began (the one in flight at the kill never completes)."""
    for line in stream:
        b = BEGIN.search(line)
        if b:
            begins.append((int(b.group(2)), int(b.group(3)) / 1000.0))
            continue
        m = SAVE.search(line)
        if m and int(m.group(1)) > 0:
            durations.append(int(m.group(4)) / 1000.0)
            late.append(int(m.group(3)) / 1000.0)


def plot(path, ages, durations, period_ms, summary):
    """Two histograms: the restored copy's age at each kill, and every completed save's duration."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    ax1.hist(ages, bins=60, color="tab:blue")
    for k, style in ((1, ":"), (2, "--")):
        ax1.axvline(k * period_ms, color="tab:red", linestyle=style, label="%d save period%s" % (k, "s" if k > 1 else ""))
    ax1.set_xlabel("age of the restored copy at the kill (ms)")
    ax1.set_ylabel("kills")
    ax1.set_yscale("log")
    ax1.set_xlim(left=0)
    ax1.set_title("%d kills, %d during a save, %d corrupt/lost" % (summary["kills"], summary["kills_during_save"],
                                                                  summary["corrupt_or_lost_restores"]))
    ax1.legend()
    ax2.hist(durations, bins=60, color="tab:green")
    ax2.axvline(period_ms, color="tab:red", linestyle=":", label="save period")
    ax2.set_xlabel("save duration: snapshot request to the end of fsync (ms)")
    ax2.set_ylabel("saves")
    ax2.set_yscale("log")
    ax2.set_xlim(left=0)
    ax2.set_title("%d saves, p99 %.1f ms, max %.1f ms" % (len(durations), summary["save_duration_ms"]["p99"] or 0,
                                                          summary["save_duration_ms"]["max"] or 0))
    ax2.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runtime")
    ap.add_argument("app")
    ap.add_argument("workdir")
    ap.add_argument("--kills", type=int, default=50)
    ap.add_argument("--period-ms", type=int, default=100)
    ap.add_argument("--save-delay-ms", type=int, default=20)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--age-limit-periods", type=float, default=2.0,
                    help="a copy older than this many save periods at the kill fails the round")
    ap.add_argument("--json")
    ap.add_argument("--png", help="draw the age and save-duration distributions (matplotlib)")
    a = ap.parse_args()
    os.makedirs(a.workdir, exist_ok=True)
    base = os.path.join(a.workdir, "retain")
    for s in (".a", ".b"):
        if os.path.exists(base + s):
            os.remove(base + s)
    rng = random.Random(a.seed)
    period_ns = a.period_ms * 1_000_000
    stats = {"kills": 0, "kills_during_save": 0, "failures": 0, "cold_starts_without_copy": 0,
             "max_age_ms": 0.0, "ages_ms": [], "failure_notes": [], "age_over_2_periods": 0,
             "corrupt_or_lost": 0}
    prev = None          # newest copy after the previous kill
    durations = []       # ms, every completed periodic save of every run (snapshot request .. fsync)
    lateness = []        # ms, snapshot start - its slot on the fixed schedule
    for k in range(a.kills):
        before, _ = retain_format.newest(base)
        proc = subprocess.Popen([a.runtime, "--app-file", a.app, "--clock", "realtime", "--no-mlock",
                                 "--retain-file", base, "--retain-period", "%dms" % a.period_ms,
                                 "--retain-save-delay", "%dms" % a.save_delay_ms, "--retain-trace"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        line = b""
        while True:
            line = proc.stderr.readline()
            if not line or START.search(line):
                break
        t_start = time.time_ns()
        n_saves_before = len(durations)
        begins = []
        reader = threading.Thread(target=drain, args=(proc.stderr, durations, lateness, begins), daemon=True)
        reader.start()
        m = START.search(line or b"")
        fail = []
        if not m:
            fail.append("no start line: %r" % line)
        elif before is None and m.group(2) is not None:
            fail.append("warm start without a valid copy")
        elif before is not None and (m.group(2) is None or int(m.group(2)) != before["sequence"]):
            fail.append("restored %r, newest valid copy is sequence %d" % (m.group(1), before["sequence"]))
        if before is None and m and m.group(2) is None:
            stats["cold_starts_without_copy"] += 1
        time.sleep(rng.uniform(0.0, 0.35))
        t_kill = time.time_ns()
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        reader.join()
        proc.stderr.close()
        stats["kills"] += 1
        after, invalid = retain_format.newest(base)
        if invalid:
            stats["kills_during_save"] += 1
        if after is None:
            # Only the very first run may end before its first copy is written.
            if before is not None or t_kill - t_start > a.age_limit_periods * period_ns:
                fail.append("no valid copy after the kill")
        else:
            v = after["values"]
            if v["G_CountA"] != v["G_CountB"]:
                fail.append("inconsistent copy: G_CountA %d, G_CountB %d" % (v["G_CountA"], v["G_CountB"]))
            saved_this_run = before is None or after["sequence"] > before["sequence"]
            if before is not None:
                if v["G_CountA"] < before["values"]["G_CountA"]:
                    fail.append("counter went backwards")
                if saved_this_run and v["G_Boots"] != before["values"]["G_Boots"] + 1:
                    fail.append("start not counted: G_Boots %d after %d" % (v["G_Boots"], before["values"]["G_Boots"]))
            # Age of what a restart would restore, at the instant of the kill.
            age = t_kill - (after["wall_ns"] if saved_this_run else t_start)
            stats["ages_ms"].append(age / 1e6)
            stats["max_age_ms"] = max(stats["max_age_ms"], age / 1e6)
            stats["age_over_2_periods"] += age > 2 * period_ns
            if age > a.age_limit_periods * period_ns:
                run_durs = durations[n_saves_before:]
                in_flight = ""
                if len(begins) > len(run_durs):  # a save had begun and not completed: the kill cut it
                    b_wall, b_late = begins[-1]
                    in_flight = "; the save in flight began %.1f ms before the kill, %.1f ms after its slot" % (
                        (t_kill - b_wall) / 1e6, b_late)
                fail.append("copy %.1f ms old at the kill (limit %g ms; this run's %d completed saves took up to %.1f ms%s)"
                            % (age / 1e6, a.age_limit_periods * a.period_ms, len(run_durs), max(run_durs, default=0.0),
                               in_flight))
        if any(not f.startswith("copy ") for f in fail):
            stats["corrupt_or_lost"] += 1
        if fail:
            stats["failures"] += 1
            stats["failure_notes"].append("round %d: %s" % (k, "; ".join(fail)))
        prev = after
    ages = sorted(stats["ages_ms"])
    durs = sorted(durations)
    edges = [0, 25, 50, 75, 100, 125, 150, 175, 200, 250, 300]
    hist = {}
    for lo, hi in zip(edges, edges[1:] + [None]):
        hist["%d-%s" % (lo, hi if hi is not None else "")] = sum(1 for x in ages if x >= lo and (hi is None or x < hi))
    summary = {"kills": stats["kills"], "kills_during_save": stats["kills_during_save"],
               "failed_rounds": stats["failures"], "corrupt_or_lost_restores": stats["corrupt_or_lost"],
               "copies_older_than_2_periods": stats["age_over_2_periods"],
               "age_limit_periods": a.age_limit_periods, "max_age_ms": round(stats["max_age_ms"], 2),
               "median_age_ms": round(ages[len(ages) // 2], 2) if ages else None,
               "p99_age_ms": round(ages[int(len(ages) * 0.99)], 2) if ages else None,
               "age_histogram_ms": hist,
               "saves_completed": len(durs),
               "save_duration_ms": {"p50": percentile(durs, 0.5), "p99": percentile(durs, 0.99),
                                    "max": durs[-1] if durs else None},
               "saves_longer_than_period": sum(1 for x in durs if x > a.period_ms),
               "late_snapshots": sum(1 for x in lateness if x > a.period_ms / 10),
               "max_snapshot_lateness_ms": max(lateness) if lateness else None,
               "save_period_ms": a.period_ms, "save_delay_ms": a.save_delay_ms,
               "final_counts": prev["values"] if prev else None,
               "failure_notes": stats["failure_notes"][:20]}
    summary["final_counts"] = {k: v for k, v in (summary["final_counts"] or {}).items()}
    if a.png:
        plot(a.png, ages, durs, a.period_ms, summary)
    print(json.dumps(summary, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(summary, f, indent=1)
    return 0 if stats["failures"] == 0 and stats["kills"] == a.kills else 1


if __name__ == "__main__":
    sys.exit(main())

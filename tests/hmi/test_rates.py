"""deltaplc-runtime's --lcm options are checked before anything runs; status at 1 kHz arrives
complete; the PLC's host supervision sees real hosts' heartbeats only (own network namespace)."""
import json
import os
import subprocess
import time

import pytest

from conftest import BUILD, OUT, RUNTIME, Proc, add_user, start_gateway, start_runtime
from lcm_host import Host, var_request_t


@pytest.mark.parametrize("args,message", [
    (["--lcm-status-rate", "0"], "--lcm-status-rate must be an integer in 1..1000"),
    (["--lcm-status-rate", "1001"], "--lcm-status-rate must be an integer in 1..1000"),
    (["--lcm-status-rate", "50Hz"], "--lcm-status-rate must be an integer in 1..1000"),
    (["--lcm-deadman", "10ms"], "--lcm-deadman must be in 50ms..60s"),
    (["--lcm", ""], "--lcm needs a provider URL"),
    (["--lcm", "bogus://nowhere"], "cannot open the LCM provider"),
    (["--lcm", "default", "--app", "fixture"], "needs --app delta"),
])
def test_bad_options_are_refused_before_anything_runs(args, message):
    r = subprocess.run([RUNTIME, "--run-for", "1s", *args], capture_output=True, text=True, timeout=30)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert message in r.stderr, r.stderr
    assert "controlled stop" not in r.stderr  # nothing was started


def test_status_at_1khz_complete():
    rt = start_runtime("rates", "--lcm-status-rate", "1000")
    try:
        h = Host("rate-host")
        h.wait_for(lambda s: True, 10, "first status")
        time.sleep(2.0)
        with h.lock:
            got = list(h.status)
        h.close()
    finally:
        assert rt.stop() == 0
    seqs = [s.seq for s in got]
    lost = seqs[-1] - seqs[0] + 1 - len(seqs)
    assert lost == 0, f"{lost} of {seqs[-1] - seqs[0] + 1} status messages lost"
    periodic = [s for s in got if not s.on_change]
    span = (periodic[-1].task_time_ns - periodic[0].task_time_ns) * 1e-9
    assert span > 1.5
    assert abs((len(periodic) + lost - 1) / span - 1000) < 10, (len(periodic), lost, span)
    assert got[-1].status_rate_hz == 1000 and got[-1].snapshots_dropped == 0


def test_a_recorded_session_replays_into_the_hmi_with_commands_off():
    """lcm-logger records a session, lcm-logplayer replays it into `deltaplc hmi serve --replay`."""
    import asyncio
    import aiohttp
    log = os.path.join(OUT, "replay-session.lcmlog")
    if os.path.exists(log):
        os.remove(log)
    bindir = os.path.join(BUILD, "venv", "bin")
    logger = Proc([os.path.join(bindir, "lcm-logger"), "-q", "-f", log], os.path.join(OUT, "replay-logger.log"))
    time.sleep(0.3)
    rt = start_runtime("replay")
    time.sleep(2.0)
    assert rt.stop() == 0
    logger.stop()
    assert os.path.getsize(log) > 1000
    users = os.path.join(OUT, "replay-users.json")
    add_user(users, "op", "operator", "operator-pass")
    gw = start_gateway("replay", users, os.path.join(OUT, "replay-audit.jsonl"), 8082, "--replay")
    player = Proc([os.path.join(bindir, "lcm-logplayer"), log], os.path.join(OUT, "replay-player.log"))
    base = "http://127.0.0.1:8082"

    async def go():
        async with aiohttp.ClientSession(cookie_jar=aiohttp.CookieJar(unsafe=True)) as s:
            await s.post(base + "/login", data={"user": "op", "password": "operator-pass"})
            ws = await s.ws_connect(base + "/ws", origin=base)
            seen = {}
            end = time.time() + 10
            while time.time() < end and not ("status" in seen and "reply" in seen):
                m = await ws.receive(timeout=5)
                batch = json.loads(m.data)
                for x in batch:
                    if x and x["t"] == "tick":
                        await ws.send_str(json.dumps({"t": "ack", "n": x["n"]}))
                for x in batch:
                    if x and x["t"] in ("hello", "status", "reply"):
                        seen[x["t"]] = x
                        if x["t"] == "status":
                            await ws.send_str(json.dumps({"t": "cmd", "id": 1, "kind": "power_on"}))
            await ws.close()
            return seen
    try:
        seen = asyncio.run(go())
    finally:
        player.stop()
        gw.stop()
    assert seen["hello"]["replay"] is True
    assert seen["status"]["s"]["state_name"] == "GroupDisabled"  # the recorded robot
    assert not seen["reply"]["accepted"] and seen["reply"]["error"] == "Replay"


def read_vars(h, *names):
    r = h.var(var_request_t.READ, names=list(names))
    assert r.ok, r.error
    return dict(zip(r.names, r.values))


def poll_vars(h, pred, timeout, what):
    """Reads G_HostCmd.Heartbeat and G_HostAlive until pred holds (a paced runtime may lag the wall
    clock on a loaded machine)."""
    end = time.time() + timeout
    while True:
        v = read_vars(h, "G_HostCmd.Heartbeat", "G_HostAlive")
        v["beat"] = int(v["G_HostCmd.Heartbeat"])
        if pred(v):
            return v
        assert time.time() < end, f"{what}: not within {timeout} s: {v}"
        time.sleep(0.05)


def test_the_plc_sees_the_heartbeat_of_real_hosts_only():
    """G_HostCmd.Heartbeat (-> G_HostAlive, the PLC's jog dead-man) beats only while a host does:
    the runtime beats itself only while its own --auto sequence commands the robot."""
    rt = start_runtime("heartbeat")
    reader = beater = None
    try:
        reader = Host("silent-reader", heartbeat=False)
        reader.wait_for(lambda s: True, 10, "first status")
        v0 = poll_vars(reader, lambda v: v["G_HostAlive"] == "FALSE", 10, "no host alive")  # after HostTimeout, 1 s
        time.sleep(0.4)
        v1 = poll_vars(reader, lambda v: True, 1, "read")
        assert v1["beat"] == v0["beat"] and v1["G_HostAlive"] == "FALSE", (v0, v1)  # nobody beats
        beater = Host("beating-host")  # a heartbeat every 100 ms, forwarded by the bridge
        v2 = poll_vars(reader, lambda v: v["G_HostAlive"] == "TRUE" and v["beat"] > v1["beat"], 5, "host alive")
        poll_vars(reader, lambda v: v["G_HostAlive"] == "TRUE" and v["beat"] >= v2["beat"] + 3, 5, "beats go on")
        beater.heartbeat_on = False
        v3 = poll_vars(reader, lambda v: v["G_HostAlive"] == "FALSE", 10, "the beating host went silent")
        time.sleep(0.4)
        assert poll_vars(reader, lambda v: True, 1, "read")["beat"] == v3["beat"]
    finally:
        for h in (reader, beater):
            if h:
                h.close()
        assert rt.stop() == 0
    own = start_runtime("heartbeat-auto", "--auto", "--pick", "0.15,0,0.75", "--place", "-0.15,0,0.75")
    try:
        reader = Host("silent-reader-2", heartbeat=False)
        reader.wait_for(lambda s: s.phase_name.startswith("PhaseHoming"), 15, "homing")  # the runtime's own sequence
        a = poll_vars(reader, lambda v: True, 1, "read")["beat"]
        poll_vars(reader, lambda v: v["beat"] >= a + 3 and v["G_HostAlive"] == "TRUE", 5, "the runtime beats")
        reader.close()
    finally:
        assert own.stop() == 0

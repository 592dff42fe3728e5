"""deltaplc-runtime's LCM host interface over real UDP multicast (own network namespace): every
command and its one reply, the PLC's rejections, the variable service, bad input dropped and
counted, jog hold-to-run, the heartbeat deadman, e-stop/reset and alarms. One paced runtime for the
module (homing takes ~12 s of robot time); the tests run in file order."""
import math
import struct
import time

import pytest

from conftest import start_runtime
from lcm_host import Host, command_t, reply_t, var_request_t

C = command_t
P1, P2 = [0.15, 0.0, 0.75], [-0.15, 0.0, 0.75]


@pytest.fixture(scope="module")
def rt():
    p = start_runtime("lcm_bridge")
    yield p
    rc = p.stop()
    out = p.output()
    assert "controlled stop done" in out, out[-2000:]
    assert rc == 0, out[-2000:]


@pytest.fixture(scope="module")
def host(rt):
    h = Host("test-host")
    h.wait_for(lambda s: True, 10, "first status")
    yield h
    h.close()


def norm(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def test_status_at_the_default_rate_without_loss(host):
    time.sleep(2.0)
    with host.lock:
        periodic = [s for s in host.status if not s.on_change]
        seqs = [s.seq for s in host.status]
    assert len(periodic) > 60
    span = (periodic[-1].task_time_ns - periodic[0].task_time_ns) * 1e-9
    rate = (len(periodic) - 1) / span
    assert 49.0 <= rate <= 51.0, rate
    assert seqs == list(range(seqs[0], seqs[0] + len(seqs))), "status sequence numbers have gaps"
    s = host.last()
    assert s.status_rate_hz == 50 and s.deadman_ms == 500
    assert [t.name for t in s.tasks] == ["MotionTask", "PlanningTask"]
    assert s.tasks[0].interval_ns == 1_000_000 and s.tasks[0].cycles > 1000
    assert s.group_state_name == "GroupDisabled"


def test_commands_refused_by_the_plc_in_the_wrong_state(host):
    r = host.ask(C.HOME)
    assert not r.accepted and r.error_name == "ErrNotPowered", (r.error_name, r.text)
    r = host.ask(C.AUTO, p1=P1, p2=P2, height=0.025, dwell=0.05)
    assert not r.accepted and r.error_id != 0, r.text
    r = host.ask(C.RESET)
    assert not r.accepted and r.error_name == "ErrWrongState", (r.error_name, r.text)
    r = host.ask(C.TEACH, teach_slot=1)
    assert not r.accepted and r.error_name == "ErrNotHomed"
    for kind in (0, 12, 100, -1):  # not a command; 100 is the bridge's own deadman stop, never a host's
        r = host.ask(kind)
        assert not r.accepted and r.text == f"unknown command kind {kind}", (kind, r.text)
    assert host.last().group_state_name == "GroupDisabled"


def test_power_on(host):
    r = host.ask(C.POWER_ON)
    assert r.accepted, r.text
    s = host.last()
    assert s.power_on and s.group_state_name == "GroupStandby"


def test_home(host):
    r = host.ask(C.HOME)
    assert r.accepted and "FB_GroupHome" in r.text, r.text
    s = host.wait_for(lambda s: s.ready, 30, "homed and ready")
    assert s.homed and s.phase_name == "PhaseReady"
    assert norm(s.pos, [0, 0, 0.7]) < 1e-3


@pytest.mark.parametrize("what,fields,error", [
    ("NaN pick point", dict(p1=[float("nan"), 0.0, 0.75], p2=P2), "ErrNotFinite"),
    ("unreachable place point", dict(p1=P1, p2=[0.0, 0.0, 1.6]), None),
    ("lift out of range", dict(p1=P1, p2=P2, height=-1.0), "ErrHeightOutOfRange"),
])
def test_auto_with_bad_parameters_is_refused(host, what, fields, error):
    fields.setdefault("height", 0.025)
    r = host.ask(C.AUTO, dwell=0.05, **fields)
    assert not r.accepted, what
    assert r.error_id != 0 and (error is None or r.error_name == error), (what, r.error_name, r.text)
    time.sleep(0.1)
    s = host.last()
    assert s.group_state_name == "GroupStandby" and s.ready, what  # nothing moved
    assert norm(s.pos, [0, 0, 0.7]) < 1e-3


def test_variable_service(host):
    r = host.var(var_request_t.LIST, filter="g_hoststatus.", limit=500)
    assert r.ok and r.total == r.n and r.total > 10
    assert "G_HostStatus.Phase" in r.names
    assert r.values[r.names.index("G_HostStatus.Phase")] == "PhaseReady"
    r = host.var(var_request_t.READ, names=["G_HostStatus.Ready", "G_HostCmd.Height"])
    assert r.ok and r.values[0] == "TRUE"
    r = host.var(var_request_t.READ, names=["G_HostStatus.Redy"])
    assert not r.ok and "unknown variable" in r.error and "G_HostStatus.Ready" in r.error
    r = host.var(var_request_t.WRITE, names=["G_HostCmd.Cycles"], values=["many"])
    assert not r.ok and r.error
    r = host.var(var_request_t.FORCE, names=["G_HostCmd.StopTime"], values=["0.3"])
    assert r.ok and r.forced == [True]
    time.sleep(0.05)
    r = host.var(var_request_t.READ, names=["G_HostCmd.StopTime"])
    assert r.ok and float(r.values[0]) == 0.3 and r.forced == [True]
    r = host.var(var_request_t.UNFORCE, names=["G_HostCmd.StopTime"])
    assert r.ok and r.forced == [False]
    r = host.var(var_request_t.WRITE, names=["G_HostCmd.StopTime"], values=["0"])
    assert r.ok


def test_teach_stores_the_measured_position(host):
    r = host.ask(C.TEACH, teach_slot=2)
    assert r.accepted and r.text.startswith("P2 = ["), r.text
    time.sleep(0.1)
    s = host.last()
    assert norm(s.p2, s.pos) < 1e-3
    r = host.ask(C.TEACH, teach_slot=3)
    assert not r.accepted


def test_bad_input_is_dropped_and_counted_and_the_motion_task_unaffected(host):
    before = host.last()
    good = command_t()
    good.host, good.seq, good.kind = "bad-input", 10, C.JOG_STOP
    data = good.encode()
    host.raw("DELTAPLC_COMMAND", data[:-7])                       # truncated
    host.raw("DELTAPLC_COMMAND", data + b"\0" * 8)                # trailing bytes
    host.raw("DELTAPLC_COMMAND", data[:8] + b"\x55" * 5000)       # oversized
    wrong = reply_t()
    wrong.host, wrong.seq = "bad-input", 11
    host.raw("DELTAPLC_COMMAND", wrong.encode())                  # another type's fingerprint
    host.raw("DELTAPLC_COMMAND", b"\x01\x02\x03")                 # garbage
    host.raw("DELTAPLC_HEARTBEAT", b"\xff" * 12)
    host.raw("DELTAPLC_VAR_REQUEST", data)
    # a replayed (old) sequence number: no reply, counted
    seq = host.command(C.JOG_STOP)
    assert host.reply(seq).accepted
    host.command(C.JOG_STOP, seq=seq)
    host.command(C.JOG_STOP, seq=seq - 1000)
    # a flood: 400 commands from one host within well under 2 s (1 ms apart: the kernel's socket
    # buffer keeps them all); the rate limit (100/s, burst 100) admits at most 100 + 100/s x duration
    flood = Host("flooder")
    seqs = []
    t0 = time.time()
    for _ in range(400):
        seqs.append(flood.command(C.JOG_STOP))
        time.sleep(0.001)
    duration = time.time() - t0
    time.sleep(0.5)
    answered = sum(1 for s in seqs if (flood.name, s) in flood.replies)
    flood.close()
    time.sleep(0.3)
    after = host.last()
    assert after.rx_malformed - before.rx_malformed == 7
    assert after.rx_replayed - before.rx_replayed == 2
    dropped = after.rx_flood - before.rx_flood
    assert answered >= 100 and answered <= 100 + 100 * duration + 5, (dropped, answered, duration)
    assert answered + dropped == 400, (answered, dropped)  # each one answered or dropped and counted
    with host.lock:
        assert len(host.replies[(host.name, seq)]) == 1
    # the robot and the motion task did not notice
    assert after.group_state_name == "GroupStandby" and after.ready
    assert after.tasks[0].overruns == before.tasks[0].overruns
    assert after.snapshots_dropped == before.snapshots_dropped


def test_jog_is_hold_to_run(host):
    q0 = host.last().q[0]
    r = host.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=1, jog_velocity=0.2)
    assert r.accepted, r.text
    for _ in range(5):  # held: repeated every 100 ms
        time.sleep(0.1)
        assert host.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=1, jog_velocity=0.2).accepted
    assert host.last().phase_name == "PhaseManual"
    assert host.ask(C.JOG_STOP).accepted
    s = host.wait_for(lambda s: s.group_state_name == "GroupStandby", 3, "jog ended")
    assert s.q[0] - q0 > 0.05, (q0, s.q[0])
    time.sleep(0.05)  # FB_Jog.Done comes one cycle after GroupStandby; a jog before it is refused as busy
    # released by silence: one jog and no repetition ends by itself (300 ms)
    r = host.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=1, jog_velocity=-0.2)
    assert r.accepted, r.text
    t0 = time.time()
    host.wait_for(lambda s: s.phase_name == "PhaseManual", 2, "jogging")
    host.wait_for(lambda s: s.group_state_name == "GroupStandby", 3, "jog ended without refresh")
    assert time.time() - t0 < 2.0
    # Cartesian: the platform along z (needs Ready)
    time.sleep(0.05)
    p0 = host.last().pos
    assert host.ask(C.JOG, jog_mode=C.JOG_CARTESIAN, jog_axis=3, jog_velocity=0.02).accepted
    for _ in range(5):
        time.sleep(0.1)
        host.command(C.JOG, jog_mode=C.JOG_CARTESIAN, jog_axis=3, jog_velocity=0.02)
    assert host.ask(C.JOG_STOP).accepted
    s = host.wait_for(lambda s: s.group_state_name == "GroupStandby", 3, "Cartesian jog ended")
    assert s.pos[2] - p0[2] > 0.004 and norm(s.pos[:2], p0[:2]) < 1e-3, (p0, s.pos)  # along z only
    time.sleep(0.05)
    # back to the origin for the next tests
    assert host.ask(C.HOME).accepted
    host.wait_for(lambda s: s.ready and s.group_state_name == "GroupStandby" and norm(s.pos, [0, 0, 0.7]) < 1e-3,
                  15, "back at the origin")


def test_a_jogging_host_without_heartbeat_is_stopped(host):
    """Hold-to-run needs a live host: a host that repeats JOG but sends no heartbeat has its jog
    refreshes refused once its heartbeat is missing for the deadman time (500 ms), and the jog ends
    300 ms later, although the host keeps holding and another host beats all along."""
    silent = Host("silent-jogger", heartbeat=False)
    try:
        r = silent.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=2, jog_velocity=0.1)
        assert r.accepted, r.text  # the deadman counts from the first contact
        t0 = time.time()
        silent.wait_for(lambda s: s.phase_name == "PhaseManual", 2, "jogging")
        stopped = None
        while time.time() - t0 < 2.5:  # held every 100 ms
            silent.command(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=2, jog_velocity=0.1)
            time.sleep(0.1)
            if stopped is None and host.last().group_state_name == "GroupStandby":
                stopped = time.time() - t0
        assert stopped is not None and 0.5 < stopped < 2.0, stopped
        r = silent.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=2, jog_velocity=0.1)
        assert not r.accepted and r.text == "jog refused: no heartbeat from this host for > 500 ms", r.text
        silent.heartbeat_on = True  # alive again: it may jog
        time.sleep(0.3)
        assert silent.ask(C.JOG, jog_mode=C.JOG_JOINT, jog_axis=2, jog_velocity=-0.1).accepted
        assert silent.ask(C.JOG_STOP).accepted
    finally:
        silent.close()
    host.wait_for(lambda s: s.group_state_name == "GroupStandby", 3, "jog ended")
    time.sleep(0.05)
    assert host.ask(C.HOME).accepted
    host.wait_for(lambda s: s.ready and s.group_state_name == "GroupStandby" and norm(s.pos, [0, 0, 0.7]) < 1e-3,
                  15, "back at the origin")


def test_deadman_stops_at_the_end_of_the_stroke(host):
    owner = Host("deadman-host")
    try:
        r = owner.ask(C.AUTO, p1=P1, p2=P2, height=0.025, dwell=0.05)
        assert r.accepted, r.text
        owner.wait_for(lambda s: s.picks >= 1, 10, "one round trip")
        assert owner.last().auto_owner == "deadman-host"
        owner.heartbeat_on = False
        t_lost = time.time()
        s = host.wait_for(lambda s: s.group_state_name == "GroupStandby", 5, "deadman stop")
        dt = time.time() - t_lost
        assert 0.45 < dt < 3.0, dt
        with host.lock:
            alarms = [a for a in host.alarms if a.id == 4000 and a.event == 1]
        assert alarms and "deadman-host" in alarms[-1].text
        # at rest at one end of the stroke (P1 or P2), not somewhere on the path
        assert min(norm(s.pos, P1), norm(s.pos, P2)) < 2e-3, s.pos
        assert s.ready and s.auto_owner == ""
    finally:
        owner.close()


def test_auto_and_stop(host):
    r = host.ask(C.AUTO, p1=P1, p2=P2, height=0.025, dwell=0.05)
    assert r.accepted, r.text
    s = host.wait_for(lambda s: s.phase_name == "PhaseAuto", 5, "auto")
    assert s.auto_owner == "test-host"
    host.wait_for(lambda s: s.stroke_time_s > 0.1, 5, "plan in use")
    r = host.ask(C.AUTO, p1=P1, p2=P2, height=0.025, dwell=0.05)
    assert not r.accepted  # already running
    time.sleep(0.5)
    assert host.last().tracking_error_m < 2e-3
    assert max(abs(x) for x in host.last().torque_pct) <= 150.0 + 1e-9
    r = host.ask(C.STOP)
    assert r.accepted, r.text
    host.wait_for(lambda s: s.group_state_name == "GroupStandby" and s.ready, 5, "stopped")


def test_estop_reset_and_alarms(host):
    r = host.ask(C.ESTOP)
    assert r.accepted, r.text
    s = host.wait_for(lambda s: s.group_state_name == "GroupErrorStop", 2, "error stop")
    assert s.estop and s.soft_estop and s.error_name == "ErrEStop"
    r = host.ask(C.HOME)
    assert not r.accepted and r.error_id != 0
    r = host.ask(C.RESET)
    assert r.accepted, r.text
    s = host.wait_for(lambda s: s.group_state_name != "GroupErrorStop" and not s.estop, 5, "reset")
    assert not s.soft_estop
    with host.lock:
        ev = [(a.id, a.event) for a in host.alarms]
    assert (2000, 1) in ev and (2000, 2) in ev and (1021, 1) in ev and (1021, 2) in ev, ev
    r = host.ask(C.ACK_ALARM, alarm_id=2000)
    assert r.accepted, r.text
    r = host.ask(C.ACK_ALARM, alarm_id=2000)
    assert not r.accepted  # cleared and acknowledged: gone
    with host.lock:
        assert (2000, 3) in [(a.id, a.event) for a in host.alarms]
    assert host.ask(C.POWER_OFF).accepted
    host.wait_for(lambda s: not s.power_on, 3, "power off")

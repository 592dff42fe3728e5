"""The HMI gateway: LCM (deltaplc-runtime's host interface) <-> WebSocket, plus the page.

Towards the browsers it sends the newest value per channel at a capped rate (default 60 Hz) and
never queues a backlog: when a browser's socket still holds unsent data (a slow browser), that
tick is skipped and counted. Events (replies, alarms, variable answers) go to a bounded queue per
browser (overflow counted). TCP_NODELAY on every connection.

Security: users with roles (users.py), session cookie HttpOnly + SameSite=Strict, the WebSocket's
Origin must be this server, every command is checked against the role here (and the PLC validates
it again), every command and login goes to the audit log (JSON lines).
"""
import array
import asyncio
import collections
import fcntl
import json
import math
import os
import secrets
import socket
import struct
import sys
import termios
import time

import lcm
from aiohttp import web, WSMsgType

from . import users as userdb
from . import download_route
from .login_limit import LoginLimiter

CH_STATUS, CH_ALARM, CH_REPLY = "DELTAPLC_STATUS", "DELTAPLC_ALARM", "DELTAPLC_REPLY"
CH_COMMAND, CH_HEARTBEAT = "DELTAPLC_COMMAND", "DELTAPLC_HEARTBEAT"
CH_VAR_REQUEST, CH_VAR_REPLY = "DELTAPLC_VAR_REQUEST", "DELTAPLC_VAR_REPLY"

SESSION_COOKIE = "deltaplc_session"
SESSION_SECONDS = 8 * 3600
EVENT_QUEUE = 256
SLOW_BYTES = 64 * 1024  # unsent bytes above which a browser is "slow" and the tick is dropped
MAX_UNACKED = 3  # status ticks a page may have received but not yet processed (its own queue)
COMMAND_ROLES = ("operator", "engineer")
GEOMETRY_VARS = ["G_Config.Geo.BaseRadius", "G_Config.Geo.ActiveArm", "G_Config.Geo.PassiveArm",
                 "G_Config.Geo.PlatformRadius", "G_Config.Geo.Azimuth[1]", "G_Config.Geo.Azimuth[2]",
                 "G_Config.Geo.Azimuth[3]"]


def types():
    """The lcm-gen Python bindings (build/lcmtypes/python, on sys.path by the launcher)."""
    import deltaplc  # noqa: F401  (generated package)
    from deltaplc import (alarm_t, command_t, heartbeat_t, reply_t, status_t, var_reply_t,
                          var_request_t)
    return dict(alarm_t=alarm_t, command_t=command_t, heartbeat_t=heartbeat_t, reply_t=reply_t,
                status_t=status_t, var_reply_t=var_reply_t, var_request_t=var_request_t)


def _num(x):
    return x if math.isfinite(x) else None


def status_json(s):
    return {
        "seq": s.seq, "utime": s.utime, "sampled_utime": s.sampled_utime, "t": s.task_time_ns * 1e-9,
        "state": s.group_state, "state_name": s.group_state_name, "phase": s.phase, "phase_name": s.phase_name,
        "power_on": s.power_on, "homed": s.homed, "ready": s.ready, "estop": s.estop, "soft_estop": s.soft_estop,
        "error_id": s.error_id, "error_name": s.error_name, "cmd_error_id": s.cmd_error_id,
        "cmd_error_name": s.cmd_error_name,
        "q": [_num(v) for v in s.q], "qd": [_num(v) for v in s.qd], "torque_pct": [_num(v) for v in s.torque_pct],
        "pos": [_num(v) for v in s.pos], "cmd_pos": [_num(v) for v in s.cmd_pos],
        "tracking_error_mm": _num(s.tracking_error_m * 1e3), "picks": s.picks,
        "stroke_time_s": _num(s.stroke_time_s), "plan_af": _num(s.plan_af), "motion_cycles": s.motion_cycles,
        "p1": [_num(v) for v in s.p1], "p2": [_num(v) for v in s.p2], "height": _num(s.height),
        "auto_owner": s.auto_owner, "deadman_ms": s.deadman_ms, "status_rate_hz": s.status_rate_hz,
        "tasks": [{"name": t.name, "interval_ns": t.interval_ns, "cycles": t.cycles, "overruns": t.overruns,
                   "exec_p50_us": t.exec_p50_ns / 1e3, "exec_p99_us": t.exec_p99_ns / 1e3,
                   "exec_max_us": t.exec_max_ns / 1e3, "jitter_p99_us": t.jitter_p99_ns / 1e3,
                   "jitter_max_us": t.jitter_max_ns / 1e3} for t in s.tasks],
        "bridge": {"rx_commands": s.rx_commands, "rx_malformed": s.rx_malformed, "rx_replayed": s.rx_replayed,
                   "rx_flood": s.rx_flood, "snapshots_dropped": s.snapshots_dropped},
    }


KINDS = {"power_on": "POWER_ON", "power_off": "POWER_OFF", "home": "HOME", "auto": "AUTO", "stop": "STOP",
         "estop": "ESTOP", "reset": "RESET", "jog": "JOG", "jog_stop": "JOG_STOP", "teach": "TEACH",
         "ack_alarm": "ACK_ALARM"}
VAR_OPS = {"list": "LIST", "read": "READ", "write": "WRITE", "force": "FORCE", "unforce": "UNFORCE"}


def unsent_bytes(transport, sock):
    """What a browser has not taken yet: the transport's buffer plus the kernel's send queue."""
    n = transport.get_write_buffer_size() if transport is not None else 0
    if sock is not None:
        buf = array.array("i", [0])
        try:
            fcntl.ioctl(sock.fileno(), termios.TIOCOUTQ, buf)
            n += buf[0]
        except OSError:
            pass
    return n


class BadRequest(ValueError):
    pass


def _float(v, what):
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise BadRequest(f"{what}: a number expected")
    try:
        return float(v)  # "nan" and "inf" pass: the PLC validates the values
    except ValueError:
        raise BadRequest(f"{what}: '{v}' is not a number")


def _vec(v, what):
    if not isinstance(v, list) or len(v) != 3:
        raise BadRequest(f"{what}: three numbers expected")
    return [_float(x, what) for x in v]


def _int(v, what, lo, hi):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or v != int(v) or not lo <= v <= hi:
        raise BadRequest(f"{what}: an integer in {lo}..{hi} expected")
    return int(v)


class Client:
    _next = 0

    def __init__(self, ws, request, user, role):
        Client._next += 1
        self.ws, self.request, self.user, self.role = ws, request, user, role
        self.host = f"hmi-{user}-{os.getpid()}-{Client._next}-{secrets.token_hex(3)}"
        self.sent = {}
        self.events = collections.deque()
        self.dropped_ticks = 0
        self.dropped_events = 0
        self.wake = asyncio.Event()
        self.last_seen = time.monotonic()  # the browser's last heartbeat (or any message)
        self.tick = 0  # status ticks sent; the page acknowledges each one it has processed
        self.acked = 0

    def event(self, msg):
        if len(self.events) >= EVENT_QUEUE:
            self.dropped_events += 1
            return
        self.events.append(msg)


class Gateway:
    def __init__(self, lcm_url, users_file, audit_file, web_dir, rate_hz=60.0, replay=False, tls=False,
                 command_timeout=5.0, browser_timeout=1.5, login_failures=5):
        self.t = types()
        self.url = lcm_url
        self.users_file, self.audit_file, self.web_dir = users_file, audit_file, web_dir
        self.rate_hz, self.replay, self.tls = rate_hz, replay, tls
        self.command_timeout = command_timeout
        self.browser_timeout = browser_timeout
        self.sessions = {}
        self.login_limit = LoginLimiter(failures=login_failures)
        self.clients = set()
        self.latest = {}  # channel -> [version, payload (raw bytes or dict), cached json]
        self.alarm_history = collections.deque(maxlen=500)
        self.active_alarms = {}
        self.pending = {}  # (host, seq) -> (client, id, audit record, deadline)
        self.var_pending = {}
        self.geometry = None
        self.seq = time.time_ns() // 1000  # grows across restarts too (the runtime drops replays)
        self.stats = collections.Counter()
        self.last_status_seq = None
        self.gw_host = f"hmi-gateway-{os.getpid()}-{secrets.token_hex(3)}"
        self.lc = None

    # ------------------------------------------------------------------ LCM side
    def start_lcm(self, loop):
        self.lc = lcm.LCM(self.url) if self.url else lcm.LCM()
        # LCM keeps 30 messages per subscription by default and drops silently beyond: at 1 kHz that
        # is 30 ms of a busy event loop. 2 s of room instead; the sequence numbers count real losses.
        for ch, fn in ((CH_STATUS, self.on_status), (CH_ALARM, self.on_alarm), (CH_REPLY, self.on_reply),
                       (CH_VAR_REPLY, self.on_var_reply)):
            self.lc.subscribe(ch, fn).set_queue_capacity(2000)
        loop.add_reader(self.lc.fileno(), self.lc.handle)

    def next_seq(self):
        self.seq += 1
        return self.seq

    def on_status(self, channel, data):
        # only the header is parsed here (1 kHz in): fingerprint, utime, seq, task time, sampled utime
        if len(data) < 40:
            self.stats["status_malformed"] += 1
            return
        _, seq, _, sampled = struct.unpack_from(">qqqq", data, 8)
        now_us = time.time_ns() // 1000
        self.stats["status_in"] += 1
        if self.last_status_seq is not None and seq > self.last_status_seq + 1:
            self.stats["status_lost"] += seq - self.last_status_seq - 1
        self.last_status_seq = seq
        self.stats["lcm_latency_us_sum"] += now_us - sampled
        entry = self.latest.get(CH_STATUS)
        version = entry[0] + 1 if entry else 1
        self.latest[CH_STATUS] = [version, data, None]
        if self.geometry is None and self.stats["status_in"] % 50 == 1:
            self.request_geometry()

    def status_payload(self):
        entry = self.latest.get(CH_STATUS)
        if entry is None:
            return 0, None
        if entry[2] is None:
            try:
                entry[2] = json.dumps({"t": "status", "s": status_json(self.t["status_t"].decode(entry[1]))})
            except Exception:  # a message that decodes as no status_t: dropped, counted
                self.stats["status_malformed"] += 1
                entry[2] = "null"
        return entry[0], entry[2]

    def on_alarm(self, channel, data):
        try:
            a = self.t["alarm_t"].decode(data)
        except Exception:
            self.stats["lcm_malformed"] += 1
            return
        ev = {1: "raised", 2: "cleared", 3: "acknowledged"}.get(a.event, "?")
        rec = {"id": a.id, "event": ev, "text": a.text, "error_id": a.error_id, "utime": a.utime,
               "task_time_s": a.task_time_ns * 1e-9, "by": a.by}
        self.alarm_history.append(rec)
        cur = self.active_alarms.get(a.id, {"id": a.id, "text": a.text, "active": True, "acked": False,
                                              "raised_utime": a.utime})
        if ev == "raised":
            cur = {"id": a.id, "text": a.text, "active": True, "acked": False, "raised_utime": a.utime}
        elif ev == "cleared":
            cur["active"] = False
        elif ev == "acknowledged":
            cur["acked"] = True
        if not cur["active"] and cur["acked"]:
            self.active_alarms.pop(a.id, None)
        else:
            self.active_alarms[a.id] = cur
        msg = {"t": "alarm", "a": rec, "active": list(self.active_alarms.values())}
        for c in self.clients:
            c.event(msg)
            c.wake.set()

    def on_reply(self, channel, data):
        try:
            r = self.t["reply_t"].decode(data)
        except Exception:
            self.stats["lcm_malformed"] += 1
            return
        p = self.pending.pop((r.host, r.seq), None)
        if p is None:
            return  # another gateway's, or late
        client, cid, rec, _ = p
        self.finish(client, cid, rec, r.accepted, r.error_name if r.error_id else "", r.text)

    def on_var_reply(self, channel, data):
        try:
            r = self.t["var_reply_t"].decode(data)
        except Exception:
            self.stats["lcm_malformed"] += 1
            return
        if r.host == self.gw_host and r.ok and self.geometry is None and r.n == len(GEOMETRY_VARS):
            v = [float(x) for x in r.values]
            self.geometry = {"R": v[0], "a": v[1], "b": v[2], "r": v[3], "azimuth": v[4:7]}
            for c in self.clients:
                c.event({"t": "geometry", "g": self.geometry})
                c.wake.set()
            return
        p = self.var_pending.pop((r.host, r.seq), None)
        if p is None:
            return
        client, cid, rec = p
        if rec is not None:
            rec.update(result="ok" if r.ok else "error", error=r.error)
            self.audit(rec)
        client.event({"t": "var", "id": cid, "ok": r.ok, "error": r.error, "total": r.total,
                      "vars": [{"name": n, "type": t, "value": v, "forced": f}
                               for n, t, v, f in zip(r.names, r.types, r.values, r.forced)]})
        client.wake.set()

    def request_geometry(self):
        m = self.t["var_request_t"]()
        m.utime, m.host, m.user, m.seq = time.time_ns() // 1000, self.gw_host, "gateway", self.next_seq()
        m.op = self.t["var_request_t"].READ
        m.names = list(GEOMETRY_VARS)
        m.values = [""] * len(GEOMETRY_VARS)
        m.n = len(m.names)
        self.lc.publish(CH_VAR_REQUEST, m.encode())

    # ------------------------------------------------------------------ audit
    def audit(self, rec):
        rec.setdefault("time", time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime()) + f".{int(time.time() * 1000) % 1000:03d}Z")
        os.makedirs(os.path.dirname(os.path.abspath(self.audit_file)), exist_ok=True)
        with open(self.audit_file, "a") as f:
            f.write(json.dumps(rec, sort_keys=True) + "\n")

    def finish(self, client, cid, rec, accepted, error, text):
        rec.update(result="accepted" if accepted else "rejected", error=error, text=text)
        self.audit(rec)
        self.stats["replies_accepted" if accepted else "replies_rejected"] += 1
        client.event({"t": "reply", "id": cid, "kind": rec.get("command"), "accepted": accepted, "error": error,
                      "text": text})
        client.wake.set()

    # ------------------------------------------------------------------ browser -> LCM
    def command(self, client, msg):
        cid = msg.get("id")
        kind = msg.get("kind")
        rec = {"user": client.user, "role": client.role, "host": client.host, "command": kind,
               "params": {k: v for k, v in msg.items() if k not in ("t", "id", "kind")}}
        if kind not in KINDS:
            self.stats["ws_bad_request"] += 1
            return self.finish(client, cid, rec, False, "BadRequest", f"unknown command '{kind}'")
        if client.role not in COMMAND_ROLES:
            self.stats["refused_role"] += 1
            return self.finish(client, cid, rec, False, "Forbidden",
                               f"role '{client.role}' may not command the robot (operator or engineer)")
        if self.replay:
            self.stats["refused_replay"] += 1
            return self.finish(client, cid, rec, False, "Replay", "replay of a recorded session: commands are off")
        C = self.t["command_t"]
        m = C()
        try:
            m.kind = getattr(C, KINDS[kind])
            if kind == "auto":
                m.use_taught = bool(msg.get("use_taught", False))
                if not m.use_taught:
                    m.p1 = _vec(msg.get("p1"), "p1")
                    m.p2 = _vec(msg.get("p2"), "p2")
                m.height = _float(msg.get("height", 0.025), "height")
                m.motion_time = 0.0 if msg.get("period", "optimal") == "optimal" else _float(msg.get("period"), "period")
                m.dwell = _float(msg.get("dwell", 0.05), "dwell")
                m.cycles = _int(msg.get("cycles", 0), "cycles", 0, 10 ** 6)
            elif kind == "jog":
                m.jog_mode = C.JOG_CARTESIAN if msg.get("mode") == "cartesian" else C.JOG_JOINT
                m.jog_axis = _int(msg.get("axis"), "axis", 1, 3)
                m.jog_velocity = _float(msg.get("velocity"), "velocity")
            elif kind == "teach":
                m.teach_slot = _int(msg.get("slot"), "slot", 1, 2)
            elif kind == "ack_alarm":
                m.alarm_id = _int(msg.get("alarm"), "alarm", 0, 2 ** 31 - 1)
        except BadRequest as e:
            self.stats["ws_bad_request"] += 1
            return self.finish(client, cid, rec, False, "BadRequest", str(e))
        m.utime, m.host, m.user, m.seq = time.time_ns() // 1000, client.host, client.user, self.next_seq()
        rec["seq"] = m.seq
        self.pending[(m.host, m.seq)] = (client, cid, rec, time.monotonic() + self.command_timeout)
        self.stats["commands_sent"] += 1
        self.lc.publish(CH_COMMAND, m.encode())

    def var_request(self, client, msg):
        cid = msg.get("id")
        op = msg.get("op")
        V = self.t["var_request_t"]
        if op not in VAR_OPS:
            self.stats["ws_bad_request"] += 1
            client.event({"t": "var", "id": cid, "ok": False, "error": f"unknown operation '{op}'", "vars": []})
            return
        rec = None
        if op in ("write", "force", "unforce"):
            rec = {"user": client.user, "role": client.role, "host": client.host, "command": "var_" + op,
                   "params": {"names": msg.get("names"), "values": msg.get("values")}}
            if client.role != "engineer" or self.replay:
                self.stats["refused_role"] += 1
                rec.update(result="rejected", error="Forbidden")
                self.audit(rec)
                client.event({"t": "var", "id": cid, "ok": False, "vars": [],
                              "error": "replay: commands are off" if self.replay else
                              f"role '{client.role}' may not write or force variables (engineer)"})
                return
        names = msg.get("names") or []
        values = msg.get("values") or ([""] * len(names))
        if (not isinstance(names, list) or not isinstance(values, list) or len(names) != len(values)
                or len(names) > 200 or not all(isinstance(x, str) for x in names + values)):
            self.stats["ws_bad_request"] += 1
            client.event({"t": "var", "id": cid, "ok": False, "error": "names/values: lists of strings", "vars": []})
            return
        m = V()
        m.utime, m.host, m.user, m.seq = time.time_ns() // 1000, client.host, client.user, self.next_seq()
        m.op = getattr(V, VAR_OPS[op])
        m.filter = str(msg.get("filter", ""))[:200]
        m.offset = _int(msg.get("offset", 0), "offset", 0, 10 ** 7) if isinstance(msg.get("offset", 0), int) else 0
        m.limit = 200 if not isinstance(msg.get("limit"), int) else max(1, min(500, msg["limit"]))
        m.names, m.values, m.n = names, values, len(names)
        self.var_pending[(m.host, m.seq)] = (client, cid, rec)
        self.lc.publish(CH_VAR_REQUEST, m.encode())

    async def plan_preview(self, client, msg):
        """The plan before start: `deltaplc plan` (the compiled ST planner FB_TimeOptimalPickPlace, with
        the friction model) for the typed P1/P2/lift: stroke time, Af, peak joint torque."""
        cid = msg.get("id")
        tool = os.environ.get("DELTAPLC_TOOL", "")
        try:
            p1, p2 = _vec(msg.get("p1"), "p1"), _vec(msg.get("p2"), "p2")
            h = _float(msg.get("height"), "height")
            if not tool:
                raise BadRequest("plan preview needs the deltaplc tool (run the gateway with `deltaplc hmi serve`)")
            fmt = lambda v: ",".join(repr(x) for x in v)
            proc = await asyncio.create_subprocess_exec(
                tool, "plan", "--from", fmt(p1), "--to", fmt(p2), "--height", repr(h), "--friction", "--json",
                stdout=asyncio.subprocess.PIPE, stderr=asyncio.subprocess.PIPE)
            out, err = await asyncio.wait_for(proc.communicate(), 10)
            if proc.returncode == 2:
                raise BadRequest(err.decode().strip().splitlines()[-1] if err else "bad parameters")
            r = json.loads(out)
            ans = {"t": "plan", "id": cid, "ok": r.get("ok", False), "error": r.get("error"),
                   "T": r.get("T"), "Af": r.get("Af"),
                   "peak_torque_pct": [abs(x) / 36.358 * 100 for x in r.get("peak_torque", [])],
                   "binding": r.get("binding_constraint")}
        except (BadRequest, ValueError, asyncio.TimeoutError, OSError) as e:
            ans = {"t": "plan", "id": cid, "ok": False, "error": str(e) or type(e).__name__}
        client.event(ans)
        client.wake.set()

    def heartbeat(self, client):
        hb = self.t["heartbeat_t"]()
        hb.utime, hb.host, hb.seq = time.time_ns() // 1000, client.host, self.next_seq()
        self.lc.publish(CH_HEARTBEAT, hb.encode())

    async def heartbeats(self):
        """The runtime's heartbeat for every session (LCM host) whose page is alive: 10 Hz, as long as
        its browser was heard within browser_timeout (a page busy drawing may stall its own timers
        longer than the runtime's 500 ms deadman; a closed or dead page stops them)."""
        while True:
            await asyncio.sleep(0.1)
            now = time.monotonic()
            for c in list(self.clients):
                if now - c.last_seen <= self.browser_timeout:
                    self.heartbeat(c)

    async def expire(self):
        while True:
            await asyncio.sleep(0.2)
            now = time.monotonic()
            for key, (client, cid, rec, deadline) in list(self.pending.items()):
                if now > deadline:
                    del self.pending[key]
                    self.stats["replies_missing"] += 1
                    self.finish(client, cid, rec, False, "NoReply", "no reply from the runtime")
            for tok, (_, _, exp) in list(self.sessions.items()):
                if now > exp:
                    del self.sessions[tok]

    # ------------------------------------------------------------------ HTTP
    def session(self, request):
        tok = request.cookies.get(SESSION_COOKIE)
        s = self.sessions.get(tok) if tok else None
        return (s[0], s[1]) if s else None

    async def page(self, request):
        if not self.session(request):
            raise web.HTTPSeeOther("/login")
        return web.FileResponse(os.path.join(self.web_dir, "index.html"))

    async def login_page(self, request):
        return web.FileResponse(os.path.join(self.web_dir, "login.html"))

    async def login(self, request):
        form = await request.post()
        name, password = str(form.get("user", ""))[:64], str(form.get("password", ""))
        wait = self.login_limit.retry_after(name, request.remote)
        if wait > 0:  # refused before the password is looked at
            retry = math.ceil(wait)
            text = f"too many failed logins for this user or from this address: try again in {retry} s"
            self.audit({"user": name, "command": "login", "result": "rejected", "text": text,
                        "remote": request.remote})
            self.stats["login_locked"] += 1
            raise web.HTTPTooManyRequests(text=text + "\n", headers={"Retry-After": str(retry)})
        role = userdb.authenticate(userdb.load(self.users_file), name, password)
        self.audit({"user": name, "command": "login", "result": "accepted" if role else "rejected",
                    "remote": request.remote})
        if not role:
            self.stats["login_failed"] += 1
            self.login_limit.failed(name, request.remote)
            raise web.HTTPSeeOther("/login?failed=1")
        self.login_limit.succeeded(name)
        tok = secrets.token_urlsafe(32)
        self.sessions[tok] = (name, role, time.monotonic() + SESSION_SECONDS)
        resp = web.HTTPSeeOther("/")
        resp.set_cookie(SESSION_COOKIE, tok, httponly=True, samesite="Strict", secure=self.tls, path="/",
                        max_age=SESSION_SECONDS)
        return resp

    async def logout(self, request):
        tok = request.cookies.get(SESSION_COOKIE)
        self.sessions.pop(tok, None)
        resp = web.HTTPSeeOther("/login")
        resp.del_cookie(SESSION_COOKIE, path="/")
        return resp

    async def favicon(self, request):
        return web.Response(status=204)

    async def api_stats(self, request):
        if not self.session(request):
            raise web.HTTPUnauthorized()
        return web.json_response(self.all_stats())

    def all_stats(self):
        s = dict(self.stats)
        s["clients"] = len(self.clients)
        s["dropped_ticks"] = self.stats["dropped_ticks"] + sum(c.dropped_ticks for c in self.clients)
        s["dropped_events"] = self.stats["dropped_events"] + sum(c.dropped_events for c in self.clients)
        s["cpu_s"] = time.process_time()
        return s

    def origin_ok(self, request):
        origin = request.headers.get("Origin")
        if not origin:
            return False
        scheme = "https" if self.tls else "http"
        return origin == f"{scheme}://{request.host}"

    async def websocket(self, request):
        sess = self.session(request)
        if not sess:
            self.stats["ws_no_session"] += 1
            raise web.HTTPUnauthorized(text="log in first")
        if not self.origin_ok(request):
            self.stats["ws_bad_origin"] += 1
            raise web.HTTPForbidden(text="WebSocket Origin is not this server")
        ws = web.WebSocketResponse(max_msg_size=64 * 1024, heartbeat=None)
        await ws.prepare(request)
        sock = request.transport.get_extra_info("socket") if request.transport else None
        if sock is not None:
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        client = Client(ws, request, *sess)
        self.clients.add(client)
        client.event({"t": "hello", "user": client.user, "role": client.role, "host": client.host,
                      "replay": self.replay, "tls": self.tls, "rate_hz": self.rate_hz,
                      "alarms": list(self.active_alarms.values()), "history": list(self.alarm_history)[-100:]})
        if self.geometry:
            client.event({"t": "geometry", "g": self.geometry})
        sender = asyncio.ensure_future(self.sender(client))
        try:
            async for m in ws:
                if m.type != WSMsgType.TEXT:
                    if m.type == WSMsgType.BINARY:
                        self.stats["ws_bad_json"] += 1
                    continue
                try:
                    msg = json.loads(m.data)
                    if not isinstance(msg, dict):
                        raise ValueError("not an object")
                except ValueError:
                    self.stats["ws_bad_json"] += 1
                    client.event({"t": "error", "text": "malformed message (JSON object expected)"})
                    continue
                t = msg.get("t")
                client.last_seen = time.monotonic()
                if t == "ack":
                    n = msg.get("n")
                    if isinstance(n, int) and client.acked < n <= client.tick:
                        client.acked = n
                        client.wake.set()
                elif t == "hb":
                    pass
                elif t == "cmd":
                    self.command(client, msg)
                elif t == "var":
                    self.var_request(client, msg)
                elif t == "plan":
                    asyncio.ensure_future(self.plan_preview(client, msg))
                elif t == "stats":
                    client.event({"t": "stats", "s": self.all_stats()})
                else:
                    self.stats["ws_bad_request"] += 1
                    client.event({"t": "error", "text": f"unknown message type '{t}'"})
                client.wake.set()
        finally:
            sender.cancel()
            self.clients.discard(client)
            self.stats["dropped_ticks"] += client.dropped_ticks
            self.stats["dropped_events"] += client.dropped_events
        return ws

    async def sender(self, client):
        """Newest value per channel at the capped rate; events as they come; never a backlog."""
        period = 1.0 / self.rate_hz
        next_t = time.monotonic()
        transport = client.request.transport
        sock = transport.get_extra_info("socket") if transport is not None else None
        while not client.ws.closed:
            now = time.monotonic()
            if now < next_t:
                client.wake.clear()
                try:
                    await asyncio.wait_for(client.wake.wait(), next_t - now)
                except asyncio.TimeoutError:
                    pass
            batch = []
            while client.events:
                batch.append(json.dumps(client.events.popleft()))
            if time.monotonic() >= next_t:
                next_t = max(next_t + period, time.monotonic() - period)
                version, payload = self.status_payload()
                if version and version != client.sent.get(CH_STATUS):
                    if client.tick - client.acked >= MAX_UNACKED or unsent_bytes(transport, sock) > SLOW_BYTES:
                        client.dropped_ticks += 1  # slow browser: skip, the next tick has a newer value
                    else:
                        client.sent[CH_STATUS] = version
                        client.tick += 1
                        batch.append(f'{{"t":"tick","n":{client.tick}}}')
                        batch.append(payload)
            if batch:
                try:
                    await client.ws.send_str("[" + ",".join(batch) + "]")
                except (ConnectionError, RuntimeError):
                    return

    def app(self):
        app = web.Application(client_max_size=64 * 1024)
        app.add_routes([
            web.get("/", self.page),
            web.get("/login", self.login_page),
            web.post("/login", self.login),
            web.post("/logout", self.logout),
            web.get("/ws", self.websocket),
            web.get("/favicon.ico", self.favicon),
            web.get("/api/stats", self.api_stats),
            web.static("/static", self.web_dir),
        ])

        async def on_startup(app):
            loop = asyncio.get_running_loop()
            self.start_lcm(loop)
            app["expire"] = asyncio.ensure_future(self.expire())
            app["heartbeats"] = asyncio.ensure_future(self.heartbeats())

        async def on_cleanup(app):
            app["expire"].cancel()
            app["heartbeats"].cancel()
            if self.lc is not None:
                asyncio.get_running_loop().remove_reader(self.lc.fileno())

        app.on_startup.append(on_startup)
        app.on_cleanup.append(on_cleanup)
        download_route.add_routes(self, app)  # issue 11: the engineer's download
        return app


def serve(args):
    if not os.path.exists(os.path.join(args.web, "index.html")):
        sys.exit(f"deltaplc hmi: no front end in {args.web} (build it: cmake --build build --target hmi_web)")
    if not userdb.load(args.users):
        sys.exit(f"deltaplc hmi: no users in {args.users}: add one with `deltaplc hmi adduser NAME --role operator`")
    ssl_ctx = None
    if args.tls_cert:
        import ssl
        ssl_ctx = ssl.create_default_context(ssl.Purpose.CLIENT_AUTH)
        ssl_ctx.load_cert_chain(args.tls_cert, args.tls_key)
    else:
        print("deltaplc hmi: warning: no TLS (--tls-cert): passwords and the session cookie travel in clear; "
              + ("keep it on 127.0.0.1" if args.bind in ("127.0.0.1", "localhost", "::1") else
                 f"and it listens on {args.bind}"), file=sys.stderr)
    url = args.lcm if args.lcm != "default" else os.environ.get("LCM_DEFAULT_URL", "")
    gw = Gateway(url, args.users, args.audit, args.web, rate_hz=args.rate, replay=args.replay, tls=bool(ssl_ctx),
                 browser_timeout=args.browser_timeout, login_failures=args.login_failures)
    scheme = "https" if ssl_ctx else "http"
    print(f"deltaplc hmi: {scheme}://{args.bind}:{args.port}/ (LCM {url or 'default'}, {args.rate:g} Hz to browsers"
          + (", REPLAY: commands off" if args.replay else "") + ")", file=sys.stderr, flush=True)
    web.run_app(gw.app(), host=args.bind, port=args.port, ssl_context=ssl_ctx, print=None, access_log=None)

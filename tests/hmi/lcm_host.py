"""A host program on LCM for the tests and benchmarks: sends commands (one reply each), heartbeats,
variable requests, raw bytes; collects status, replies and alarms (lcmtypes/, package deltaplc)."""
import os
import sys
import threading
import time

BUILD = os.environ.get("DELTAPLC_BUILD", os.path.join(os.path.dirname(__file__), "..", "..", "build"))
sys.path.insert(0, os.path.join(BUILD, "lcmtypes", "python"))

import lcm  # noqa: E402
from deltaplc import (alarm_t, command_t, heartbeat_t, reply_t, status_t, var_reply_t,  # noqa: E402
                      var_request_t)

URL = "udpm://239.255.76.67:7667?ttl=0"


class Host:
    def __init__(self, name="test-host", url=URL, heartbeat=True):
        self.name = name
        self.lc = lcm.LCM(url)
        self.lock = threading.Condition()
        self.status = []
        self.status_rx_wall = []
        self.replies = {}
        self.var_replies = {}
        self.alarms = []
        self.seq = int(time.time() * 1e6)
        self.heartbeat_on = heartbeat
        self.running = True
        for ch, fn in (("DELTAPLC_STATUS", self._on_status), ("DELTAPLC_REPLY", self._on_reply),
                       ("DELTAPLC_ALARM", self._on_alarm), ("DELTAPLC_VAR_REPLY", self._on_var)):
            self.lc.subscribe(ch, fn).set_queue_capacity(5000)  # LCM's default (30) drops silently
        self.rx = threading.Thread(target=self._rx, daemon=True)
        self.rx.start()
        self.hb = threading.Thread(target=self._hb, daemon=True)
        self.hb.start()

    def close(self):
        self.running = False
        self.rx.join(1)
        self.hb.join(1)

    def _rx(self):
        while self.running:
            self.lc.handle_timeout(20)

    def _hb(self):
        n = 0
        while self.running:
            if self.heartbeat_on:
                m = heartbeat_t()
                m.utime, m.host, n = int(time.time() * 1e6), self.name, n + 1
                m.seq = n
                self.lc.publish("DELTAPLC_HEARTBEAT", m.encode())
            time.sleep(0.1)

    def _on_status(self, ch, data):
        s = status_t.decode(data)
        with self.lock:
            self.status.append(s)
            self.status_rx_wall.append(time.time())
            self.lock.notify_all()

    def _on_reply(self, ch, data):
        r = reply_t.decode(data)
        with self.lock:
            self.replies.setdefault((r.host, r.seq), []).append(r)
            self.lock.notify_all()

    def _on_alarm(self, ch, data):
        with self.lock:
            self.alarms.append(alarm_t.decode(data))
            self.lock.notify_all()

    def _on_var(self, ch, data):
        r = var_reply_t.decode(data)
        with self.lock:
            self.var_replies[(r.host, r.seq)] = r
            self.lock.notify_all()

    # ---- sending
    def next_seq(self):
        self.seq += 1
        return self.seq

    def command(self, kind, seq=None, **fields):
        m = command_t()
        m.utime, m.host, m.user, m.kind = int(time.time() * 1e6), self.name, "test", kind
        m.seq = self.next_seq() if seq is None else seq
        for k, v in fields.items():
            setattr(m, k, v)
        self.lc.publish("DELTAPLC_COMMAND", m.encode())
        return m.seq

    def ask(self, kind, timeout=5.0, **fields):
        """Sends a command and waits for its reply (exactly one is expected)."""
        s = self.command(kind, **fields)
        return self.reply(s, timeout)

    def reply(self, seq, timeout=5.0):
        end = time.time() + timeout
        with self.lock:
            while (self.name, seq) not in self.replies:
                if not self.lock.wait(max(0.0, end - time.time())):
                    raise TimeoutError(f"no reply to seq {seq}")
            return self.replies[(self.name, seq)][0]

    def var(self, op, names=(), values=None, filter="", offset=0, limit=100, timeout=5.0):
        m = var_request_t()
        m.utime, m.host, m.user, m.seq = int(time.time() * 1e6), self.name, "test", self.next_seq()
        m.op, m.filter, m.offset, m.limit = op, filter, offset, limit
        m.names = list(names)
        m.values = list(values) if values is not None else [""] * len(m.names)
        m.n = len(m.names)
        self.lc.publish("DELTAPLC_VAR_REQUEST", m.encode())
        end = time.time() + timeout
        with self.lock:
            while (self.name, m.seq) not in self.var_replies:
                if not self.lock.wait(max(0.0, end - time.time())):
                    raise TimeoutError("no variable reply")
            return self.var_replies[(self.name, m.seq)]

    def raw(self, channel, data):
        self.lc.publish(channel, data)

    # ---- waiting
    def last(self):
        with self.lock:
            return self.status[-1] if self.status else None

    def wait_for(self, pred, timeout=10.0, what="condition"):
        end = time.time() + timeout
        with self.lock:
            while True:
                if self.status and pred(self.status[-1]):
                    return self.status[-1]
                left = end - time.time()
                if left <= 0:
                    s = self.status[-1] if self.status else None
                    raise TimeoutError(f"{what}: not within {timeout} s (last: "
                                       f"{s.group_state_name if s else None}/{s.phase_name if s else None})")
                self.lock.wait(left)

"""Fixtures of the HMI tests: the runtime (deltaplc-runtime --lcm, paced, simulated robot) and the
gateway (deltaplc hmi serve) in this test's network namespace (in_netns.sh)."""
import os
import signal
import subprocess
import sys
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.path.abspath(os.environ.get("DELTAPLC_BUILD", os.path.join(HERE, "..", "..", "build")))
sys.path.insert(0, HERE)
RUNTIME = os.path.join(BUILD, "runtime", "deltaplc-runtime")
TOOL = os.path.join(BUILD, "tools", "deltaplc", "deltaplc")
OUT = os.path.join(BUILD, "hmi")


class Proc:
    def __init__(self, args, log):
        self.log_path = log
        self.log = open(log, "w")
        # Its own process group: PyPI lcm's lcm-logger/lcm-logplayer are Python wrappers that start the
        # real binary as a child, which a signal to the wrapper alone left running after the test.
        self.p = subprocess.Popen(args, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True)

    def _signal_group(self, sig):
        """True while a process of the group is left to signal."""
        try:
            os.killpg(self.p.pid, sig)
            return True
        except ProcessLookupError:
            return False

    def _group_alive(self):
        """A live (not zombie: an orphan's zombie may never be reaped here) process in the group."""
        for d in os.listdir("/proc"):
            if d.isdigit():
                try:
                    with open(f"/proc/{d}/stat") as f:
                        fields = f.read().rsplit(")", 1)[1].split()
                except OSError:
                    continue
                if int(fields[2]) == self.p.pid and fields[0] != "Z":
                    return True
        return False

    def stop(self, sig_timeout=15):
        if self.p.poll() is None:
            self._signal_group(signal.SIGTERM)  # SIGTERM: the runtime's controlled stop
            try:
                self.p.wait(sig_timeout)
            except subprocess.TimeoutExpired:
                self._signal_group(signal.SIGKILL)
                self.p.wait()
        end = time.time() + sig_timeout  # the rest of the group finishes its own SIGTERM handling
        while self._group_alive() and time.time() < end:
            time.sleep(0.02)
        self._signal_group(signal.SIGKILL)  # whatever of the group outlived that
        self.log.close()
        return self.p.returncode

    def output(self):
        with open(self.log_path) as f:
            return f.read()


def start_runtime(name, *extra):
    os.makedirs(OUT, exist_ok=True)
    return Proc([RUNTIME, "--pace", "--lcm", "udpm://239.255.76.67:7667?ttl=0", "--run-for", "600s", *extra],
                os.path.join(OUT, name + "-runtime.log"))


def start_gateway(name, users, audit, port=8080, *extra):
    p = Proc([TOOL, "hmi", "serve", "--users", users, "--audit", audit, "--port", str(port), *extra],
             os.path.join(OUT, name + "-gateway.log"))
    import urllib.request
    for _ in range(100):
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/login", timeout=1)
            return p
        except OSError:
            time.sleep(0.1)
    raise RuntimeError("the gateway did not start: " + p.output())


def add_user(users, name, role, password):
    subprocess.run([TOOL, "hmi", "adduser", name, "--role", role, "--users", users, "--password-stdin"],
                   input=password + "\n", text=True, check=True, capture_output=True)


def fresh_users(users, audit, extra=(("eng", "engineer", "engineer-pass"),)):
    """A new users file (op/operator, view/viewer and EXTRA as (name, role, password)) and no audit log."""
    os.makedirs(OUT, exist_ok=True)
    for f in (users, audit):
        if os.path.exists(f):
            os.remove(f)
    add_user(users, "op", "operator", "operator-pass")
    add_user(users, "view", "viewer", "viewer-pass")
    for name, role, password in extra:
        add_user(users, name, role, password)

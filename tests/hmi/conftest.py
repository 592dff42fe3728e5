"""Fixtures of the HMI tests: the runtime (deltaplc-runtime --lcm, paced, simulated robot) and the
gateway (deltaplc hmi serve) in this test's network namespace (in_netns.sh)."""
import os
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
        self.p = subprocess.Popen(args, stdout=self.log, stderr=subprocess.STDOUT)

    def stop(self, sig_timeout=15):
        if self.p.poll() is None:
            self.p.terminate()  # SIGTERM: the runtime's controlled stop
            try:
                self.p.wait(sig_timeout)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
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

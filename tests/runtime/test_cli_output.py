#!/usr/bin/env python3
"""deltaplc-runtime output (issue 14): a closed stdout (`--watch ... | head`) and a full one
(`--json > /dev/full`) end the run with the controlled stop, an error on stderr and exit 4 — never
a kill by SIGPIPE, never a lost summary with exit 0; the live status line on a terminal is redrawn
in place, cut to the terminal's width (whole fields), and shows the platform position and the
round trips."""
import fcntl
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios
import time

EXE = sys.argv[1]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


# --watch into a pipe whose reader goes away after two lines (what `| head -2` does).
p = subprocess.Popen([EXE, "--app", "fixture", "--pace", "--watch", "Main.count", "--watch-period", "1ms"],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE)
first = [p.stdout.readline(), p.stdout.readline()]
p.stdout.close()
try:
    _, err = p.communicate(timeout=20)
except subprocess.TimeoutExpired:
    p.kill()
    _, err = p.communicate()
    check(False, "a closed stdout ends the run")
err = err.decode()
check(first[0].startswith(b"[") and b"Main.count" in first[1], f"watch lines before the pipe closed ({first})")
check(p.returncode == 4, f"closed pipe: exit 4, not killed by SIGPIPE (got {p.returncode})")
check("cannot write --watch: Broken pipe" in err, f"closed pipe: the reason on stderr ({err[-300:]})")
check("controlled stop done" in err and "stopped by output error" in err, "closed pipe: controlled stop, summary on stderr")

# The JSON summary into a full disk.
for args in (["--app", "fixture", "--run-for", "100ms", "--json"], ["--app", "fixture", "--list-vars"],
             ["--help"]):
    with open("/dev/full", "w") as full:
        r = subprocess.run([EXE, *args], stdout=full, stderr=subprocess.PIPE, text=True, timeout=20)
    check(r.returncode == 4 and "cannot write to stdout: No space left on device" in r.stderr,
          f"{args} > /dev/full: exit 4 and the error on stderr (got {r.returncode}: {r.stderr[-200:]})")

# The status line on a 60-column terminal: redrawn in place (\r, erase line), never wider than 59
# columns, no new line per update.
COLS = 60
master, slave = pty.openpty()
fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, COLS, 0, 0))
p = subprocess.Popen([EXE, "--app", "delta", "--auto", "--run-for", "16s", "--status-period", "250ms"], stdin=slave,
                     stdout=slave, stderr=subprocess.DEVNULL, close_fds=True)
os.close(slave)
buf = b""
deadline = time.monotonic() + 30
while time.monotonic() < deadline:
    r, _, _ = select.select([master], [], [], 0.5)
    if not r:
        if p.poll() is not None:
            break
        continue
    try:
        data = os.read(master, 65536)
    except OSError:  # EIO: the child closed the terminal
        break
    if not data:
        break
    buf += data
p.wait(timeout=10)
os.close(master)
text = buf.decode(errors="replace")
status_part = text.split("\n")[0]  # the status updates come before the first new line
updates = [u.replace("\x1b[K", "") for u in status_part.split("\r") if u.strip()]
check(len(updates) >= 50, f"one status update per 250 ms of 16 s ({len(updates)})")
check(all(len(u) <= COLS - 1 for u in updates), f"every update fits {COLS} columns: {max(map(len, updates), default=0)}")
check("\x1b[K" in status_part, "redrawn in place (erase line)")
check(text.count("\n") < 20, f"no new line per update ({text.count(chr(10))} lines in all)")
last = updates[-1] if updates else ""
check(re.search(r"x [+-]\d\.\d{3} [+-]\d\.\d{3} \d\.\d{3} m", last) is not None, f"the platform position: {last!r}")
check("GroupDisabled" not in last and last.startswith("["), f"time first, names shortened: {last!r}")
# A wide terminal shows every field, round trips by their name.
master, slave = pty.openpty()
fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 250, 0, 0))
p = subprocess.Popen([EXE, "--app", "delta", "--run-for", "1s", "--status-period", "250ms"], stdout=slave,
                     stderr=subprocess.DEVNULL, close_fds=True)
os.close(slave)
buf = b""
while True:
    try:
        data = os.read(master, 65536)
    except OSError:
        break
    if not data:
        break
    buf += data
p.wait(timeout=10)
os.close(master)
wide = [u for u in buf.decode(errors="replace").split("\n")[0].split("\r") if u.strip()][-1]
check("round trips 0" in wide and "overruns 0" in wide and "cycles" in wide, f"all fields on a wide terminal: {wide!r}")

print("FAILED" if failures else "ok", len(failures))
sys.exit(1 if failures else 0)

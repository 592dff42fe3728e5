"""`deltaplc hmi adduser/deluser` and the user file: scrypt hashes, roles, refusals."""
import json
import os
import stat
import subprocess
import sys

from conftest import OUT, TOOL

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "host_ui"))
from deltaplc_hmi import users  # noqa: E402

FILE = os.path.join(OUT, "users-test.json")


def tool(*args, password=None):
    return subprocess.run([TOOL, "hmi", *args, "--users", FILE] + (["--password-stdin"] if password else []),
                          input=(password + "\n") if password else None, text=True, capture_output=True)


def test_adduser_writes_scrypt_hashes_only():
    os.makedirs(OUT, exist_ok=True)
    if os.path.exists(FILE):
        os.remove(FILE)
    r = tool("adduser", "alice", "--role", "operator", password="correct horse")
    assert r.returncode == 0, r.stderr
    text = open(FILE).read()
    assert "correct horse" not in text
    u = json.loads(text)["users"]["alice"]
    assert u["role"] == "operator" and u["hash"].startswith("scrypt$16384$8$1$")
    assert stat.S_IMODE(os.stat(FILE).st_mode) == 0o600
    db = users.load(FILE)
    assert users.authenticate(db, "alice", "correct horse") == "operator"
    assert users.authenticate(db, "alice", "correct horsE") is None
    assert users.authenticate(db, "bob", "correct horse") is None
    # the same password twice gives different hashes (salt)
    assert users.hash_password("x" * 8) != users.hash_password("x" * 8)


def test_adduser_refuses_bad_input():
    r = tool("adduser", "bob", "--role", "admin", password="long enough")
    assert r.returncode == 2 and "invalid choice" in r.stderr
    r = tool("adduser", "bob", "--role", "viewer", password="short")
    assert r.returncode == 2 and "at least 8" in r.stderr
    r = tool("adduser", "bad name!", "--role", "viewer", password="long enough")
    assert r.returncode == 2 and "user names" in r.stderr
    assert "bob" not in users.load(FILE)


def test_deluser():
    assert tool("adduser", "carol", "--role", "engineer", password="engineer pw").returncode == 0
    assert tool("deluser", "carol").returncode == 0
    assert "carol" not in users.load(FILE)
    r = tool("deluser", "carol")
    assert r.returncode == 1 and "no user" in r.stderr


def test_serve_refuses_bad_options():
    r = subprocess.run([TOOL, "hmi", "serve", "--rate", "500", "--web", "/tmp"], capture_output=True, text=True)
    assert r.returncode == 2 and "--rate" in r.stderr
    r = subprocess.run([TOOL, "hmi", "serve", "--users", "/nonexistent/u.json", "--web", os.path.join(OUT, "..", "host_ui", "web")],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "no users" in r.stderr


class FakeClock:
    def __init__(self):
        self.t = 1000.0

    def __call__(self):
        return self.t


def test_login_limiter_backs_off_per_user_and_per_address():
    from deltaplc_hmi.login_limit import LoginLimiter
    clock = FakeClock()
    lim = LoginLimiter(failures=3, base_s=1.0, max_s=8.0, forget_s=60.0, clock=clock)
    for _ in range(2):
        lim.failed("alice", "10.0.0.1")
        assert lim.retry_after("alice", "10.0.0.1") == 0  # below the threshold: no lock
    waits = []
    for _ in range(6):  # from the 3rd failure on: 1, 2, 4, 8 s, then capped at 8 s
        lim.failed("alice", "10.0.0.1")
        waits.append(lim.retry_after("alice", "10.0.0.1"))
    assert waits == [1.0, 2.0, 4.0, 8.0, 8.0, 8.0]
    assert lim.retry_after("alice", "10.0.0.2") == 8.0  # the user is locked from every address
    assert lim.retry_after("bob", "10.0.0.1") == 8.0  # and the address for every user
    assert lim.retry_after("bob", "10.0.0.2") == 0
    clock.t += 8.0
    assert lim.retry_after("alice", "10.0.0.1") == 0  # the lock runs out
    lim.failed("alice", "10.0.0.1")  # the record is kept: the next failure locks at once, at the cap
    assert lim.retry_after("alice", "10.0.0.1") == 8.0
    clock.t += 8.0
    lim.succeeded("alice")  # a success clears the user's record, not the address's
    assert lim.retry_after("alice", "10.0.0.2") == 0
    lim.failed("carol", "10.0.0.1")
    assert lim.retry_after("carol", "10.0.0.3") == 0 and lim.retry_after("dave", "10.0.0.1") == 8.0
    clock.t += 100.0  # forgotten forget_s after the last failure
    lim.failed("erin", "10.0.0.1")
    assert lim.retry_after("erin", "10.0.0.1") == 0


def test_login_limiter_table_is_bounded():
    from deltaplc_hmi.login_limit import LoginLimiter
    lim = LoginLimiter(failures=1, max_keys=100, clock=FakeClock())
    for i in range(1000):  # invented names from many addresses
        lim.failed(f"user{i}", f"10.0.{i // 250}.{i % 250}")
    assert len(lim._keys) == 100
    try:
        LoginLimiter(failures=0)
    except ValueError:
        pass
    else:
        raise AssertionError("failures=0 accepted")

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

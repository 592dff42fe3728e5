"""The HMI gateway's edges without a browser (own network namespace, a runtime on real LCM): login
and cookie flags, the login rate limit, a WebSocket without a session or from another Origin, garbage JSON, bad command
parameters, a viewer's command, a slow client (dropped ticks, no backlog), the audit log."""
import asyncio
import json
import os
import socket
import time
import urllib.parse

import aiohttp
import pytest
import yarl

from conftest import OUT, fresh_users, start_gateway, start_runtime

PORT = 8081
BASE = f"http://127.0.0.1:{PORT}"
USERS = os.path.join(OUT, "gateway-users.json")
AUDIT = os.path.join(OUT, "gateway-audit.jsonl")


@pytest.fixture(scope="module")
def gateway():
    fresh_users(USERS, AUDIT, extra=(("guessed", "operator", "guessed-pass"),))
    rt = start_runtime("gateway")
    gw = start_gateway("gateway", USERS, AUDIT, PORT)
    yield gw
    gw.stop()
    assert rt.stop() == 0


def run(coro):
    return asyncio.run(coro)


async def session(user, password):
    s = aiohttp.ClientSession(cookie_jar=aiohttp.CookieJar(unsafe=True))
    r = await s.post(BASE + "/login", data={"user": user, "password": password}, allow_redirects=False)
    assert r.status == 303, r.status
    return s, r


async def ws_messages(ws, pred, timeout=5.0):
    end = time.time() + timeout
    while time.time() < end:
        m = await ws.receive(timeout=max(0.01, end - time.time()))
        if m.type != aiohttp.WSMsgType.TEXT:
            raise AssertionError(f"websocket ended: {m.type}")
        batch = json.loads(m.data)
        ticks = [x["n"] for x in batch if x and x["t"] == "tick"]
        if ticks:  # processed, as the page acknowledges: the gateway sends the next status only then
            await ws.send_str(json.dumps({"t": "ack", "n": ticks[-1]}))
        for x in batch:
            if x and pred(x):
                return x
    raise TimeoutError("message not seen")


def test_login_cookie_and_failed_login(gateway):
    async def go():
        s, r = await session("op", "operator-pass")
        cookie = r.headers["Set-Cookie"]
        assert "HttpOnly" in cookie and "SameSite=Strict" in cookie and "Path=/" in cookie
        p = await s.get(BASE + "/", allow_redirects=False)
        assert p.status == 200 and "deltaplc HMI" in await p.text()
        await s.close()
        async with aiohttp.ClientSession() as anon:
            r = await anon.post(BASE + "/login", data={"user": "op", "password": "wrong-password"}, allow_redirects=False)
            assert r.status == 303 and r.headers["Location"] == "/login?failed=1"
            r = await anon.get(BASE + "/", allow_redirects=False)
            assert r.status == 303 and r.headers["Location"] == "/login"
            r = await anon.get(BASE + "/api/stats")
            assert r.status == 401
    run(go())


def test_websocket_needs_a_session_and_this_origin(gateway):
    async def go():
        async with aiohttp.ClientSession() as anon:
            with pytest.raises(aiohttp.WSServerHandshakeError) as e:
                await anon.ws_connect(BASE + "/ws", origin=BASE)
            assert e.value.status == 401
        s, _ = await session("op", "operator-pass")
        with pytest.raises(aiohttp.WSServerHandshakeError) as e:
            await s.ws_connect(BASE + "/ws", origin="http://evil.example")
        assert e.value.status == 403
        with pytest.raises(aiohttp.WSServerHandshakeError) as e:
            await s.ws_connect(BASE + "/ws")  # no Origin at all
        assert e.value.status == 403
        ws = await s.ws_connect(BASE + "/ws", origin=BASE)
        hello = await ws_messages(ws, lambda m: m["t"] == "hello")
        assert hello["role"] == "operator"
        st = await ws_messages(ws, lambda m: m["t"] == "status")
        assert st["s"]["state_name"] == "GroupDisabled"
        stats = await (await s.get(BASE + "/api/stats")).json()
        assert stats["ws_no_session"] >= 1 and stats["ws_bad_origin"] >= 2
        await ws.close()
        await s.close()
    run(go())


def test_garbage_and_bad_commands_are_refused_and_counted(gateway):
    async def go():
        s, _ = await session("op", "operator-pass")
        before = await (await s.get(BASE + "/api/stats")).json()
        ws = await s.ws_connect(BASE + "/ws", origin=BASE)
        await ws.send_str("{not json")
        await ws.send_str("[1, 2, 3]")
        await ws.send_bytes(b"\x00\x01")
        e = await ws_messages(ws, lambda m: m["t"] == "error")
        assert "malformed" in e["text"]
        await ws.send_str(json.dumps({"t": "cmd", "id": 1, "kind": "self_destruct"}))
        r = await ws_messages(ws, lambda m: m["t"] == "reply" and m["id"] == 1)
        assert not r["accepted"] and r["error"] == "BadRequest"
        await ws.send_str(json.dumps({"t": "cmd", "id": 2, "kind": "auto", "p1": [0.1, 0], "p2": [0, 0, 0.7]}))
        r = await ws_messages(ws, lambda m: m["t"] == "reply" and m["id"] == 2)
        assert not r["accepted"] and r["error"] == "BadRequest" and "p1" in r["text"]
        await ws.send_str(json.dumps({"t": "cmd", "id": 3, "kind": "jog", "axis": 7, "velocity": 0.1}))
        r = await ws_messages(ws, lambda m: m["t"] == "reply" and m["id"] == 3)
        assert not r["accepted"] and "axis" in r["text"]
        # a NaN goes through to the PLC, which refuses it (robot not powered: the state first)
        await ws.send_str(json.dumps({"t": "cmd", "id": 4, "kind": "auto", "p1": ["nan", 0, 0.75], "p2": [0, 0, 0.75]}))
        r = await ws_messages(ws, lambda m: m["t"] == "reply" and m["id"] == 4)
        assert not r["accepted"] and r["error"].startswith("Err")
        # a viewer may write no variable; an operator neither
        await ws.send_str(json.dumps({"t": "var", "id": 5, "op": "force", "names": ["G_EStopOk"], "values": ["TRUE"]}))
        r = await ws_messages(ws, lambda m: m["t"] == "var" and m["id"] == 5)
        assert not r["ok"] and "engineer" in r["error"]
        await ws.send_str(json.dumps({"t": "var", "id": 6, "op": "list", "filter": "G_HostStatus.Phase"}))
        r = await ws_messages(ws, lambda m: m["t"] == "var" and m["id"] == 6)
        assert r["ok"] and r["vars"][0]["name"] == "G_HostStatus.Phase"
        # still connected and served
        await ws_messages(ws, lambda m: m["t"] == "status")
        after = await (await s.get(BASE + "/api/stats")).json()
        assert after["ws_bad_json"] - before.get("ws_bad_json", 0) == 3
        assert after["ws_bad_request"] - before.get("ws_bad_request", 0) >= 3
        await ws.close()
        await s.close()
    run(go())


def test_viewer_commands_refused_by_the_server_and_audited(gateway):
    async def go():
        s, _ = await session("view", "viewer-pass")
        ws = await s.ws_connect(BASE + "/ws", origin=BASE)
        await ws.send_str(json.dumps({"t": "cmd", "id": 1, "kind": "power_on"}))
        r = await ws_messages(ws, lambda m: m["t"] == "reply" and m["id"] == 1)
        assert not r["accepted"] and r["error"] == "Forbidden"
        await asyncio.sleep(0.5)
        st = await ws_messages(ws, lambda m: m["t"] == "status")
        assert not st["s"]["power_on"]
        await ws.close()
        await s.close()
    run(go())
    with open(AUDIT) as f:
        audit = [json.loads(line) for line in f]
    rec = [a for a in audit if a.get("user") == "view" and a.get("command") == "power_on"]
    assert rec and rec[-1]["result"] == "rejected" and rec[-1]["error"] == "Forbidden" and rec[-1]["time"]
    assert any(a["command"] == "login" and a["result"] == "rejected" for a in audit)


def test_a_slow_browser_gets_dropped_ticks_not_a_backlog(gateway):
    async def cookie():
        s, r = await session("op", "operator-pass")
        c = s.cookie_jar.filter_cookies(yarl.URL(BASE))["deltaplc_session"].value
        await s.close()
        return c
    tok = run(cookie())
    # a raw WebSocket client with a tiny receive buffer that never reads
    sk = socket.socket()
    sk.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 2048)
    sk.connect(("127.0.0.1", PORT))
    sk.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{PORT}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                f"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
                f"Origin: {BASE}\r\nCookie: deltaplc_session={tok}\r\n\r\n").encode())
    head = sk.recv(200)
    assert head.startswith(b"HTTP/1.1 101"), head

    async def stats():
        s, _ = await session("op", "operator-pass")
        st = await (await s.get(BASE + "/api/stats")).json()
        await s.close()
        return st
    deadline = time.time() + 20
    while time.time() < deadline:
        time.sleep(1.0)
        st = run(stats())
        if st["dropped_ticks"] > 20:
            break
    sk.close()
    assert st["dropped_ticks"] > 20, st


async def login_from(source, user, password):
    """A login from another loopback address (the gateway tells clients apart by address)."""
    conn = aiohttp.TCPConnector(local_addr=(source, 0))
    async with aiohttp.ClientSession(connector=conn) as s:
        r = await s.post(BASE + "/login", data={"user": user, "password": password}, allow_redirects=False)
        return r.status, r.headers.get("Location"), r.headers.get("Retry-After"), await r.text()


def test_failed_logins_back_off_per_user_and_per_address(gateway):
    async def go():
        for _ in range(5):  # --login-failures 5 (default): the 5th failure locks "guessed" for 1 s
            assert (await login_from("127.0.0.2", "guessed", "wrong-guess"))[:2] == (303, "/login?failed=1")
        status, _, retry, text = await login_from("127.0.0.2", "guessed", "guessed-pass")
        assert status == 429 and retry == "1" and "too many failed logins" in text  # even the right password
        assert (await login_from("127.0.0.4", "guessed", "guessed-pass"))[0] == 429  # from any address
        assert (await login_from("127.0.0.1", "op", "operator-pass"))[0] == 303  # others are not locked
        await asyncio.sleep(1.1)
        assert (await login_from("127.0.0.2", "guessed", "guessed-pass"))[:2] == (303, "/")
        for i in range(5):  # an address guessing at many names is locked for every name
            assert (await login_from("127.0.0.3", f"nobody{i}", "x"))[0] == 303
        assert (await login_from("127.0.0.3", "op", "operator-pass"))[0] == 429
        assert (await login_from("127.0.0.1", "op", "operator-pass"))[0] == 303
        s, _ = await session("op", "operator-pass")
        stats = await (await s.get(BASE + "/api/stats")).json()
        await s.close()
        assert stats["login_locked"] == 3 and stats["login_failed"] >= 10, stats
    run(go())
    recs = [json.loads(x) for x in open(AUDIT)]
    locked = [r for r in recs if r["command"] == "login" and "too many failed logins" in r.get("text", "")]
    assert [(r["user"], r["remote"], r["result"]) for r in locked] == [
        ("guessed", "127.0.0.2", "rejected"), ("guessed", "127.0.0.4", "rejected"), ("op", "127.0.0.3", "rejected")]

"""The web HMI end to end in a real browser (Debian's chromium driven by Playwright, headless): the
runtime on the simulated robot (paced), the gateway, the page. As operator: power, home, auto (the
plots and the 3D view move), stop, e-stop, reset, acknowledge; as viewer every command is disabled
on the page and refused by the server; as engineer the variable monitor forces a variable.
Screenshots for a person under build/hmi/."""
import json
import os
import time

import pytest
from playwright.sync_api import sync_playwright

from conftest import OUT, fresh_users, start_gateway, start_runtime

URL = "http://127.0.0.1:8080"
USERS = os.path.join(OUT, "browser-users.json")
AUDIT = os.path.join(OUT, "browser-audit.jsonl")
COMMANDS = ["power_on", "power_off", "home", "auto", "stop", "reset", "estop"]


@pytest.fixture(scope="module")
def hmi():
    fresh_users(USERS, AUDIT)
    rt = start_runtime("browser")
    gw = start_gateway("browser", USERS, AUDIT)
    yield
    gw.stop()
    assert rt.stop() == 0, rt.output()[-2000:]
    assert "controlled stop done" in rt.output()


@pytest.fixture(scope="module")
def browser(hmi):
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True)
        yield b
        b.close()


def login(browser, user, password):
    ctx = browser.new_context(viewport={"width": 1500, "height": 1100})
    page = ctx.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto(URL + "/")
    assert page.url.endswith("/login")  # no session: the page sends you to log in
    page.fill("#user", user)
    page.fill("#password", password)
    page.click("#login")
    page.wait_for_function("window.__hmi && window.__hmi.status > 3 && window.__hmi.role !== null", timeout=10000)
    cookie = [c for c in ctx.cookies() if c["name"] == "deltaplc_session"][0]
    assert cookie["httpOnly"] and cookie["sameSite"] == "Strict"
    return page, errors


def state(page):
    return page.evaluate("window.__hmi.last")


def enabled(page, cmd):
    return page.is_enabled(f"button[data-cmd={cmd}]")


def wait(page, js, timeout=10000):
    page.wait_for_function(js, timeout=timeout)


def test_operator_power_home_auto_stop_estop_reset(browser):
    page, errors = login(browser, "op", "operator-pass")
    assert page.text_content("#sb-role") == "operator"
    assert state(page)["state_name"] == "GroupDisabled"
    # enabled only where the state allows it
    assert enabled(page, "power_on") and enabled(page, "estop")
    for c in ("home", "auto", "stop", "reset", "power_off"):
        assert not enabled(page, c), c
    page.click("#btn-power-on")
    wait(page, "window.__hmi.last.power_on && window.__hmi.last.state_name == 'GroupStandby'")
    assert enabled(page, "home") and not enabled(page, "auto") and not enabled(page, "power_on")
    page.click("#btn-home")
    wait(page, "window.__hmi.last.phase_name.startsWith('PhaseHoming')")
    assert enabled(page, "stop") and not enabled(page, "home")
    wait(page, "window.__hmi.last.ready && window.__hmi.last.state_name == 'GroupStandby'", 30000)
    assert enabled(page, "auto")
    # the plan before start (the compiled ST planner, deltaplc plan), then the PLC's plan in use
    page.click("#btn-plan")
    wait(page, "window.__hmi.plan && window.__hmi.plan.ok")
    preview = page.evaluate("window.__hmi.plan")
    assert 0.1 < preview["T"] < 1.0 and max(preview["peak_torque_pct"]) <= 150.0 + 1e-6
    assert "before start: stroke" in page.text_content("#plan-preview")
    page.click("#btn-auto")
    wait(page, "window.__hmi.last.phase_name == 'PhaseAuto'")
    wait(page, "window.__hmi.last.picks >= 1", 10000)
    # the plots redraw in every animation frame that brought new data, and the 3D view moves (the
    # frame rate itself, goal >= 30 fps, is measured by bench/hmi: this machine's load decides it)
    js = "[window.__hmi.plotDraws, window.__hmi.frames3d, window.__hmi.rafFrames, window.__hmi.status, performance.now()]"
    d0 = page.evaluate(js)
    shot1 = page.locator("#view3d").screenshot()
    time.sleep(2.0)
    shot2 = page.locator("#view3d").screenshot(path=os.path.join(OUT, "view3d-auto.png"))
    d1 = page.evaluate(js)
    secs = (d1[4] - d0[4]) / 1000
    draws, frames3d, raf, status = [(d1[i] - d0[i]) for i in range(4)]
    print(f"plots {draws / 3 / secs:.1f} fps each, 3D view {frames3d / secs:.1f} fps, animation frames "
          f"{raf / secs:.1f}/s, status {status / secs:.1f}/s")
    assert status > 10 * secs, status  # status keeps coming (a page too busy to read gets the newest only)
    assert draws / 3 >= 0.5 * min(raf, status) - 2, (draws, raf, status)
    assert frames3d >= 0.5 * min(raf, status, 30 * secs) - 2, (frames3d, raf)  # the 3D view: <= 30 fps by design
    assert shot1 != shot2  # the robot moved on the screen
    page.screenshot(path=os.path.join(OUT, "operator-auto.png"), full_page=True)
    s = state(page)
    assert s["tracking_error_mm"] < 2.0 and s["stroke_time_s"] > 0.1
    assert abs(s["stroke_time_s"] - preview["T"]) < 0.005, (s["stroke_time_s"], preview["T"])
    assert page.text_content("#sb-phase") == "PhaseAuto"
    # stop
    assert enabled(page, "stop") and not enabled(page, "auto")
    page.click("#btn-stop")
    wait(page, "window.__hmi.last.state_name == 'GroupStandby' && window.__hmi.last.ready")
    # e-stop, alarms, reset, acknowledge
    page.click("#btn-estop")
    wait(page, "window.__hmi.last.state_name == 'GroupErrorStop' && window.__hmi.last.estop")
    page.wait_for_selector("#alarms tr.alarm-active")
    assert enabled(page, "reset") and not enabled(page, "home") and not enabled(page, "auto")
    page.screenshot(path=os.path.join(OUT, "operator-estop.png"), full_page=True)
    page.click("#btn-reset")
    wait(page, "window.__hmi.last.state_name != 'GroupErrorStop' && !window.__hmi.last.estop")
    page.wait_for_selector("#alarms button.ack")
    n = page.locator("#alarms button.ack").count()
    for _ in range(n):
        page.locator("#alarms button.ack").first.click()
        time.sleep(0.2)
    wait(page, "document.querySelectorAll('#alarms button.ack').length == 0")
    # jog hold-to-run with the mouse: joint 1 moves while "1 +" is held, stops when released
    wait(page, "window.__hmi.last.state_name == 'GroupStandby'")
    q0 = state(page)["q"][0]
    page.hover("button.jog[data-axis='1'][data-dir='1']")
    page.mouse.down()
    wait(page, "window.__hmi.last.phase_name == 'PhaseManual'", 3000)
    time.sleep(0.5)
    page.mouse.up()
    wait(page, "window.__hmi.last.state_name == 'GroupStandby'", 5000)
    assert state(page)["q"][0] - q0 > 0.03, (q0, state(page)["q"])
    replies = page.evaluate("window.__hmi.replies")
    kinds = [(r["kind"], r["accepted"]) for r in replies]
    for k in ("power_on", "home", "auto", "stop", "estop", "reset", "ack_alarm", "jog", "jog_stop"):
        assert (k, True) in kinds, (k, kinds)
    assert not [e for e in errors if "WebGL" not in e], errors
    # every command is in the audit log with user and result
    with open(AUDIT) as f:
        audit = [json.loads(line) for line in f]
    done = {(a["command"], a["result"]) for a in audit if a.get("user") == "op"}
    for k in ("power_on", "home", "auto", "stop", "estop", "reset"):
        assert (k, "accepted") in done, (k, done)
    page.context.close()


def test_viewer_sees_but_every_command_is_refused(browser):
    page, _ = login(browser, "view", "viewer-pass")
    assert page.text_content("#sb-role") == "viewer"
    before = state(page)
    for c in COMMANDS:
        assert not enabled(page, c), c  # the page refuses
    assert page.locator("button.jog:enabled").count() == 0
    assert not page.is_enabled("#btn-teach1")
    # the server refuses too, even when the page is bypassed
    page.evaluate("""() => { window.__hmi.replies = [];
        const ws = new WebSocket('ws://' + location.host + '/ws');
        window.__rogue = [];
        ws.onmessage = (e) => { for (const m of JSON.parse(e.data)) if (m && m.t == 'reply') window.__rogue.push(m); };
        ws.onopen = () => { for (const k of %s) ws.send(JSON.stringify({t: 'cmd', id: k, kind: k})); }; }""" % json.dumps(COMMANDS))
    wait(page, f"window.__rogue && window.__rogue.length == {len(COMMANDS)}")
    rogue = page.evaluate("window.__rogue")
    assert all(not r["accepted"] and r["error"] == "Forbidden" for r in rogue), rogue
    time.sleep(0.3)
    after = state(page)
    assert after["state_name"] == before["state_name"] and after["power_on"] == before["power_on"]
    page.screenshot(path=os.path.join(OUT, "viewer.png"), full_page=True)
    with open(AUDIT) as f:
        audit = [json.loads(line) for line in f]
    refused = {a["command"] for a in audit if a.get("user") == "view" and a.get("error") == "Forbidden"}
    assert refused == set(COMMANDS), refused
    page.context.close()


def test_engineer_variable_monitor_forces_and_releases(browser):
    page, _ = login(browser, "eng", "engineer-pass")
    page.fill("#var-filter", "G_HostCmd.StopTime")
    page.click("#var-browse")
    wait(page, "window.__hmi.vars.length == 1")
    page.click("#var-list tr")
    page.fill("#watch input", "0.25")
    page.click("#watch button:text('Force')")
    wait(page, "document.querySelector('#watch tr td:nth-child(3)').textContent == 'FORCED'")
    wait(page, "document.querySelector('#watch tr td.val').textContent == '0.25'")
    page.screenshot(path=os.path.join(OUT, "engineer-variables.png"), full_page=True)
    page.click("#watch button:text('Unforce')")
    wait(page, "document.querySelector('#watch tr td:nth-child(3)').textContent == ''")
    with open(AUDIT) as f:
        audit = [json.loads(line) for line in f]
    assert any(a["command"] == "var_force" and a["user"] == "eng" and a["result"] == "ok" for a in audit)
    page.context.close()

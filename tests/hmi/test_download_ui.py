"""The HMI's engineer download (issue 11) in a real browser (Debian's chromium, Playwright): the
runtime hosts plc/ from its file (`--app delta --app-file delta.dplc --lcm-download`, robot
disabled, so a download is allowed); the engineer uploads a truncated file (refused, the reason on
the page) and then delta.dplc (accepted, the runtime runs it warm); operator and viewer have the
button disabled and the server refuses them (403, audited)."""
import json
import os

import pytest

from conftest import BUILD, OUT, fresh_users, start_gateway, start_runtime
from test_browser import browser, login  # noqa: F401  (chromium on this module's hmi; log in, first status)

USERS = os.path.join(OUT, "download-users.json")
AUDIT = os.path.join(OUT, "download-audit.jsonl")
DELTA = os.path.join(BUILD, "tests", "loader", "apps", "delta.dplc")


@pytest.fixture(scope="module")
def hmi():
    fresh_users(USERS, AUDIT)
    rt = start_runtime("download", "--app", "delta", "--app-file", DELTA, "--lcm-download")
    gw = start_gateway("download", USERS, AUDIT)
    yield rt
    gw.stop()
    assert rt.stop() == 0, rt.output()[-2000:]


def test_engineer_downloads(browser, hmi, tmp_path):
    page, _ = login(browser, "eng", "engineer-pass")
    page.wait_for_function("!document.getElementById('dl-send').disabled", timeout=5000)
    data = open(DELTA, "rb").read()
    bad = tmp_path / "truncated.dplc"
    bad.write_bytes(data[: len(data) // 2])
    page.set_input_files("#dl-file", str(bad))
    page.click("#dl-send")
    page.wait_for_function("document.getElementById('dl-reply').textContent.startsWith('refused')", timeout=30000)
    assert page.text_content("#dl-reply").startswith("refused: bad application file: truncated")
    page.set_input_files("#dl-file", DELTA)
    page.click("#dl-send")
    page.wait_for_function("document.getElementById('dl-reply').textContent.startsWith('accepted')", timeout=30000)
    text = page.text_content("#dl-reply")
    assert text.startswith("accepted: download: running C_DeltaPlc"), text
    page.screenshot(path=os.path.join(OUT, "download-engineer.png"), full_page=True)
    assert "download over LCM: accepted (host hmi-gateway-" in hmi.output()
    page.context.close()


@pytest.mark.parametrize("user,password,role", [("op", "operator-pass", "operator"), ("view", "viewer-pass", "viewer")])
def test_others_cannot(browser, user, password, role):
    page, _ = login(browser, user, password)
    assert page.is_disabled("#dl-send") and page.is_disabled("#dl-file")
    # Around the page: the server refuses too.
    r = page.evaluate("""async () => { const r = await fetch('/api/download', {method: 'POST', body: 'x',
                                              headers: {'X-File-Name': 'x.dplc'}});
                                       return [r.status, await r.json()]; }""")
    assert r[0] == 403, r
    assert r[1] == {"accepted": False, "text": f"role '{role}' may not download programs (engineer)"}
    page.context.close()
    recs = [json.loads(x) for x in open(AUDIT)]
    assert any(x["command"] == "download" and x["user"] == user and x["result"] == "rejected" for x in recs)

"""Downloads over real LCM (udpm multicast, in this test's network namespace: tests/hmi/in_netns.sh):
`deltaplc download FILE --lcm URL` and hand-made download_chunk_t transfers against
`deltaplc-runtime --app-file … --lcm URL --lcm-download` — accepted, and every refusal with its
reason: wrong state, truncated, corrupt, wrong ABI/architecture, a corrupted transfer, an
incomplete transfer, interleaved transfers from two hosts, downloads not enabled.
Environment: that of test_loader.py plus DELTAPLC_TOOL (the deltaplc binary) and PYTHONPATH with
the lcm-gen bindings."""
import hashlib
import os
import subprocess
import sys
import tempfile
import time
import unittest

import lcm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_loader import CONVEYOR, CONVEYOR_V2, EXPECTED_REFUSAL, Control, bad_files, read_bytes  # noqa: E402
from deltaplc import download_chunk_t, download_reply_t  # noqa: E402

URL = "udpm://239.255.76.67:7667?ttl=0"
TOOL = os.environ["DELTAPLC_TOOL"]
DELTA = os.path.join(os.environ["DELTAPLC_LOADER_APPS"], "delta.dplc")  # 13 chunks


def tool_download(path):
    return subprocess.run([TOOL, "download", path, "--lcm", URL], capture_output=True, text=True, timeout=60)


class Host:
    """A hand-made sender: chunks as the test wants them, replies collected."""

    def __init__(self, name):
        self.name = name
        self.lc = lcm.LCM(URL)
        self.replies = []
        self.lc.subscribe("DELTAPLC_DOWNLOAD_REPLY", self.on_reply)

    def on_reply(self, channel, data):
        r = download_reply_t.decode(data)
        if r.host == self.name:
            self.replies.append(r)

    def chunk(self, transfer, data, offset, size=32768, sha=None):
        m = download_chunk_t()
        m.utime, m.host, m.user, m.transfer, m.name = 0, self.name, "test", transfer, "t.dplc"
        m.sha256 = sha or hashlib.sha256(data).hexdigest()
        m.total, m.offset = len(data), offset
        m.data = data[offset:offset + size]
        m.size = len(m.data)
        self.lc.publish("DELTAPLC_DOWNLOAD", m.encode())

    def wait(self, timeout=5.0):
        end = time.monotonic() + timeout
        while not self.replies and time.monotonic() < end:
            self.lc.handle_timeout(50)
        assert self.replies, "no reply to " + self.name
        return self.replies.pop(0)

    def send_all(self, transfer, data, start=0):
        """Chunks from `start` to the end, each after the previous one's ACK; returns the RESULT."""
        offset = start
        while True:
            self.chunk(transfer, data, offset)
            r = self.wait(15)
            if r.kind == download_reply_t.RESULT:
                return r
            if r.received >= len(data):  # verified, the runtime is swapping
                return self.wait(15)
            offset = r.received


class TestLcmDownload(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def start(self, *extra):
        c = Control(CONVEYOR, self.tmp, "--lcm", URL, *extra)
        time.sleep(0.5)  # the LCM subscription is up
        return c

    def test_refusals_then_accepted(self):
        bad = bad_files(self.tmp)
        c = self.start("--lcm-download", "--download-permit", "G_Standstill", "--force", "G_StartButton=TRUE")
        try:
            # Wrong state: the belt runs.
            r = tool_download(CONVEYOR_V2)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("refused: the program is running and G_Standstill is FALSE", r.stderr)
            # Bad files, whatever the state: refused with the runtime's reason, the program goes on.
            for kind, path in bad.items():
                r = tool_download(path)
                self.assertEqual(r.returncode, 1, (kind, r.stderr))
                self.assertIn("refused: bad application file: " + EXPECTED_REFUSAL[kind], r.stderr, kind)
                self.assertEqual(c.read("G_Version"), "1")
            data = read_bytes(DELTA)
            # A transfer damaged on the way (the sender's SHA-256 is of other bytes): refused.
            h = Host("host-corrupt")
            damaged = bytearray(data)
            damaged[100000] ^= 0xFF
            h.chunk(1, bytes(damaged), 0, sha=hashlib.sha256(data).hexdigest())
            r = h.wait()
            self.assertEqual((r.kind, r.received), (download_reply_t.ACK, 32768))
            offset = 32768
            while True:
                h.chunk(1, bytes(damaged), offset, sha=hashlib.sha256(data).hexdigest())
                r = h.wait()
                if r.kind == download_reply_t.RESULT:
                    break
                offset = r.received
            self.assertFalse(r.accepted)
            self.assertIn(f"corrupt transfer: the SHA-256 of the {len(data)} received bytes does not match", r.text)
            # Incomplete: the sender goes silent after the first chunk -> refused after 2 s.
            h = Host("host-silent")
            h.chunk(7, data, 0)
            self.assertEqual(h.wait().received, 32768)
            r = h.wait(6)
            self.assertEqual(r.kind, download_reply_t.RESULT)
            self.assertFalse(r.accepted)
            self.assertIn("incomplete transfer: received 32768 of %d bytes" % len(data), r.text)
            # A chunk without its transfer's start.
            h.chunk(8, data, 65536)
            r = h.wait()
            self.assertFalse(r.accepted)
            self.assertIn("incomplete transfer: a chunk at offset 65536 without the transfer's start", r.text)
            self.assertEqual(c.read("G_Version"), "1")

            # Stopped: accepted, the new program runs.
            self.assertTrue(c.cmd("stop").startswith("ok stopped"))
            r = tool_download(CONVEYOR_V2)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("accepted: download: running C_Conveyor", r.stdout)
            self.assertEqual(c.read("G_Version"), "2")

            # Interleaved: A's transfer is in progress, B is refused (busy), A goes on and is accepted.
            self.assertTrue(c.cmd("stop").startswith("ok stopped"))
            a, b = Host("host-a"), Host("host-b")
            a.chunk(1, data, 0)
            self.assertEqual(a.wait().received, 32768)
            v1 = read_bytes(CONVEYOR)
            b.chunk(1, v1, 0)
            rb = b.wait()
            self.assertEqual(rb.kind, download_reply_t.RESULT)
            self.assertFalse(rb.accepted)
            self.assertIn("busy: a download from host host-a (user test), t.dplc, 32768 of %d bytes is in progress"
                          % len(data), rb.text)
            ra = a.send_all(1, data, 32768)
            self.assertTrue(ra.accepted, ra.text)
            self.assertIn("download: running C_DeltaPlc", ra.text)
            self.assertIn("state=running app=C_DeltaPlc", c.cmd("status"))
        finally:
            rc, out, err = c.close()
        self.assertEqual(rc, 0, err)
        self.assertIn("download over LCM: refused (host host-b", err)

    def test_not_enabled_without_the_option(self):
        c = self.start()
        try:
            r = tool_download(CONVEYOR_V2)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("refused: downloads over LCM are not enabled on this runtime (start it with --lcm-download)",
                          r.stderr)
        finally:
            c.close()

    def test_option_checks(self):
        from test_loader import run
        r = run("--app-file", CONVEYOR, "--run-for", "10ms", "--lcm-download")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--lcm-download needs --lcm URL", r.stderr)
        r = subprocess.run([TOOL, "download", os.path.join(self.tmp, "missing.dplc")], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)
        for bad in ("nan", "-1", "0", "inf"):  # checked before anything is sent
            r = subprocess.run([TOOL, "download", CONVEYOR, "--timeout", bad], capture_output=True, text=True)
            self.assertEqual(r.returncode, 2, bad)
            self.assertIn("--timeout must be a number of seconds", r.stderr)


if __name__ == "__main__":
    unittest.main()

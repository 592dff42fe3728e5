"""Tests of loadable applications, download and RETAIN (tests/loader/CMakeLists.txt sets the
environment: DELTAPLC_RUNTIME, DELTAPLC_STC, DELTAPLC_LOADER_APPS with conveyor.dplc,
conveyor_v2.dplc, counter.dplc, DELTAPLC_LOADER_SRC). Every program here is an ST project that is
not the Delta robot, run by the one deltaplc-runtime binary."""
import hashlib
import json
import stat
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import retain_format  # noqa: E402

RUNTIME = os.environ["DELTAPLC_RUNTIME"]
STC = os.environ["DELTAPLC_STC"]
APPS = os.environ["DELTAPLC_LOADER_APPS"]
SRC = os.environ["DELTAPLC_LOADER_SRC"]
CONVEYOR = os.path.join(APPS, "conveyor.dplc")
CONVEYOR_V2 = os.path.join(APPS, "conveyor_v2.dplc")


def run(*args, timeout=60):
    return subprocess.run([RUNTIME, *args], capture_output=True, text=True, timeout=timeout)


def summary(stdout):
    """The JSON summary (after any live --watch lines)."""
    return json.loads(stdout[stdout.index("\n{") + 1:] if not stdout.startswith("{") else stdout)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def manifest(data):
    m = struct.unpack_from("<I", data, 20)[0]
    return data[64:64 + m].decode()


def reseal(data):
    """Recomputes the header's SHA-256 (a well-formed file with the fields we changed)."""
    d = hashlib.sha256(data[:32] + data[64:]).digest()
    return data[:32] + d + data[64:]


def bad_files(tmp):
    good = read_bytes(CONVEYOR)
    m = struct.unpack_from("<I", good, 20)[0]
    so = 64 + m
    files = {}
    files["truncated"] = good[: len(good) // 2]
    flipped = bytearray(good)
    flipped[so + 4000] ^= 0x40
    files["corrupt"] = bytes(flipped)
    abi = bytearray(good)
    struct.pack_into("<I", abi, 12, 99)
    files["abi"] = reseal(bytes(abi))
    arch = bytearray(good)
    struct.pack_into("<H", arch, 16, 183)          # header: AArch64
    struct.pack_into("<H", arch, so + 18, 183)     # and the ELF header of the payload
    files["arch"] = reseal(bytes(arch))
    files["not_an_app"] = b"\x7fELF" + b"\0" * 200
    paths = {}
    for k, v in files.items():
        paths[k] = os.path.join(tmp, k + ".dplc")
        with open(paths[k], "wb") as f:
            f.write(v)
    return paths


EXPECTED_REFUSAL = {
    "truncated": "truncated",
    "corrupt": "corrupt: the SHA-256",
    "abi": "wrong ABI: the application was built for ABI 99",
    "arch": "wrong architecture: the application was built for aarch64",
    "not_an_app": "not a deltaplc application file",
}


class TestApp(unittest.TestCase):
    def test_conveyor_runs_from_its_file(self):
        r = run("--app-file", CONVEYOR, "--run-for", "1s", "--force", "G_StartButton=TRUE", "--json",
                "--watch", "G_Motor", "--watch", "G_Speed", "--watch", "G_BeltTime", "--watch", "Belt.State")
        self.assertEqual(r.returncode, 0, r.stderr)
        s = summary(r.stdout)
        self.assertEqual(s["watched"], {"G_Motor": "TRUE", "G_Speed": "250", "G_BeltTime": "T#1s",
                                        "Belt.State": "BeltRunning"})
        self.assertEqual(s["application_summary"]["configuration"], "C_Conveyor")
        tasks = {t["name"]: t["cycles"] for t in s["tasks"]}
        self.assertEqual(tasks, {"T_Belt": 1000, "T_Lamp": 100})
        # A conveyor has no drives: the shutdown report does not call any disabled.
        self.assertTrue(s["shutdown"]["outputs_safe"])
        self.assertIsNone(s["shutdown"]["drives_disabled"])
        self.assertIn("outputs safe, no drives", r.stderr)

    def test_box_at_the_end_stops_the_belt_and_blinks(self):
        r = run("--app-file", CONVEYOR, "--run-for", "1s", "--force", "G_StartButton=TRUE",
                "--force", "G_BoxAtEnd=TRUE", "--json", "--watch", "G_Motor", "--watch", "G_TotalBoxes",
                "--watch", "Belt.State", "--watch", "G_BeltTime", "--watch", "Lamp.Ticks")
        self.assertEqual(r.returncode, 0, r.stderr)
        w = summary(r.stdout)["watched"]
        self.assertEqual(w["G_Motor"], "FALSE")
        self.assertEqual(w["Belt.State"], "BeltFull")
        self.assertEqual(w["G_TotalBoxes"], "1")
        # Cycle 0 starts the belt, the on-delay runs from cycle 1 and trips 50 ms later: 51 belt cycles.
        self.assertEqual(w["G_BeltTime"], "T#51ms")
        self.assertEqual(w["Lamp.Ticks"], str(100 % 40))

    def test_realtime_clock(self):
        r = run("--app-file", CONVEYOR, "--clock", "realtime", "--no-mlock", "--run-for", "300ms",
                "--force", "G_StartButton=TRUE", "--json", "--watch", "G_Motor")
        self.assertEqual(r.returncode, 0, r.stderr)
        s = summary(r.stdout)
        self.assertEqual(s["watched"]["G_Motor"], "TRUE")
        cycles = {t["name"]: t["cycles"] for t in s["tasks"]}
        self.assertGreater(cycles["T_Belt"], 0)
        self.assertGreater(cycles["T_Lamp"], 0)

    def test_manifest_describes_the_program(self):
        m = manifest(read_bytes(CONVEYOR))
        lines = m.splitlines()
        self.assertEqual(lines[0], "deltaplc-app 1")
        self.assertIn("configuration C_Conveyor", lines)
        self.assertIn("task T_Belt interval_ns=1000000 priority=1 single=0", lines)
        self.assertIn("task T_Lamp interval_ns=10000000 priority=5 single=0", lines)
        self.assertIn("io input_bytes=1 output_bytes=4 memory_bytes=0", lines)
        self.assertIn("var G_TotalBoxes UDINT - retain", lines)
        self.assertIn("var Belt.ShiftBoxes UINT - retain", lines)
        self.assertIn("var G_Speed INT %QW1", lines)
        self.assertIn("variables 19 retained=3", lines)
        with open(os.path.join(SRC, "conveyor", "conveyor.st"), "rb") as f:
            text = f.read()
        want = hashlib.sha256(str(len(text)).encode() + b"\n" + text).hexdigest()
        self.assertIn("source_sha256 " + want, lines)

    def test_bad_files_are_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            for kind, path in bad_files(tmp).items():
                r = run("--app-file", path, "--run-for", "10ms")
                self.assertEqual(r.returncode, 2, kind)
                self.assertIn(EXPECTED_REFUSAL[kind], r.stderr, kind)
            r = run("--app-file", os.path.join(tmp, "missing.dplc"), "--run-for", "10ms")
            self.assertEqual(r.returncode, 2)
            self.assertIn("cannot read", r.stderr)

    def test_stc_app_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            noconf = os.path.join(tmp, "noconf.st")
            with open(noconf, "w") as f:
                f.write("PROGRAM P\n  VAR\n    X : INT;\n  END_VAR\n  X := X + 1;\nEND_PROGRAM\n")
            r = subprocess.run([STC, "--app", os.path.join(tmp, "a.dplc"), noconf], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("needs a CONFIGURATION", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "a.dplc")))
            pers = os.path.join(tmp, "pers.st")
            with open(pers, "w") as f:
                f.write("PROGRAM P\n  VAR PERSISTENT\n    X : INT;\n  END_VAR\n  X := X + 1;\nEND_PROGRAM\n")
            r = subprocess.run([STC, "--check", pers], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn(pers + ":2:7: error: PERSISTENT is a vendor extension", r.stderr)


class Control:
    """A runtime with --control SOCKET on the paced simulated clock."""

    def __init__(self, app, tmp, *extra):
        self.sock = os.path.join(tmp, "ctl")
        pace = [] if "realtime" in extra else ["--pace"]
        self.proc = subprocess.Popen([RUNTIME, "--app-file", app, *pace, "--control", self.sock, "--json", *extra],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(500):
            if os.path.exists(self.sock):
                break
            time.sleep(0.01)

    def cmd(self, line):
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.connect(self.sock)
        s.sendall((line + "\n").encode())
        out = b""
        while not out.endswith(b"\n"):
            chunk = s.recv(4096)
            if not chunk:
                break
            out += chunk
        s.close()
        return out.decode().strip()

    def read(self, var):
        r = self.cmd("read " + var)
        assert r.startswith("ok "), r
        return r[3:]

    def close(self):
        self.proc.terminate()
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, out, err


class TestDownload(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.bad = bad_files(self.tmp)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_download_swap_rollback_and_refusals(self):
        c = Control(CONVEYOR, self.tmp, "--force", "G_StartButton=TRUE", "--retain-file", os.path.join(self.tmp, "ret"))
        try:
            time.sleep(0.3)
            self.assertEqual(c.read("G_Version"), "1")
            self.assertEqual(c.read("G_Motor"), "TRUE")
            # Running: refused, the program goes on.
            r = c.cmd("download " + CONVEYOR_V2)
            self.assertTrue(r.startswith("refused the program is running"), r)
            # Bad files: refused whatever the state, the program goes on untouched.
            def task_time():
                return int(c.cmd("status").split("task_time_ns=")[1].split()[0])
            for kind, path in self.bad.items():
                t0 = task_time()
                r = c.cmd("download " + path)
                self.assertTrue(r.startswith("refused bad application file: " + EXPECTED_REFUSAL[kind]), (kind, r))
                self.assertEqual(c.read("G_Version"), "1")
                time.sleep(0.05)
                self.assertGreater(task_time(), t0)  # the same program goes on running
            st = c.cmd("status")
            self.assertIn("state=running app=C_Conveyor", st)
            self.assertIn("previous=none", st)
            # The periodic saves' timing (fixed schedule): durations measured, none failed.
            fields = dict(f.split("=", 1) for f in st.split() if "=" in f)
            self.assertGreater(int(fields["retain_saves"]), 0, st)
            self.assertGreater(int(fields["retain_save_max_us"]), 0, st)
            self.assertLessEqual(int(fields["retain_save_p99_us"]), int(fields["retain_save_max_us"]), st)
            self.assertEqual(fields["retain_failures"], "0", st)
            r = c.cmd("rollback")
            self.assertEqual(r, "refused no previous application to roll back to")
            self.assertTrue(c.cmd("stop").startswith("ok stopped: controlled stop done, outputs safe"))
            self.assertIn("state=stopped", c.cmd("status"))
            t_stopped = task_time()
            time.sleep(0.1)
            self.assertEqual(task_time(), t_stopped)  # no cycle runs while stopped
            belt_time = c.read("G_BeltTime")
            self.assertNotEqual(belt_time, "T#0ms")
            for kind, path in self.bad.items():
                r = c.cmd("download " + path)
                self.assertTrue(r.startswith("refused bad application file: " + EXPECTED_REFUSAL[kind]), (kind, r))
            # Stopped: the download is accepted, swapped with a warm start.
            r = c.cmd("download " + CONVEYOR_V2)
            self.assertTrue(r.startswith("ok download: running C_Conveyor"), r)
            self.assertIn("restored=3 initialised=0 dropped=0, previous kept for rollback", r)
            self.assertEqual(c.read("G_Version"), "2")
            self.assertEqual(c.read("G_BeltTime"), belt_time)  # RETAIN kept; the belt is off (no start)
            self.assertEqual(c.read("G_Motor"), "FALSE")
            c.cmd("status")
            self.assertTrue(c.cmd("rollback").startswith("refused the program is running"))
            self.assertTrue(c.cmd("stop").startswith("ok stopped"))
            r = c.cmd("rollback")
            self.assertTrue(r.startswith("ok rollback: running C_Conveyor"), r)
            self.assertEqual(c.read("G_Version"), "1")
            self.assertEqual(c.read("G_BeltTime"), belt_time)
            self.assertIn("previous=C_Conveyor", c.cmd("status"))
            self.assertTrue(c.cmd("read G_Nothing").startswith("refused unknown variable"))
        finally:
            rc, out, err = c.close()
        self.assertEqual(rc, 0, err)

    def test_download_permit_at_standstill(self):
        c = Control(CONVEYOR, self.tmp, "--download-permit", "G_Standstill", "--force", "G_StartButton=TRUE")
        try:
            time.sleep(0.2)
            r = c.cmd("download " + CONVEYOR_V2)
            self.assertEqual(r, "refused the program is running and G_Standstill is FALSE (the machine is not at a standstill)")
            self.assertEqual(c.read("G_Version"), "1")
        finally:
            c.close()
        c = Control(CONVEYOR, self.tmp, "--download-permit", "G_Standstill")
        try:
            time.sleep(0.2)
            self.assertEqual(c.read("G_Standstill"), "TRUE")
            r = c.cmd("download " + CONVEYOR_V2)
            self.assertTrue(r.startswith("ok download: running C_Conveyor"), r)
            self.assertEqual(c.read("G_Version"), "2")
            self.assertIn("state=running", c.cmd("status"))
        finally:
            rc, _, err = c.close()
        self.assertEqual(rc, 0, err)

    def test_swap_on_the_realtime_clock(self):
        c = Control(CONVEYOR, self.tmp, "--clock", "realtime", "--no-mlock", "--download-permit", "G_Standstill")
        try:
            time.sleep(0.2)
            r = c.cmd("download " + CONVEYOR_V2)
            self.assertTrue(r.startswith("ok download: running C_Conveyor"), r)
            t0 = int(c.cmd("status").split("task_time_ns=")[1].split()[0])
            time.sleep(0.2)
            self.assertGreater(int(c.cmd("status").split("task_time_ns=")[1].split()[0]), t0)  # its threads run
            self.assertEqual(c.read("G_Version"), "2")
            self.assertTrue(c.cmd("rollback").startswith("ok rollback: running C_Conveyor"))
            self.assertEqual(c.read("G_Version"), "1")
        finally:
            rc, out, err = c.close()
        self.assertEqual(rc, 0, err)
        self.assertGreater({t["name"]: t["cycles"] for t in summary(out)["tasks"]}["T_Belt"], 0)

    def test_sigterm_while_stopped(self):
        c = Control(CONVEYOR, self.tmp, "--retain-file", os.path.join(self.tmp, "ret"))
        time.sleep(0.1)
        self.assertTrue(c.cmd("stop").startswith("ok stopped"))
        rc, out, err = c.close()
        self.assertEqual(rc, 0, err)
        self.assertIn("controlled stop done", err)

    def test_option_combinations_are_checked(self):
        for args, msg in ((["--cold"], "--cold, --retain-save-delay and --retain-trace need --retain-file"),
                          (["--retain-trace"], "--retain-trace need --retain-file"),
                          (["--control", os.path.join(self.tmp, "s"), "--download-permit", "G_Nope"], "unknown variable 'G_Nope'"),
                          (["--control", os.path.join(self.tmp, "s"), "--download-permit", "G_Speed"], "not a BOOL variable"),
                          (["--download-permit", "G_Standstill"], "--download-permit needs --control")):
            r = run("--app-file", CONVEYOR, "--run-for", "10ms", *args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(msg, r.stderr, args)

    def test_control_needs_an_application_file(self):
        r = run("--app", "fixture", "--control", os.path.join(self.tmp, "s"), "--run-for", "10ms")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--control needs --app-file", r.stderr)


class TestRetain(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.ret = os.path.join(self.tmp, "ret")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def belt(self, app, *extra, seconds="500ms"):
        r = run("--app-file", app, "--run-for", seconds, "--retain-file", self.ret, "--json",
                "--watch", "G_BeltTime", "--watch", "Belt.ShiftBoxes", *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        ret = summary(r.stdout)["retain"]  # the saves' figures
        self.assertTrue(ret["final_save"])
        self.assertEqual(ret["failures"], 0)
        self.assertLessEqual(ret["save_duration_us"]["p99"], ret["save_duration_us"]["max"])
        self.assertEqual(ret["last_sequence"], retain_format.newest(self.ret)[0]["sequence"])
        return summary(r.stdout)["watched"], r.stderr

    def test_warm_cold_and_hash_mismatch(self):
        w, err = self.belt(CONVEYOR, "--force", "G_StartButton=TRUE", "--force", "G_BoxAtEnd=FALSE", seconds="1s")
        self.assertIn("retain: cold start: no valid copy", err)
        self.assertEqual(w["G_BeltTime"], "T#1s")
        copy, invalid = retain_format.newest(self.ret)
        self.assertEqual(invalid, 0)
        self.assertEqual(copy["values"]["G_BeltTime"], struct.pack("<q", 1_000_000_000))
        # Warm start: restored, and the belt (started again) adds to it.
        w, err = self.belt(CONVEYOR, "--force", "G_StartButton=TRUE")
        self.assertIn("retain: warm start from " + self.ret, err)
        self.assertIn("restored=3 missing=0", err)
        self.assertEqual(w["G_BeltTime"], "T#1s500ms")
        # --cold: initialised.
        w, err = self.belt(CONVEYOR, "--cold")
        self.assertIn("retain: cold start (--cold): 3 retained variables initialised", err)
        self.assertEqual(w["G_BeltTime"], "T#0ms")
        # Another program's copy: cold start with a warning.
        self.belt(CONVEYOR, "--force", "G_StartButton=TRUE")
        w, err = self.belt(CONVEYOR_V2)
        self.assertIn("was saved by another program", err)
        self.assertEqual(w["G_BeltTime"], "T#0ms")

    def test_a_corrupt_copy_falls_back_to_the_other(self):
        self.belt(CONVEYOR, "--force", "G_StartButton=TRUE", seconds="200ms")
        self.belt(CONVEYOR, "--force", "G_StartButton=TRUE", seconds="300ms")  # 500 ms in total
        newest, _ = retain_format.newest(self.ret)
        paths = [self.ret + s for s in (".a", ".b")]
        copies = {p: retain_format.decode(read_bytes(p))[0] for p in paths}
        newest_path = max(paths, key=lambda p: copies[p]["sequence"])
        other = copies[[p for p in paths if p != newest_path][0]]
        data = bytearray(read_bytes(newest_path))
        data[len(data) // 2] ^= 0x01
        with open(newest_path, "wb") as f:
            f.write(data)
        w, err = self.belt(CONVEYOR)
        self.assertIn(newest_path + ": CRC mismatch (ignored)", err)
        self.assertIn("sequence=%d" % other["sequence"], err)
        self.assertEqual(w["G_BeltTime"], "T#%dms" % (struct.unpack("<q", other["values"]["G_BeltTime"])[0] // 1_000_000)
                         if struct.unpack("<q", other["values"]["G_BeltTime"])[0] % 1_000_000_000 else
                         "T#%ds" % (struct.unpack("<q", other["values"]["G_BeltTime"])[0] // 1_000_000_000))

    def test_both_copies_corrupt_is_a_cold_start(self):
        self.belt(CONVEYOR, "--force", "G_StartButton=TRUE", seconds="200ms")
        for s in (".a", ".b"):
            if os.path.exists(self.ret + s):
                with open(self.ret + s, "r+b") as f:
                    f.truncate(50)
        w, err = self.belt(CONVEYOR)
        self.assertIn("too short (50 bytes) (ignored)", err)
        self.assertIn("retain: cold start: no valid copy", err)
        self.assertEqual(w["G_BeltTime"], "T#0ms")


class TestVarTypes(unittest.TestCase):
    """DATE, TOD, DT and WSTRING in a user's own project (vartypes.st): watched, set, forced and
    retained by deltaplc-runtime like any INT, malformed values refused before anything runs."""
    APP = os.path.join(APPS, "vartypes.dplc")
    WATCH = ("--watch", "G_Shift", "--watch", "G_Day", "--watch", "G_Batch", "--watch", "G_Stamp")

    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.ret = os.path.join(self.tmp, "ret")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def shift(self, *extra, app=None):
        r = run("--app-file", app or self.APP, "--run-for", "100ms", "--json", "--retain-file", self.ret,
                *self.WATCH, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return summary(r.stdout)["watched"], r.stderr

    def test_list_vars_shows_the_types(self):
        r = run("--app-file", self.APP, "--list-vars")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = {line.split()[0]: line.split()[1:] for line in r.stdout.splitlines() if line.startswith("G_")}
        self.assertEqual(rows["G_Shift"], ["TOD", "TOD#00:00:00"])
        self.assertEqual(rows["G_Day"], ["DATE", "D#1970-01-01"])
        self.assertEqual(rows["G_Batch"], ["WSTRING", '""'])
        self.assertEqual(rows["G_Stamp"], ["DT", "DT#1970-01-01-00:00:00"])
        # the file's manifest lists them too (stc writes it from the same table)
        lines = manifest(read_bytes(self.APP)).splitlines()
        self.assertIn("variables 5 retained=3", lines)
        for line in ("var G_Shift TOD - retain", "var G_Day DATE - retain", "var G_Batch WSTRING - retain",
                     "var G_Stamp DT -"):
            self.assertIn(line, lines)

    def test_set_watch_force_and_warm_restart(self):
        # --set: written before the first cycle; 100 cycles of + 1 ms follow
        w, err = self.shift("--set", "G_Shift=TOD#12:30:15.25", "--set", "G_Day=D#2024-02-29",
                            "--set", 'G_Batch="Lot $00E4 7"')
        self.assertIn("retain: cold start: no valid copy", err)
        self.assertEqual(w, {"G_Shift": "TOD#12:30:15.35", "G_Day": "D#2024-02-29", "G_Batch": '"Lot $00E4 7"',
                             "G_Stamp": "DT#2024-02-29-12:30:15.35"})
        # the copy holds the values in their storage form: ns, and length + UTF-16 code units
        copy, _ = retain_format.newest(self.ret)
        self.assertEqual(set(copy["values"]), {"G_Shift", "G_Day", "G_Batch"})
        self.assertEqual(copy["values"]["G_Shift"], struct.pack("<q", 45015350 * 1_000_000))
        self.assertEqual(copy["values"]["G_Day"], struct.pack("<q", 19782 * 86400 * 10**9))
        batch = copy["values"]["G_Batch"]
        self.assertEqual(len(batch), 8 + 2 * 81)
        self.assertEqual(batch[:8 + 14], struct.pack("<Q", 7) + "Lot \u00e4 7".encode("utf-16-le"))
        # warm restart: restored, the clock goes on; a force wins over the program
        w, err = self.shift("--force", "G_Stamp=DT#2024-12-24-18:00:00", "--force", 'G_Batch="$"forced$""')
        self.assertIn("restored=3 missing=0", err)
        self.assertEqual(w, {"G_Shift": "TOD#12:30:15.45", "G_Day": "D#2024-02-29", "G_Batch": '"$"forced$""',
                             "G_Stamp": "DT#2024-12-24-18:00:00"})
        # --cold initialises them
        w, err = self.shift("--cold")
        self.assertIn("retain: cold start (--cold): 3 retained variables initialised", err)
        self.assertEqual(w, {"G_Shift": "TOD#00:00:00.1", "G_Day": "D#1970-01-01", "G_Batch": '""',
                             "G_Stamp": "DT#1970-01-01-00:00:00.1"})

    def test_another_shape_is_a_cold_start(self):
        self.shift("--set", 'G_Batch="kept?"', "--set", "G_Day=D#2000-01-01")
        with open(os.path.join(SRC, "vartypes.st")) as f:
            src = f.read().replace("G_Batch : WSTRING;", "G_Batch : WSTRING[40];")
        st = os.path.join(self.tmp, "vartypes40.st")
        with open(st, "w") as f:
            f.write(src)
        app = os.path.join(self.tmp, "vartypes40.dplc")
        b = subprocess.run([STC, "--app", app, st], capture_output=True, text=True, timeout=120)
        self.assertEqual(b.returncode, 0, b.stderr)
        w, err = self.shift(app=app)
        self.assertIn("was saved by another program", err)
        self.assertEqual((w["G_Batch"], w["G_Day"]), ('""', "D#1970-01-01"))

    def test_malformed_values_are_refused_before_anything_runs(self):
        self.shift("--set", "G_Day=D#2024-02-29")
        before = retain_format.newest(self.ret)[0]
        for arg, msg in ((["--set", "G_Shift=TOD#25:00:00"], "'TOD#25:00:00' is not a valid TOD: the hour must be 0..23"),
                         (["--force", "G_Day=D#2023-02-29"],
                          "'D#2023-02-29' is not a valid DATE: the day must be 1..28 in 2023-02"),
                         (["--set", "G_Stamp=DT#2300-01-01-00:00:00"],
                          "DT#2300-01-01-00:00:00 is out of range for DT (outside the years 1678..2262"),
                         (["--set", "G_Day=TOD#12:00:00"],
                          "'TOD#12:00:00' is not a valid DATE: the literal is typed TOD#, the variable is DATE"),
                         (["--set", 'G_Batch="a$Q"'],
                          "'\"a$Q\"' is not a valid WSTRING: unknown escape '$Q' (a code unit is $ and four hex digits)"),
                         (["--set", 'G_Batch="x"y"'],
                          "is not a valid WSTRING: a double quote inside a quoted WSTRING must be written $\"")):
            # a good value before the bad one is not written either
            r = run("--app-file", self.APP, "--run-for", "100ms", "--retain-file", self.ret,
                    "--set", "G_Shift=TOD#01:00:00", *arg)
            self.assertEqual(r.returncode, 2, arg)
            self.assertIn(msg, r.stderr)
            self.assertEqual(retain_format.newest(self.ret)[0], before, arg)


class TestBuild(unittest.TestCase):
    """`deltaplc build DIR`: an ST project folder -> DIR.dplc (stc --app), run by the runtime."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.tool = os.environ["DELTAPLC_TOOL"]

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def build(self, *args):
        return subprocess.run([self.tool, "build", *args], capture_output=True, text=True, timeout=120)

    def test_project_folder_to_a_running_file(self):
        proj = os.path.join(self.tmp, "conveyor")
        os.makedirs(os.path.join(proj, "src"))
        shutil.copy(os.path.join(SRC, "conveyor", "conveyor.st"), os.path.join(proj, "src", "conveyor.st"))
        with open(os.path.join(proj, "README.txt"), "w") as f:
            f.write("not ST\n")
        r = self.build(proj + "/")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.tmp, "conveyor.dplc")
        self.assertIn("-> " + out, r.stdout)
        self.assertIn("sources conveyor.st", manifest(read_bytes(out)))
        r = run("--app-file", out, "--run-for", "100ms", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(summary(r.stdout)["application_summary"]["configuration"], "C_Conveyor")
        # -o names the output.
        r = self.build(proj, "-o", os.path.join(self.tmp, "x.dplc"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read_bytes(os.path.join(self.tmp, "x.dplc"))[:8], b"DPLC-APP")
        # A full disk is an error; the device is written into, never replaced by a rename (it was).
        r = self.build(proj, "-o", "/dev/full")
        self.assertEqual(r.returncode, 1, r.stdout)
        self.assertIn("cannot write /dev/full: No space left on device", r.stderr)
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/full").st_mode))

    def test_errors(self):
        lib = os.path.join(self.tmp, "lib")
        os.makedirs(lib)
        with open(os.path.join(lib, "f.st"), "w") as f:
            f.write("FUNCTION F_Twice : INT\nVAR_INPUT\n    X : INT;  (* a value *)\nEND_VAR\n"
                    "F_Twice := X * 2;\nEND_FUNCTION\n")
        r = self.build(lib)
        self.assertEqual(r.returncode, 1)
        self.assertIn("lib: no CONFIGURATION in its 1 .st files", r.stderr)
        self.assertFalse(os.path.exists(lib + ".dplc"))
        with open(os.path.join(lib, "g.st"), "w") as f:
            f.write("PROGRAM P\nVAR x : INT; END_VAR\nx := ;\nEND_PROGRAM\n")
        r = self.build(lib)
        self.assertEqual(r.returncode, 1)
        self.assertRegex(r.stderr, r"g\.st:3:6: error: ")
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        r = self.build(empty)
        self.assertEqual((r.returncode, r.stderr.strip()), (1, "deltaplc build: %s: no .st files in this folder" % empty))
        r = self.build(os.path.join(self.tmp, "nope"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a folder", r.stderr)


class TestDelta(unittest.TestCase):
    """plc/ built with stc --app and hosted by the Delta host side (sequence, plant driver) of
    `--app delta`: the same run as with the program linked in, figure for figure."""

    ARGS = ["--run-for", "16s", "--auto", "--pick", "0.15,0,0.75", "--place", "-0.15,0,0.75", "--json"]

    def test_loaded_equals_linked(self):
        delta = os.path.join(APPS, "delta.dplc")
        linked = run("--app", "delta", *self.ARGS, timeout=120)
        loaded = run("--app", "delta", "--app-file", delta, *self.ARGS, timeout=120)
        self.assertEqual(linked.returncode, 0, linked.stderr)
        self.assertEqual(loaded.returncode, 0, loaded.stderr)
        a = summary(linked.stdout)["application_summary"]
        b = summary(loaded.stdout)["application_summary"]
        self.assertGreaterEqual(b["picks_completed"], 1)
        for key in ("picks_completed", "time_to_ready_s", "stroke_time_s", "tracking_error_mm", "peak_torque_percent",
                    "group_state", "phase", "position_m"):
            self.assertEqual(a[key], b[key], key)

    def test_delta_retains_picks_and_taught_points(self):
        with tempfile.TemporaryDirectory() as tmp:
            delta = os.path.join(APPS, "delta.dplc")
            ret = os.path.join(tmp, "ret")
            r = run("--app", "delta", "--app-file", delta, *self.ARGS, "--retain-file", ret,
                    "--watch", "G_Retain.TotalPicks", "--watch-period", "1h", timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            picks = summary(r.stdout)["application_summary"]["picks_completed"]
            self.assertEqual(summary(r.stdout)["watched"]["G_Retain.TotalPicks"], str(picks))
            r = run("--app", "delta", "--app-file", delta, "--run-for", "100ms", "--json", "--retain-file", ret,
                    "--watch", "G_Retain.TotalPicks", "--watch", "G_HostCmd.P2.X", "--watch", "G_HostStatus.Homed",
                    "--watch-period", "1h", timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("retain: warm start", r.stderr)
            self.assertIs(summary(r.stdout)["shutdown"]["drives_disabled"], True)  # the Delta host drives three
            w = summary(r.stdout)["watched"]
            self.assertEqual(w["G_Retain.TotalPicks"], str(picks))
            self.assertAlmostEqual(float(w["G_HostCmd.P2.X"]), -0.15)
            self.assertEqual(w["G_HostStatus.Homed"], "FALSE")  # the homing reference is not retained


    def test_download_into_the_delta_host(self):
        delta = os.path.join(APPS, "delta.dplc")
        with tempfile.TemporaryDirectory() as tmp:
            c = Control(delta, tmp, "--app", "delta", "--auto", "--pick", "0.15,0,0.75", "--place", "-0.15,0,0.75",
                        "--retain-file", os.path.join(tmp, "ret"))
            try:
                time.sleep(1.5)  # powered, homing
                r = c.cmd("download " + delta)
                self.assertTrue(r.startswith("refused the robot is not at rest (group state Group"), r)
                self.assertTrue(c.cmd("stop").startswith("ok stopped"))
                self.assertEqual(c.read("G_HostStatus.State"), "GroupDisabled")
                # Not a program the Delta host can drive: refused, the previous program comes back.
                r = c.cmd("download " + CONVEYOR)
                self.assertIn("refused the runtime cannot host C_Conveyor", r)
                self.assertIn("unknown variable 'G_HostStatus.State'", r)
                self.assertEqual(c.read("G_HostStatus.State"), "GroupDisabled")
                c.cmd("stop")
                r = c.cmd("download " + delta)
                self.assertTrue(r.startswith("ok download: running C_DeltaPlc"), r)
                self.assertIn("restored=13 initialised=0 dropped=0", r)
                self.assertIn("state=running app=C_DeltaPlc", c.cmd("status"))
                self.assertEqual(c.read("G_HostStatus.Homed"), "FALSE")
            finally:
                rc, _, err = c.close()
            self.assertEqual(rc, 0, err)


if __name__ == "__main__":
    unittest.main()

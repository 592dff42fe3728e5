"""Application download over LCM (issue 11): the sender side of DELTAPLC_DOWNLOAD.

    python -m deltaplc_hmi.download FILE [--lcm URL] [--host ID] [--user NAME] [--timeout S]

(what `deltaplc download FILE` runs). The file travels as download_chunk_t pieces of at most
32768 bytes, one at a time: each is answered by a download_reply_t ACK saying how many bytes the
runtime holds (a lost chunk or ACK is resent after 0.3 s, up to 10 times), the last one by the
RESULT: accepted (the runtime runs the new program) or refused with the runtime's reason. The
runtime checks the reassembled file's SHA-256 against the one sent here before it looks at it.
The gateway's engineer download (server.py) calls send() from a worker thread.
Exit status: 0 accepted, 1 refused (the reason on stderr), 2 bad usage / unreadable file,
3 no answer (no runtime with --lcm --app-file on that provider)."""
import argparse
import hashlib
import os
import socket
import sys
import time

import lcm

CH_DOWNLOAD = "DELTAPLC_DOWNLOAD"
CH_REPLY = "DELTAPLC_DOWNLOAD_REPLY"
CHUNK = 32768


class NoAnswer(Exception):
    pass


def send(data, name, url=None, host=None, user="", chunk_timeout=0.3, retries=10, result_timeout=20.0):
    """Sends `data` (the bytes of a .dplc file); returns (accepted, text). Raises NoAnswer."""
    from deltaplc import download_chunk_t, download_reply_t
    host = host or "deltaplc-download-%s-%d" % (socket.gethostname(), os.getpid())
    transfer = time.time_ns() // 1000  # grows per host, also across runs (the runtime drops replays)
    sha = hashlib.sha256(data).hexdigest()
    lc = lcm.LCM(url) if url else lcm.LCM()
    replies = []

    def on_reply(channel, raw):
        try:
            r = download_reply_t.decode(raw)
        except Exception:
            return
        if r.host == host and r.transfer == transfer:
            replies.append(r)

    sub = lc.subscribe(CH_REPLY, on_reply)

    def wait(seconds):
        deadline = time.monotonic() + seconds
        while not replies and time.monotonic() < deadline:
            lc.handle_timeout(max(1, int((deadline - time.monotonic()) * 1000)))
        return replies.pop(0) if replies else None

    try:
        offset, tries = 0, 0
        while True:
            m = download_chunk_t()
            m.utime = time.time_ns() // 1000
            m.host, m.user, m.transfer, m.name, m.sha256 = host, user, transfer, name, sha
            m.total, m.offset = len(data), offset
            m.data = data[offset:offset + CHUNK]
            m.size = len(m.data)
            lc.publish(CH_DOWNLOAD, m.encode())
            answer = wait(chunk_timeout)
            if answer is None:
                tries += 1
                if tries > retries:
                    raise NoAnswer("no answer on %s after %d tries at offset %d"
                                   % (url or "the default provider", tries, offset))
                continue
            # ACK of the whole file: verified, the runtime is swapping programs (may take seconds).
            while answer is not None and answer.kind != download_reply_t.RESULT and answer.received >= len(data):
                answer = wait(result_timeout)
            if answer is None:
                raise NoAnswer("the runtime took the file but gave no verdict within %g s" % result_timeout)
            if answer.kind == download_reply_t.RESULT:
                return bool(answer.accepted), answer.text
            # ACK: resume where the runtime says (after a lost chunk it is behind `offset`).
            tries = 0 if answer.received > offset else tries + 1
            if tries > retries:
                raise NoAnswer("the runtime does not take the chunk at offset %d" % offset)
            offset = answer.received
    finally:
        lc.unsubscribe(sub)


def main(argv=None):
    p = argparse.ArgumentParser(prog="deltaplc download",
                                description="download an application file (.dplc, `stc --app`) into a running "
                                            "deltaplc-runtime over LCM (it needs --app-file --lcm URL --lcm-download)")
    p.add_argument("file")
    p.add_argument("--lcm", default="default", help="LCM provider URL (default: $LCM_DEFAULT_URL or LCM's default)")
    p.add_argument("--host", help="host id the runtime answers to (default: deltaplc-download-HOSTNAME-PID)")
    p.add_argument("--user", default=os.environ.get("USER", ""), help="user name for the runtime's log")
    p.add_argument("--timeout", type=float, default=20.0, help="seconds to wait for the runtime's verdict (default 20)")
    a = p.parse_args(argv)
    if not (0.1 <= a.timeout <= 3600):  # also NaN: every comparison with it is False
        p.error("--timeout must be a number of seconds in 0.1..3600, not %r" % a.timeout)
    try:
        with open(a.file, "rb") as f:
            data = f.read()
    except OSError as e:
        print("deltaplc download: cannot read %s: %s" % (a.file, e.strerror), file=sys.stderr)
        return 2
    if not data:
        print("deltaplc download: %s is empty" % a.file, file=sys.stderr)
        return 2
    url = None if a.lcm == "default" else a.lcm
    try:
        ok, text = send(data, os.path.basename(a.file), url=url, host=a.host, user=a.user, result_timeout=a.timeout)
    except NoAnswer as e:
        print("deltaplc download: %s (is a deltaplc-runtime running with --app-file FILE --lcm URL?)" % e, file=sys.stderr)
        return 3
    if ok:
        print("deltaplc download: accepted: %s" % text)
        return 0
    print("deltaplc download: refused: %s" % text, file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())

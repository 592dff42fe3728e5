"""The RETAIN copy format of deltaplc-runtime (runtime/README.md), read independently of the
runtime's C++ for the tests: header, records, CRC-32 (zlib's, IEEE)."""
import struct
import zlib

HEADER = 108


def decode(data):
    """The copy as a dict, or None with the reason when it is not valid."""
    if len(data) < HEADER + 4:
        return None, "too short (%d bytes)" % len(data)
    if data[:8] != b"DPLC-RET":
        return None, "bad magic"
    body = struct.unpack_from("<I", data, 104)[0]
    if len(data) != HEADER + body + 4:
        return None, "length mismatch"
    if zlib.crc32(data[:-4]) != struct.unpack_from("<I", data, len(data) - 4)[0]:
        return None, "CRC mismatch"
    fmt, count, seq, task_ns, wall_ns = struct.unpack_from("<IIQqq", data, 8)
    copy = {"sequence": seq, "task_ns": task_ns, "wall_ns": wall_ns,
            "hash": data[40:104].decode().rstrip(), "values": {}}
    at = HEADER
    for _ in range(count):
        (n,) = struct.unpack_from("<H", data, at)
        name = data[at + 2:at + 2 + n].decode()
        at += 2 + n
        (n,) = struct.unpack_from("<H", data, at)
        typ = data[at + 2:at + 2 + n].decode()
        at += 2 + n
        code, size = struct.unpack_from("<BI", data, at)
        at += 5
        raw = data[at:at + size]
        at += size
        copy["values"][name] = struct.unpack("<I", raw)[0] if typ in ("UDINT", "DINT") and size == 4 else raw
    return copy, ""


def newest(path):
    """(newest valid copy or None, number of invalid copies present) of PATH.a / PATH.b."""
    best, invalid = None, 0
    for suffix in (".a", ".b"):
        try:
            with open(path + suffix, "rb") as f:
                data = f.read()
        except FileNotFoundError:
            continue
        c, _ = decode(data)
        if c is None:
            invalid += 1
        elif best is None or c["sequence"] > best["sequence"]:
            best = c
    return best, invalid

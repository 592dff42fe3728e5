#!/usr/bin/env python3
"""python-canopen (an independent CANopen stack) as the master of deltaplc-drive-sim, per the EDS
file: SDO reads and writes by name, the server's abort codes, a PDO mapping configured with
python-canopen's own PDO code, NMT, and the CiA 402 states through RPDO/TPDO at python's SYNC."""
import sys
import time

import canopen
from canopen.sdo.exceptions import SdoAbortedError

eds = sys.argv[1]
net = canopen.Network()
net.connect(interface="socketcan", channel="vcan0")
node = net.add_node(2, eds)
node.sdo.RESPONSE_TIMEOUT = 2.0


def expect_abort(fn, code, what):
    try:
        fn()
    except SdoAbortedError as e:
        assert e.code == code, f"{what}: abort {e.code:#010x}, expected {code:#010x}"
        print(f"abort ok: {what} -> {e.code:#010x}")
        return
    raise AssertionError(f"{what}: no abort")


assert node.sdo["Device type"].raw == 0x00020192
assert node.sdo["Identity object"]["Product code"].raw == 0x402
assert node.sdo[0x1018][4].raw == 2, "serial number = node ID"
assert node.sdo["Gear ratio"]["Motor revolutions"].raw == 16
node.sdo["Producer heartbeat time"].raw = 100
assert node.sdo["Producer heartbeat time"].raw == 100
expect_abort(lambda: setattr(node.sdo["Modes of operation"], "raw", 3), 0x06090030, "mode 3 (only CST)")
expect_abort(lambda: setattr(node.sdo["Statusword"], "raw", 1), 0x06010002, "write the read-only statusword")
expect_abort(lambda: node.sdo.upload(0x2000, 0), 0x06020000, "read a missing object")
expect_abort(lambda: node.sdo.upload(0x1018, 9), 0x06090011, "read a missing sub-index")
node.sdo["Modes of operation"].raw = 10

# PDO mapping with python-canopen's PDO code (SDO writes in its own order).
node.tpdo.read()
node.rpdo.read()
t1 = node.tpdo[1]
t1.clear()
t1.add_variable("Statusword")
t1.add_variable("Position actual value")
t1.add_variable("Torque actual value")
t1.trans_type = 1
t1.enabled = True
r1 = node.rpdo[1]
r1.clear()
r1.add_variable("Controlword")
r1.add_variable("Target torque")
r1.trans_type = 1
r1.enabled = True
node.tpdo.save()
node.rpdo.save()
assert node.sdo[0x1A00][1].raw == 0x60410010 and node.sdo[0x1A00][0].raw == 3
node.nmt.state = "OPERATIONAL"
time.sleep(0.05)

state_of = {0x40: "SWITCH ON DISABLED", 0x21: "READY TO SWITCH ON", 0x23: "SWITCHED ON", 0x27: "OPERATION ENABLED"}


def cycle(cw, n=1):
    sw = None
    for _ in range(n):
        r1["Controlword"].raw = cw
        r1["Target torque"].raw = 0
        r1.transmit()
        net.sync.transmit()
        t1.wait_for_reception(timeout=2.0)
        sw = t1["Statusword"].raw
    return sw


seen = []
sw = cycle(0x00, 3)
seen.append(state_of.get(sw & 0x4F if (sw & 0x4F) == 0x40 else sw & 0x6F))
for cw, want in ((0x06, 0x21), (0x07, 0x23), (0x0F, 0x27)):
    for _ in range(400):  # enable waits for the holding brake to open (plant time per SYNC)
        sw = cycle(cw)
        if sw & 0x6F == want:
            break
    assert sw & 0x6F == want, f"controlword {cw:#x}: statusword {sw:#06x}"
    seen.append(state_of[want])
assert node.sdo["Modes of operation display"].raw == 10
# Quick stop (controlword 0x02) from Operation enabled: the drive brakes, then Switch on disabled.
for _ in range(2000):
    sw = cycle(0x02)
    if sw & 0x4F == 0x40:
        break
assert sw & 0x4F == 0x40, f"quick stop: statusword {sw:#06x}"
seen.append("QUICK STOP -> SWITCH ON DISABLED")
node.nmt.state = "PRE-OPERATIONAL"
net.disconnect()
print("states:", " -> ".join(seen))
print("PYMASTER-OK")

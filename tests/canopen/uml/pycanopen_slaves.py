#!/usr/bin/env python3
"""Three python-canopen LocalNodes (IDs 1, 2, 3, object dictionary from the EDS file) for
deltaplc's master to configure and run: python-canopen's SDO server and NMT slave answer the
start-up, its PDO code reads the mapping our master wrote and sends the TPDOs at each SYNC (a slow
SYNC: our master waits for the answers). A minimal CiA 402 statusword follows the controlword.
Prints PYSLAVES-OK and what it saw when stopped with SIGINT."""
import signal
import sys
import threading

import canopen

eds = sys.argv[1]
net = canopen.Network()
net.connect(interface="socketcan", channel="vcan0")
nodes = []
for nid in (1, 2, 3):
    n = canopen.LocalNode(nid, eds)
    net.add_node(n)
    nodes.append(n)
stats = {"syncs": 0, "tpdos": 0, "rpdos": 0, "mapped": {}}
ready = {}
lock = threading.Lock()


def on_write(index, subindex, od, data, node):
    if index == 0x6060:  # the drive shows the mode it runs
        node.data_store.setdefault(0x6061, {})[0] = bytes(data)


for n in nodes:
    n.add_write_callback(lambda index, subindex, od, data, n=n: on_write(index, subindex, od, data, n))
    n.nmt.send_command(0x80)  # boot-up, then pre-operational


def statusword(cw):
    if cw & 0x0F == 0x0F:
        return 0x0627
    if cw & 0x07 == 0x07:
        return 0x0223
    if cw & 0x07 == 0x06:
        return 0x0221
    return 0x0240


def on_sync(can_id, data, timestamp):
    with lock:
        stats["syncs"] += 1
        for n in nodes:
            if n.nmt.state != "OPERATIONAL":
                continue
            if n.id not in ready:  # the mapping our master wrote, read with python-canopen's PDO code
                n.tpdo.read()
                n.rpdo.read()
                for m in n.rpdo.map.values():
                    if m.enabled:
                        m.add_callback(lambda m: stats.__setitem__("rpdos", stats["rpdos"] + 1))
                stats["mapped"][n.id] = [[v.name for v in m.map] for m in n.tpdo.map.values() if m.enabled]
                ready[n.id] = True
            cw = 0
            for m in n.rpdo.map.values():
                if m.enabled and m.is_received:
                    for v in m.map:
                        if v.od.index == 0x6040:
                            cw = v.raw
            n.set_data(0x6041, 0, statusword(cw).to_bytes(2, "little"))
            for m in n.tpdo.map.values():
                if not m.enabled or m.trans_type is None or m.trans_type > 240:
                    continue
                for v in m.map:
                    v.raw = n.sdo[v.od.index].raw if v.od.subindex == 0 else n.sdo[v.od.index][v.od.subindex].raw
                m.transmit()
                stats["tpdos"] += 1


net.subscribe(0x080, on_sync)
stop = threading.Event()
signal.signal(signal.SIGINT, lambda *a: stop.set())
signal.signal(signal.SIGTERM, lambda *a: stop.set())
print("slaves up", flush=True)
stop.wait(120)
with lock:
    ok = (len(ready) == 3 and stats["rpdos"] > 0 and stats["tpdos"] > 0 and
          all(m and m[0] == ["Statusword", "Position actual value", "Torque actual value"] for m in stats["mapped"].values()))
    print("seen:", stats)
    print("PYSLAVES-OK" if ok else "PYSLAVES-FAILED")
net.disconnect()

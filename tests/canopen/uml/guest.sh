#!/bin/bash
# Runs as /init of a user-mode Linux kernel booted by uml_test.py with the host's file system as
# root (hostfs): loads the CAN modules, makes vcan0, runs the scenarios named in DELTAPLC_SCENARIOS
# (each writes into $DELTAPLC_OUT/<scenario>/), prints DELTAPLC-UML-DONE and powers off.
# Environment (from the kernel command line): DELTAPLC_BUILD, DELTAPLC_SRC, DELTAPLC_OUT,
# DELTAPLC_PY (the venv's python), DELTAPLC_SCENARIOS (comma-separated).
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t tmpfs tmpfs /run 2>/dev/null
B=$DELTAPLC_BUILD; S=$DELTAPLC_SRC; O=$DELTAPLC_OUT
RT=$B/runtime/deltaplc-runtime; SIM=$B/sim/drive_sim/deltaplc-drive-sim
M=/usr/lib/uml/modules/$(uname -r)/kernel
for m in net/can/can.ko net/can/can-raw.ko net/can/can-bcm.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
  busybox insmod "$M/$m" || echo "DELTAPLC-UML: insmod $m failed"
done
# candump is the slowest reader in the VM: let its queue grow instead of dropping (64 MiB).
echo 134217728 > /proc/sys/net/core/rmem_max
ip link add dev vcan0 type vcan && ip link set vcan0 txqueuelen 1000 && ip link set up vcan0 || echo "DELTAPLC-UML: no vcan0"

# candump with every error class: vcan0,0:0 all frames, #FFFFFFFF error frames.
# Written to tmpfs (hostfs writes are slow in the VM) with a 64 MiB receive buffer; -d reports drops.
capture_start() { CAPFILE=$1; candump -d -r 67108864 -L "vcan0,0:0,#FFFFFFFF" > /run/capture.log 2>/run/capture.err & CAPTURE=$!; sleep 0.2; }
# candump lags behind in the VM: stop it only when its output stopped growing (queue drained).
capture_stop() {
  local a b=-1; for i in $(seq 1 600); do a=$(stat -c %s /run/capture.log); [ "$a" = "$b" ] && break; b=$a; sleep 0.5; done
  kill -INT $CAPTURE 2>/dev/null; wait $CAPTURE 2>/dev/null; cp /run/capture.log "$CAPFILE"; cp /run/capture.err "$CAPFILE.err"; rm -f /run/capture.log; }
sim_start() { "$SIM" --can vcan0 --nodes 1,2,3 --json "$@" > "$D/sim.json" 2> "$D/sim.err" & SIMPID=$!; sleep 0.3; }
sim_stop() { kill -INT $SIMPID 2>/dev/null; wait $SIMPID 2>/dev/null; }
timed() { local t0 t1; t0=$(date +%s%N); "$@"; local rc=$?; t1=$(date +%s%N); echo "$rc $(( (t1 - t0) / 1000000 ))" > "$D/rc"; }

# Power-up, homing, 10 pick-and-place cycles, stop: runtime and drive simulator as two processes.
scenario_robot() {
  capture_start "$D/candump.log"
  sim_start --initial-joints -0.6,-0.6,-0.6
  timed "$RT" --io socketcan:vcan0 --run-for 14.8s --auto --cycles 10 --dwell 0.01 --json > "$D/rt.json" 2> "$D/rt.err"
  sim_stop
  capture_stop
}

# Bus faults while the robot is homing (the drive simulator injects them at 1.2 s of plant time).
scenario_heartbeat() {
  sim_start --inject 1.2s:silent:2
  timed "$RT" --io socketcan:vcan0 --run-for 1.6s --auto --can-tpdo-missing 100000 --json > "$D/rt.json" 2> "$D/rt.err"
  sim_stop
}
scenario_drivefault() {
  sim_start --inject 1.2s:fault:1:0x2310
  timed "$RT" --io socketcan:vcan0 --run-for 1.3s --auto --json > "$D/rt.json" 2> "$D/rt.err"
  sim_stop
}
# Drive 2's RPDO lost from 1.2 s on (everything else arrives): the drive faults itself after its
# deadline (0x1400:5, written by the master) per 0x6007, the PLC sees the drive fault.
scenario_rpdoloss() {
  sim_start --inject 1.2s:rpdo-lost:2
  timed "$RT" --io socketcan:vcan0 --run-for 1.4s --auto --json > "$D/rt.json" 2> "$D/rt.err"
  sim_stop
}
# The master dies (SIGKILL, no controlled stop) while the robot homes on the real-time clock: SYNC
# stops, every drive detects it after its SYNC timeout (0x1006, announced by the master on the
# real-time clock only) and reacts per 0x6007 (EMCY 0x8100).
scenario_masterloss() {
  capture_start "$D/candump.log"
  sim_start
  "$RT" --io socketcan:vcan0 --clock realtime --run-for 60s --auto > /dev/null 2> "$D/rt.err" & RTP=$!
  sleep 3; kill -KILL $RTP; wait $RTP; echo "$? 0" > "$D/rc"
  sleep 1
  sim_stop
  capture_stop
}
# Garbage from before the start-up to the end: an unknown COB-ID and TPDO1 of node 1 with DLC 3.
scenario_garbage() {
  sim_start
  cangen vcan0 -I 7E0 -L 2 -g 2 -n 100000 & G1=$!
  cangen vcan0 -I 181 -L 3 -g 2 -n 100000 & G2=$!
  timed "$RT" --io socketcan:vcan0 --run-for 1s --auto --json > "$D/rt.json" 2> "$D/rt.err"
  kill $G1 $G2; wait $G1 $G2 2>/dev/null
  sim_stop
}
# Cable pull: the interface goes down while the robot homes (paced to the wall clock).
scenario_linkdown() {
  sim_start
  ( sleep 1.5; ip link set vcan0 down ) & DOWN=$!
  timed "$RT" --io socketcan:vcan0 --pace --run-for 2.5s --auto --json > "$D/rt.json" 2> "$D/rt.err"
  wait $DOWN
  ip link set vcan0 up
  sim_stop
}
# python-canopen (independent stack) as master of our drive simulator, per the EDS.
scenario_pymaster() {
  sim_start --sync-period 10ms  # 10 ms of plant time per SYNC: python's slow SYNC still reaches the states quickly
  timed "$DELTAPLC_PY" "$S/tests/canopen/uml/pycanopen_master.py" "$S/sim/drive_sim/deltaplc_drive.eds" > "$D/out.txt" 2>&1
  sim_stop
}
# Our master configures and runs python-canopen LocalNodes at a slow (lock-step) SYNC.
scenario_pyslaves() {
  "$DELTAPLC_PY" "$S/tests/canopen/uml/pycanopen_slaves.py" "$S/sim/drive_sim/deltaplc_drive.eds" > "$D/slaves.txt" 2>&1 & PY=$!
  sleep 4
  timed "$RT" --io socketcan:vcan0 --run-for 0.3s --json > "$D/rt.json" 2> "$D/rt.err"
  kill -INT $PY; wait $PY
}

IFS=, read -r -a list <<< "$DELTAPLC_SCENARIOS"
for s in "${list[@]}"; do
  D="$O/$s"; mkdir -p "$D"
  echo "DELTAPLC-UML: scenario $s"
  "scenario_$s"
done
echo "DELTAPLC-UML-DONE"
busybox poweroff -f

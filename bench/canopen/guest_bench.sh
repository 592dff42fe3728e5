#!/bin/bash
# /init of the user-mode Linux kernel booted by bench_canopen_bus: vcan0, the drive simulator, the
# probe in both SYNC modes, cyclictest; results as JSON lines into $DELTAPLC_OUT/bench.jsonl.
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc; mount -t sysfs sys /sys
M=/usr/lib/uml/modules/$(uname -r)/kernel
for m in net/can/can.ko net/can/can-raw.ko net/can/can-bcm.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do busybox insmod "$M/$m"; done
echo 134217728 > /proc/sys/net/core/rmem_max
ip link add dev vcan0 type vcan && ip link set vcan0 txqueuelen 1000 && ip link set up vcan0
B=$DELTAPLC_BUILD; O=$DELTAPLC_OUT; N=${DELTAPLC_CYCLES:-10000}
: > "$O/bench.jsonl"
"$B/sim/drive_sim/deltaplc-drive-sim" --can vcan0 --nodes 1,2,3 > /dev/null 2>&1 & SIM=$!
sleep 0.3
"$B/bench/canopen/deltaplc-canopen-probe" --can vcan0 --mode both --cycles "$N" >> "$O/bench.jsonl" 2>> "$O/bench.err"
kill -INT $SIM; wait $SIM
# The full mapping (0x606C in TPDO2): its bus load, for comparison with the default (compact).
"$B/sim/drive_sim/deltaplc-drive-sim" --can vcan0 --nodes 1,2,3 > /dev/null 2>&1 & SIM=$!
sleep 0.3
"$B/bench/canopen/deltaplc-canopen-probe" --can vcan0 --mode task --mapping full --cycles 2000 | sed 's/"mode": "task"/"mode": "full"/' >> "$O/bench.jsonl" 2>> "$O/bench.err"
kill -INT $SIM; wait $SIM
"$B/bench/canopen/deltaplc-canopen-probe" --cyclictest "$N" >> "$O/bench.jsonl" 2>> "$O/bench.err"
echo DELTAPLC-BENCH-DONE
busybox poweroff -f

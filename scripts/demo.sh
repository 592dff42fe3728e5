#!/usr/bin/env bash
# deltaplc demo — what `make run` shows: the PLC program (plc/, IEC 61131-3 ST compiled by stc)
# hosted by the soft-PLC runtime on the simulated Delta robot, paced to the wall clock.
#
# The runtime's host side does what an HMI would: power up (FB_GroupPower), homing and the move to
# the origin (FB_GroupHome), then the automatic pick-and-place between two taught points
# (FB_MovePickPlace, time-optimal strokes). A status line (group state, fig. 4-6 phase, platform
# position, round trips, tracking error against the plant's true position, peak motor torque, cycle
# statistics) is redrawn in place four times a second, cut to the terminal's width; Ctrl-C (also
# SIGTERM, SIGHUP) stops the robot on its path (FB_GroupStop), powers the drives off, and prints the
# summary. Without a terminal the status comes as plain lines.
#
# usage: scripts/demo.sh [BUILD_DIR] [extra deltaplc-runtime options]   (default: build)
#   DEMO_SECONDS=N  stop by itself after N s (default: run until Ctrl-C)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-build}"
shift || true
case "$BUILD" in /*) ;; *) BUILD="$PWD/$BUILD" ;; esac  # relative to the caller, as make passes it
EXE="$BUILD/runtime/deltaplc-runtime"

if [[ ! -x "$EXE" ]]; then
  if [[ ! -f "$BUILD/build.ninja" && ! -f "$BUILD/Makefile" ]]; then
    echo "demo: configuring $BUILD ..." >&2
    cmake -S "$ROOT" -B "$BUILD" -G Ninja >/dev/null
  fi
  echo "demo: building deltaplc-runtime ..." >&2
  cmake --build "$BUILD" --target deltaplc-runtime >/dev/null
fi

RUN_FOR=()
if [[ -n "${DEMO_SECONDS:-}" ]]; then RUN_FOR=(--run-for "${DEMO_SECONDS}s"); fi

cat <<TXT

deltaplc — the PLC program on the simulated Delta robot (paced to the wall clock)
  plc/ C_DeltaPlc: MotionTask 1 ms (PRG_Motion), PlanningTask 10 ms (PRG_Planning), CiA 402 drives in CST
  sequence: power-up -> homing (switch, index, offset) -> origin [0, 0, 0.700] m -> auto pick-and-place
  taught points P1 [0.15, 0, 0.75] m, P2 [-0.15, 0, 0.75] m, lift 25 mm, time-optimal strokes, 50 ms dwell
  homing takes about 12 s; Ctrl-C: controlled stop on the path, drives off, summary

TXT

# The web HMI (issue 15, host_ui/): the runtime publishes over LCM (--lcm), `deltaplc hmi serve`
# bridges it to the browser on 127.0.0.1:${HMI_PORT:-8080}. A demo user is made on the first run.
HMI=()
TOOL="$BUILD/tools/deltaplc/deltaplc"
if [[ -x "$TOOL" && -f "$BUILD/host_ui/web/app.js" && "${DEMO_HMI:-1}" != 0 ]] &&
   ! "$EXE" --lcm default --run-for 1ms >/dev/null 2>&1; then
  # LCM's udpm provider needs a multicast route (e.g. `ip route add 224.0.0.0/4 dev lo` as root)
  echo "  HMI off: LCM cannot open its default provider here (no multicast route?)"
  echo
elif [[ -x "$TOOL" && -f "$BUILD/host_ui/web/app.js" && "${DEMO_HMI:-1}" != 0 ]]; then
  HMI_DIR="$BUILD/hmi"
  mkdir -p "$HMI_DIR"
  if [[ ! -s "$HMI_DIR/demo-password" ]]; then
    head -c 12 /dev/urandom | base64 | tr -d '/+=' > "$HMI_DIR/demo-password"
    "$TOOL" hmi adduser operator --role operator --users "$HMI_DIR/users.json" --password-stdin \
      < "$HMI_DIR/demo-password" >/dev/null
  fi
  # the gateway lives as long as the runtime, which replaces this shell below (exec: same pid, so
  # signals such as Ctrl-C reach it directly)
  RT_PID=$$
  (
    "$TOOL" hmi serve --port "${HMI_PORT:-8080}" --users "$HMI_DIR/users.json" --audit "$HMI_DIR/audit.jsonl" \
      > "$HMI_DIR/gateway.log" 2>&1 &
    gw=$!
    while kill -0 "$RT_PID" 2>/dev/null && kill -0 "$gw" 2>/dev/null; do sleep 0.5; done
    kill "$gw" 2>/dev/null
  ) > /dev/null 2>&1 &
  HMI=(--lcm default)
  echo "  HMI: http://127.0.0.1:${HMI_PORT:-8080}/  (user operator, password $(cat "$HMI_DIR/demo-password"); log $HMI_DIR/gateway.log)"
  echo
fi

exec "$EXE" --app delta --io sim --clock simulated --pace --auto \
  --pick 0.15,0,0.75 --place -0.15,0,0.75 --height 0.025 --period optimal --dwell 0.05 \
  --status-period 250ms "${HMI[@]}" "${RUN_FOR[@]}" "$@"

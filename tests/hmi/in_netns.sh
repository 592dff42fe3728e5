#!/usr/bin/env bash
# Runs a command in a private network namespace with loopback multicast, so that LCM's UDP
# multicast (udpm://239.255.76.67:7667?ttl=0) works without touching the host's routes and tests in
# different namespaces cannot hear each other (/work/shared/notes/lcm-multicast.md).
# usage: tests/hmi/in_netns.sh COMMAND [ARGS...]
set -euo pipefail
if [[ -z "${DELTAPLC_IN_NETNS:-}" ]]; then
  export DELTAPLC_IN_NETNS=1
  if [[ $(id -u) -eq 0 ]]; then exec unshare --net "$0" "$@"; fi
  exec unshare --net --map-root-user "$0" "$@"
fi
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
exec "$@"

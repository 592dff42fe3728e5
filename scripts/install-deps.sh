#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need. Idempotent and quiet:
# it asks apt only for what is missing, and prints nothing when all is there.
set -euo pipefail

PKGS=(
  cmake ninja-build g++ make          # build
  libeigen3-dev                       # sim/ reference model
  libgtest-dev libgmock-dev           # C++ unit tests
  libbenchmark-dev                    # bench/
  clang libclang-rt-14-dev            # libFuzzer + ASan/UBSan build of the compiler
  libxml2-utils                       # xmllint: PLCopen XML validation
  python3                             # test drivers
  rt-tests                            # cyclictest: bench/runtime compares release jitter with it
  libglib2.0-0 python3-venv nodejs chromium iproute2  # issue 15: PyPI lcm needs GLib; host_ui venv, front end; browser tests; ip in tests/hmi netns
  user-mode-linux can-utils busybox-static  # tests/canopen/uml: a real kernel with SocketCAN/vcan, candump, insmod
)
command -v npm >/dev/null || PKGS+=(npm)  # issue 15: Debian's npm, unless nodejs already brings one

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
((${#missing[@]} == 0)) && exit 0

SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

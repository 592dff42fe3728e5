#!/usr/bin/env bash
# portability-check.sh MATIEC_DIR STRUCPP_DIR - compiles st_lib/ + plc/ with the two open IEC 61131-3
# compilers that real runtimes use, built by hand outside the checkout (docs/PORTABILITY.md says how):
#   MATIEC_DIR   a built matiec tree (Beremiz, OpenPLC v3): MATIEC_DIR/iec2c and MATIEC_DIR/lib
#   STRUCPP_DIR  a built STruC++ tree (OpenPLC runtime v4): STRUCPP_DIR/dist/node/cli.js (npm run build)
# Prints PASS or FAIL per peer with the peer's own messages; exits 0 only when both accept the sources.
# Not part of `make test` (CI has no peers); `stc --portable` is the check CI keeps.
set -uo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 MATIEC_DIR STRUCPP_DIR" >&2
  exit 2
fi
matiec_dir=$(cd "$1" 2>/dev/null && pwd) || { echo "error: $1: no such directory" >&2; exit 2; }
strucpp_dir=$(cd "$2" 2>/dev/null && pwd) || { echo "error: $2: no such directory" >&2; exit 2; }
iec2c="$matiec_dir/iec2c"
strucpp="$strucpp_dir/dist/node/cli.js"
[[ -x "$iec2c" && -d "$matiec_dir/lib" ]] || { echo "error: $iec2c or $matiec_dir/lib missing (build matiec first)" >&2; exit 2; }
[[ -f "$strucpp" ]] || { echo "error: $strucpp missing (npm ci && npm run build in $strucpp_dir)" >&2; exit 2; }
command -v node >/dev/null || { echo "error: node not found (STruC++ runs on Node.js)" >&2; exit 2; }

repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
# Declaration order for the single-file compiler: data types first, the CONFIGURATION last;
# POUs may call each other in any order (matiec -p: forward references, as Beremiz runs it).
types=(st_lib/common/DeltaTypes.st st_lib/control/ControlTypes.st st_lib/planning/PlanTypes.st plc/PlcTypes.st)
mapfile -t pous < <(ls st_lib/*/*.st plc/*.st | grep -v -e 'Types\.st$' -e '^plc/DeltaPlc\.st$')
sources=("${types[@]}" "${pous[@]}" plc/DeltaPlc.st)
[[ $(ls st_lib/*/*.st plc/*.st | wc -l) -eq ${#sources[@]} ]] || { echo "error: source list incomplete" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0

# matiec: one input file; -p forward references, -f full error locations; C output into $work/matiec.
mkdir -p "$work/matiec"
cat "${sources[@]}" > "$work/matiec/deltaplc.st"
if (cd "$work/matiec" && "$iec2c" -f -p -I "$matiec_dir/lib" -T "$work/matiec" deltaplc.st) > "$work/matiec.log" 2>&1 \
   && [[ -s "$work/matiec/POUS.c" ]]; then
  echo "matiec  ($(git -C "$matiec_dir" rev-parse --short HEAD 2>/dev/null || echo '?')): PASS (${#sources[@]} files, POUS.c $(wc -l < "$work/matiec/POUS.c") lines)"
else
  echo "matiec  ($(git -C "$matiec_dir" rev-parse --short HEAD 2>/dev/null || echo '?')): FAIL"
  # the peer reports lines of the concatenated file: name the source file and line too
  awk -v list="${sources[*]}" 'BEGIN { n = split(list, f, " "); for (i = 1; i <= n; i++) { c = 0;
         while ((getline l < f[i]) > 0) c++; close(f[i]); first[i] = (i == 1 ? 1 : first[i-1] + len[i-1]); len[i] = c } }
       { print; if (match($0, /deltaplc\.st:[0-9]+/)) { g = substr($0, RSTART + 12, RLENGTH - 12) + 0;
         for (i = n; i >= 1; i--) if (g >= first[i]) { print "    = " f[i] ":" g - first[i] + 1; break } } }' \
      "$work/matiec.log" | sed 's/^/  /'
  status=1
fi

# STruC++: all files on one command line, C++ into $work/strucpp.
mkdir -p "$work/strucpp"
if node "$strucpp" "${sources[@]}" -o "$work/strucpp/deltaplc.cpp" > "$work/strucpp.log" 2>&1 \
   && grep -q "Compilation successful" "$work/strucpp.log"; then
  version="$(node "$strucpp" --version 2>/dev/null | tr -d '\n'), $(git -C "$strucpp_dir" rev-parse --short HEAD 2>/dev/null || echo '?')"
  # what OpenPLC v4 does next: compile the generated C++ against STruC++'s runtime headers
  if g++ -std=c++17 -fsyntax-only -I "$strucpp_dir/src/runtime/include" "$work/strucpp/deltaplc.cpp" \
       > "$work/strucpp-gxx.log" 2>&1; then
    echo "STruC++ ($version): PASS (${#sources[@]} files; its C++ compiles with g++ -std=c++17)"
    grep -E "warning|error" "$work/strucpp.log" | sed 's/^/  /'
  else
    echo "STruC++ ($version): FAIL (accepted, but its C++ does not compile)"
    grep -E "error" "$work/strucpp-gxx.log" | head -20 | sed 's/^/  /'
    status=1
  fi
else
  echo "STruC++ ($(git -C "$strucpp_dir" rev-parse --short HEAD 2>/dev/null || echo '?')): FAIL"
  sed 's/^/  /' "$work/strucpp.log"
  status=1
fi
exit $status

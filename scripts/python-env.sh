#!/usr/bin/env bash
# Makes (or refreshes) the host-side Python venv from the pinned requirements.txt at the top of the
# checkout. Quiet and idempotent: it reinstalls only when requirements.txt changed since the last run.
# usage: scripts/python-env.sh VENV_DIR
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
venv="${1:?usage: python-env.sh VENV_DIR}"
req="$top/requirements.txt"
stamp="$venv/.requirements.sha256"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [[ -x "$venv/bin/python" && "$(cat "$stamp" 2>/dev/null)" == "$want" ]]; then
  exit 0
fi
echo "python-env: installing requirements.txt into $venv" >&2
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check -r "$req"
echo "$want" > "$stamp"

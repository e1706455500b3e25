#!/usr/bin/env bash
# Creates .venv from scripts/requirements.txt if it is missing or stale (the requirements'
# hash is stamped into the venv). Usage: ./scripts/setup_venv.sh   (PYTHON=python3.x to choose)
set -euo pipefail
cd "$(dirname "$0")/.."
req=scripts/requirements.txt
venv=.venv
stamp="$venv/.requirements.sha256"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [[ -x "$venv/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
    echo "setup_venv: $venv is up to date"
    exit 0
fi
# shellcheck source=scripts/ensure_deps.sh
source scripts/ensure_deps.sh
rotordrop_ensure_python_venv
echo "setup_venv: creating $venv from $req"
rm -rf "$venv"
if "${PYTHON:-python3}" -m venv --help >/dev/null 2>&1 && "${PYTHON:-python3}" -c 'import ensurepip' >/dev/null 2>&1; then
    "${PYTHON:-python3}" -m venv "$venv"
else
    "${PYTHON:-python3}" -m virtualenv --quiet "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req"
echo "$want" > "$stamp"
echo "setup_venv: done"

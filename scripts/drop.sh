#!/usr/bin/env bash
# The main job: build the FMU, make the Python virtualenv, run the paper's drop (Kärkkäinen et al.
# 2007, §3.2: 15 000 rpm, 0.1 s) through the FMU with fmpy, and write an orbit plot, a
# contact-force plot and the CSV data.
#
#   ./scripts/drop.sh [--out DIR] [NAME=VALUE ...]
#
# NAME=VALUE pairs set FMU parameters by name, e.g. ./scripts/drop.sh friction.mu=0.45
# (enumerations by item name: friction.model=combined). Default output: out/paper-drop/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build_fmu.sh
./scripts/setup_venv.sh
exec .venv/bin/python scripts/paper_drop.py --fmu "${CARGO_TARGET_DIR:-$PWD/target}/fmu/RotorDrop.fmu" "$@"

#!/usr/bin/env bash
# Builds target/fmu/RotorDrop.fmu: the release cdylib, modelDescription.xml, resources, docs.
# Installs what the build needs first if it is missing (scripts/ensure_deps.sh: libclang).
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/ensure_deps.sh
source scripts/ensure_deps.sh
rotordrop_ensure_build_deps
cargo run --quiet -p fmu-build --release -- "$@"
# The command-line tool too (target/release/rotordrop): the paper-study scripts call it
# (validation_report.py, fig9_critical_speed_map.py); the library is already built, so this is
# only the link.
cargo build --quiet --release --bin rotordrop

#!/usr/bin/env bash
# Builds target/fmu/RotorDrop.fmu: the release cdylib, modelDescription.xml, resources, docs.
# Installs what the build needs first if it is missing (scripts/ensure_deps.sh: libclang).
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/ensure_deps.sh
source scripts/ensure_deps.sh
rotordrop_ensure_build_deps
cargo run --quiet -p fmu-build --release -- "$@"

#!/usr/bin/env bash
# Builds target/fmu/RotorDrop.fmu: the release cdylib, modelDescription.xml, resources, docs.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --quiet -p fmu-build --release -- "$@"

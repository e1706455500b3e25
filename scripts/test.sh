#!/usr/bin/env bash
# All Rust and Python tests: cargo build, cargo test --workspace, the FMU, the venv, pytest.
# A build failure stops at once; test failures are collected, both suites always run, and the
# script ends with cargo's and pytest's counts and exits non-zero if anything failed.
set -uo pipefail
cd "$(dirname "$0")/.."
log_dir="$(mktemp -d)"
trap 'rm -rf "$log_dir"' EXIT
failures=()

step() { echo; echo "=== $*"; }
fatal() { echo; echo "test.sh: FAILED: $*"; exit 1; }

# shellcheck source=scripts/ensure_deps.sh
source scripts/ensure_deps.sh
rotordrop_ensure_build_deps || fatal "build dependencies (libclang, a C compiler)"

step "cargo build --workspace --all-targets"
cargo build --workspace --all-targets || fatal "cargo build"

step "cargo test --workspace"
cargo test --workspace --no-fail-fast 2>&1 | tee "$log_dir/cargo.log"
rc=${PIPESTATUS[0]}
[[ $rc -eq 0 ]] || failures+=("cargo test (exit $rc)")

step "build the FMU"
./scripts/build_fmu.sh || fatal "fmu-build"

step "Python virtualenv"
./scripts/setup_venv.sh || fatal "setup_venv"

step "pytest tests/python"
ROTORDROP_FMU="${CARGO_TARGET_DIR:-$PWD/target}/fmu/RotorDrop.fmu" \
    .venv/bin/python -m pytest -ra tests/python 2>&1 | tee "$log_dir/pytest.log"
rc=${PIPESTATUS[0]}
[[ $rc -eq 0 ]] || failures+=("pytest (exit $rc)")

echo
echo "=== summary"
passed=0; failed=0; ignored=0
while read -r p f i; do
    passed=$((passed + p)); failed=$((failed + f)); ignored=$((ignored + i))
done < <(sed -n 's/^test result: [A-Za-z]*\. \([0-9]*\) passed; \([0-9]*\) failed; \([0-9]*\) ignored.*/\1 \2 \3/p' "$log_dir/cargo.log")
echo "cargo test: $passed passed, $failed failed, $ignored ignored"
echo "pytest: $(tail -n 1 "$log_dir/pytest.log")"
if [[ ${#failures[@]} -gt 0 ]]; then
    echo "test.sh: FAILED: ${failures[*]}"
    exit 1
fi
echo "test.sh: all tests passed"

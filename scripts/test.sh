#!/usr/bin/env bash
# All Rust and Python tests: cargo build, cargo test --workspace, the FMU, the venv, pytest.
# Exits non-zero on the first failure; prints cargo's and pytest's closing lines at the end.
set -uo pipefail
cd "$(dirname "$0")/.."
log_dir="$(mktemp -d)"
trap 'rm -rf "$log_dir"' EXIT

step() { echo; echo "=== $*"; }
fail() { echo; echo "test.sh: FAILED: $*"; exit 1; }

step "cargo build --workspace --all-targets"
cargo build --workspace --all-targets || fail "cargo build"

step "cargo test --workspace"
cargo test --workspace 2>&1 | tee "$log_dir/cargo.log"
cargo_rc=${PIPESTATUS[0]}
[[ $cargo_rc -eq 0 ]] || fail "cargo test (exit $cargo_rc)"

step "build the FMU"
./scripts/build_fmu.sh || fail "fmu-build"

step "Python virtualenv"
./scripts/setup_venv.sh || fail "setup_venv"

step "pytest tests/python"
ROTORDROP_FMU="${CARGO_TARGET_DIR:-$PWD/target}/fmu/RotorDrop.fmu" .venv/bin/python -m pytest -ra tests/python 2>&1 | tee "$log_dir/pytest.log"
py_rc=${PIPESTATUS[0]}

echo
echo "=== summary"
passed=0; failed=0; ignored=0
while read -r p f i; do
    passed=$((passed + p)); failed=$((failed + f)); ignored=$((ignored + i))
done < <(sed -n 's/^test result: [A-Za-z]*\. \([0-9]*\) passed; \([0-9]*\) failed; \([0-9]*\) ignored.*/\1 \2 \3/p' "$log_dir/cargo.log")
echo "cargo test: $passed passed, $failed failed, $ignored ignored"
echo "pytest: $(tail -n 1 "$log_dir/pytest.log")"
[[ $py_rc -eq 0 ]] || fail "pytest (exit $py_rc)"
echo "test.sh: all tests passed"

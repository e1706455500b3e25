"""Every command the README shows works from a fresh clone after ./scripts/drop.sh (issue 11): each
Python script's --help, its --quick form where it has one, the CLI commands, and an expected
failure (a missing FMU) as one clear line and a non-zero exit, never a traceback.

The clone is made with git from this repository's HEAD; its target/ is a link to this one's, as
if ./scripts/drop.sh had been run in it (the FMU and target/release/rotordrop are what drop.sh
leaves)."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def readme_scripts():
    text = (ROOT / "README.md").read_text()
    return sorted(set(re.findall(r"^\.venv/bin/python scripts/([\w/]+\.py)", text, flags=re.M)))


def readme_cli():
    text = (ROOT / "README.md").read_text()
    return sorted(set(re.findall(r"^cargo run --release --bin rotordrop -- (\S+)", text, flags=re.M)))


@pytest.fixture(scope="module")
def clone(tmp_path_factory, fmu):
    d = tmp_path_factory.mktemp("clone") / "rotordrop"
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(d)], check=True, timeout=120)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    (d / "target").symlink_to(target.resolve(), target_is_directory=True)
    return d


def run(clone, *args, timeout=300):
    return subprocess.run([sys.executable, *args], cwd=clone, capture_output=True, text=True,
                          timeout=timeout)


def test_the_readme_shows_the_scripts_and_commands_this_test_runs():
    assert {"study/validation_report.py", "study/whirl_map.py", "study/sensitivity.py",
            "study/fig6_modes.py", "amb/amb_cosim.py"} <= set(readme_scripts())
    assert {"modes", "campbell", "critical-speed-map", "simulate", "bench"} <= set(readme_cli())


@pytest.mark.parametrize("script", readme_scripts())
def test_every_readme_script_has_help_and_fails_cleanly_without_its_fmu(clone, script):
    p = run(clone, f"scripts/{script}", "--help", timeout=60)
    assert p.returncode == 0 and "usage" in p.stdout.lower(), p.stderr
    if script == "amb/amb_cosim.py":
        return  # builds its controller FMU itself; no --fmu option
    p = run(clone, f"scripts/{script}", "--fmu", str(clone / "no" / "such.fmu"), "--quick", timeout=120)
    assert p.returncode != 0, f"{script} accepted a missing FMU"
    assert "Traceback" not in p.stderr, p.stderr
    assert len(p.stderr.strip().splitlines()) <= 2 and "such.fmu" in p.stderr, p.stderr


def test_validation_report_quick_runs_from_the_clone_with_the_binary_drop_sh_built(clone):
    # The newcomer's failure: the report needs target/release/rotordrop, which drop.sh now builds.
    assert (clone / "target" / "release" / "rotordrop").exists()
    p = run(clone, "scripts/study/validation_report.py", "--fmu", "target/fmu/RotorDrop.fmu", "--quick", timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    assert (clone / "out" / "report" / "README.md").exists()


@pytest.mark.parametrize("args", [
    ["modes", "--json"],
    ["campbell", "--stiffness", "3e8", "--speeds", "0,5000,15000", "--json"],
    ["critical-speed-map", "--kmin", "1e5", "--kmax", "1e10", "--json"],
    ["simulate", "--set", "friction.mu=0.3", "--set", "stop_time=0.005", "--out", "drop.csv"],
])
def test_the_readme_cli_commands_run(clone, args):
    exe = clone / "target" / "release" / "rotordrop"
    p = subprocess.run([str(exe), *args], cwd=clone, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    bad = subprocess.run([str(exe), args[0], "--rotor", "no_such_rotor.json"], cwd=clone,
                         capture_output=True, text=True, timeout=60)
    if args[0] != "simulate":
        assert bad.returncode != 0 and "no_such_rotor.json" in bad.stderr and len(bad.stderr.splitlines()) == 1, bad.stderr

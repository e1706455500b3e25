"""Shared fixtures: the built FMU (target/fmu/RotorDrop.fmu or $ROTORDROP_FMU)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmu_file() -> pathlib.Path:
    p = os.environ.get("ROTORDROP_FMU")
    return pathlib.Path(p) if p else ROOT / "target" / "fmu" / "RotorDrop.fmu"


@pytest.fixture(scope="session")
def fmu() -> str:
    p = fmu_file()
    if not p.exists():
        pytest.fail(f"{p} does not exist: build it with ./scripts/build_fmu.sh")
    return str(p)


@pytest.fixture(scope="session")
def md(fmu):
    import fmpy

    return fmpy.read_model_description(fmu)

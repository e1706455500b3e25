"""Issue 14: RotorDrop3.fmu, the FMI 3.0 co-simulation FMU, as fmpy and fmu-manipulation-toolbox
see it, against RotorDrop.fmu (FMI 2.0) from the same build.

- fmpy's validate_fmu and fmutool's check pass.
- The two model descriptions agree on every variable they share (read by fmpy, not by our
  generator): name, value reference, type (Real = Float64, Integer = Int32), causality,
  variability, initial, start, unit, display unit, range, description, and the outputs'
  dependencies; FMI 3 adds exactly the structural parameter, the three node arrays and time.
- fmpy simulates the paper's drop through both FMUs with the same parameters and steps: every
  output equal bit for bit; the FMI 3 result also holds the deflection line.
"""
import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmutool_check

FMI3_ONLY = {"rotor.nodeCount", "rotor.nodes.z", "rotor.nodes.x", "rotor.nodes.y", "time"}
TYPE_IN_FMI3 = {"Real": "Float64", "Integer": "Int32", "Enumeration": "Enumeration",
                "Boolean": "Boolean", "String": "String"}


@pytest.fixture(scope="module")
def fmu3(fmu) -> str:
    p = Path(fmu).with_name("RotorDrop3.fmu")
    if not p.exists():
        pytest.fail(f"{p} does not exist: ./scripts/build_fmu.sh writes it next to {Path(fmu).name}")
    return str(p)


def test_validate_fmu_reports_no_problems(fmu3):
    assert validate_fmu(fmu3) == []


def test_fmutool_checks_it_against_fmi_3(fmu3):
    print(fmutool_check(fmu3, "3.0"))


def test_the_two_descriptions_agree_on_every_shared_variable(fmu, fmu3):
    a, b = read_model_description(fmu), read_model_description(fmu3)
    assert (a.fmiVersion, b.fmiVersion) == ("2.0", "3.0")
    assert b.coSimulation.modelIdentifier == "RotorDrop3" and b.instantiationToken != a.guid
    va = {v.name: v for v in a.modelVariables}
    vb = {v.name: v for v in b.modelVariables}
    assert set(vb) - set(va) == FMI3_ONLY
    assert set(va) <= set(vb)
    differ = []
    for name, x in va.items():
        y = vb[name]
        pairs = {
            "valueReference": (x.valueReference, y.valueReference),
            "type": (TYPE_IN_FMI3[x.type], y.type),
            "causality": (x.causality, y.causality),
            "variability": (x.variability, y.variability),
            "initial": (x.initial, y.initial),
            "start": (str(x.start), str(y.start)),
            "unit": (x.unit, y.unit),
            "displayUnit": (x.displayUnit, y.displayUnit),
            "min": (x.min, y.min),
            "max": (x.max, y.max),
            "description": (x.description, y.description),
            "declaredType": (x.declaredType.name if x.declaredType else None,
                             y.declaredType.name if y.declaredType else None),
        }
        differ += [f"{name}.{k}: FMI 2 {p[0]!r}, FMI 3 {p[1]!r}" for k, p in pairs.items() if p[0] != p[1]]
    assert not differ, "\n".join(differ)

    def deps(md):
        return {u.variable.name: sorted(d.name for d in (u.dependencies or [])) for u in md.outputs}
    da, db = deps(a), deps(b)
    assert da == {k: v for k, v in db.items() if k not in FMI3_ONLY}
    assert da["dropped"] == ["drop"] and db["rotor.nodes.y"] == []
    # the arrays' dimension is the structural parameter
    for name in ("rotor.nodes.x", "rotor.nodes.y", "rotor.nodes.z"):
        (dim,) = vb[name].dimensions
        assert dim.variable.name == "rotor.nodeCount"
    assert vb["rotor.nodeCount"].causality == "structuralParameter"
    assert vb["time"].causality == "independent"


@pytest.fixture(scope="module")
def both_drops(fmu, fmu3):
    """The paper's drop (0.1 s, 100 us output) through each FMU, all outputs."""
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    a = simulate_fmu(fmu, output=outputs)
    b = simulate_fmu(fmu3, output=outputs + ["rotor.nodes.x", "rotor.nodes.y"])
    return outputs, a, b


def test_the_paper_drop_is_identical_through_fmi_2_and_fmi_3(both_drops):
    outputs, a, b = both_drops
    assert len(a) == len(b) == 1001
    assert np.array_equal(a["time"], b["time"])
    differ = [n for n in outputs if not np.array_equal(a[n], b[n])]
    assert not differ, differ
    # it is the drop (so that equality is not equality of nothing): contact at RB2
    assert a["dropped"][-1] and a["rb2.contact.force"].max() > 1e3
    print("RB2 peak contact force", a["rb2.contact.force"].max(), "N; identical over", len(outputs), "outputs")


def test_the_deflection_line_is_recorded_and_meets_the_bearing_outputs(both_drops, fmu3):
    _, _, b = both_drops
    y = b["rotor.nodes.y"]
    assert y.shape == (1001, 15)
    z = simulate_fmu(fmu3, stop_time=1e-4, output=["rotor.nodes.z"])  # a calculated parameter
    import json
    import zipfile
    stations = json.loads(zipfile.ZipFile(fmu3).read("resources/rotor_default.json"))["stations"]
    nodes = np.asarray(z["rotor.nodes.z"][0])
    k = int(np.argmin(np.abs(nodes - stations["rb2"])))
    assert math.isclose(nodes[k], stations["rb2"], abs_tol=1e-9)
    assert np.array_equal(y[:, k], b["rb2.rotor.y"])
    assert np.array_equal(b["rotor.nodes.x"][:, k], b["rb2.rotor.x"])

#!/usr/bin/env python3
"""Hostile-input fuzzers for the raw FMI 2.0 C API of RotorDrop.fmu (the default) and
AmbController.fmu (issue 12, item 7), and for the FMI 3.0 C API of RotorDrop3.fmu.

The FMU is unzipped into a temporary folder and its ``binaries/linux64/<modelIdentifier>.so``
(FMI 3: ``binaries/x86_64-linux/``) is driven through ctypes, not through fmpy's wrappers (which
hide raw statuses). The work runs in child processes (this script re-executed with a hidden
``--child`` option, ``--jobs`` at a time) under an address-space limit, so that a crash of the
library (a signal, e.g. SIGABRT from a failed allocation), a hang or a memory bomb is caught and
reported with what reproduces it. After a crash or a hang the rest of that child's work continues
in a new child ("K.1", "K.2", ...).

Modes (``--mode``):

``calls`` (default)
    A seeded random FMI call-sequence fuzzer: ``--calls`` calls in all (a little more: some
    actions are two or three calls), in children of ``--calls-per-instance`` calls. A child
    instantiates (up to three instances at a time, freeing and instantiating again) and draws
    calls from all 34 fmi2 functions, mostly along the FMI state machine but also in the wrong
    state, with valid and hostile arguments: unknown value references and wrong types,
    NaN/inf/huge/denormal reals, huge and negative integers, NULL arrays with n > 0, NULL and
    foreign instance and state pointers, strings with odd bytes, communication steps of 0, < 0,
    1e-12, 1e10, 1e300 (with and without a stop time), communication points that do not match,
    parameters such as RotorDrop's ``solver.step`` = 1e-12, ``rotor.file`` = /dev/zero,
    ../../../etc/passwd, a missing file or a directory, or AmbController's ``samplePeriod`` =
    5e-324 or 1e300, ``currentLimit`` just above ``actuator.biasCurrent``,
    ``lowpass.frequency`` at or above the Nyquist frequency 1/(2 samplePeriod),
    ``powerFail.time`` = ±1e300, ``derivative.order`` = 0, 3 or 2**31 - 1 (each model's own,
    read from its model description), FMU state get/set/free/serialize/deserialize round trips,
    mutated and garbage states, reset, terminate, free. A type with no variables (AmbController
    has no String) is still called, with unknown and other types' value references, n = 0 and
    NULL arrays. Steps of valid size are at most 1e-2 s (mostly 1e-5 to 1e-3 s), so that a
    correct FMU is fast.
``mutate-state``
    ``--cases`` serialized FMU states (RotorDrop: RK4, adaptive or modal RK4, before or after
    the drop; AmbController: the low-pass off or on, derivative.order 1 or 2, before or after
    its power failure by ``powerFail.time`` or by the input ``powerFail``), each mutated (bit
    flips, byte overwrites, f64 fields set to 1e300/NaN/-0/huge, length fields changed,
    truncation, extension), then fmi2DeSerializeFMUstate, fmi2SetFMUstate (into the same or a
    fresh instance) and a few fmi2DoStep(t, 1e-3). Any status is fine; a crash, a hang
    or a violated invariant is not.
``mutate-rotor``
    ``--cases`` rotor files from the FMU's resources folder, mutated JSON-aware (numbers to 0,
    negative, 1e-300, 1e300, NaN; keys deleted or added; sections duplicated; huge arrays; wrong
    types; deep nesting) or byte-wise, set as ``rotor.file`` (absolute path), then initialization
    (the calculated parameters read in initialization mode) and a few steps. Only for an FMU
    with a ``rotor.file`` parameter and rotor files (RotorDrop): on another, a usage error.

A mutation case is seeded by its number and runs ``--cases-per-child`` to a child.

Invariants checked for every call: the status is one of 0..5; the call returns within
``--timeout`` seconds; an fmi2GetReal or fmi2GetRealStatus that returns fmi2OK gives only finite
numbers, an fmi2GetBoolean only 0 or 1, an fmi2GetString no NULL, an fmi2GetInteger of an
enumeration one of its items; no call writes past the n elements (or bytes) it was given; every
non-OK status of a call on a live instance comes with at least one log message (unless the
fuzzer itself may have switched that status category off with fmi2SetDebugLogging), and so
does a failed fmi2Instantiate that was given a logger; every log message has a declared
category, a status of 0..5, the format "%s" and the componentEnvironment that was given; a
state serialized a moment ago deserializes with fmi2OK, and a too small buffer is refused;
fmi2GetVersion is "2.0" and fmi2GetTypesPlatform "default".

FMI 3.0 (an FMU whose modelDescription.xml has ``fmiVersion="3.0"``): the same modes through the
fmi3 functions, with the same children, limits, replay, report and invariants (the FMI 2 names
above stand for their fmi3 counterparts: fmi3GetFloat64 for fmi2GetReal, one
fmi3EnterInitializationMode with the experiment for fmi2SetupExperiment and
fmi2EnterInitializationMode, the independent variable ``time`` for fmi2GetRealStatus). Mode calls
draws from all 75 fmi3 functions; besides FMI 2's hostile arguments: fmi3InstantiateCoSimulation
with eventModeUsed = true, resource paths that are no folder, lack the '/' or are URIs, required
intermediate variables; Configuration Mode (fmi3EnterConfigurationMode/Exit) and the structural
parameter rotor.nodeCount set to wrong, huge or zero values there and when instantiated, with the
arrays rotor.nodes.x/y/z (Float64 of rotor.nodeCount elements) read; nValues too small, too large
or zero for the get/set calls; the Int64 (enumerations) and UInt64 families with 64-bit extremes;
freed (stale) instance and state pointers; fmi3DoStep with a NULL out argument; the dependencies.
The families without variables (Float32, Int8, UInt8, Int16, UInt16, UInt32, Binary, Clock) and the
functions the FMU does not offer (Model Exchange, Scheduled Execution, event mode, clocks,
derivatives) are called from their signatures with every array guarded. Booleans are C bools: only
0 and 1 are sent (another byte is no bool), the bytes that come back are checked. Most picks of any
function (P_ANY3) go round all 75, child K starting further than child K - 1, so that a run of 10
children calls each of them.

Invariants checked for FMI 3 as well: a status of 0..4 (fmi3Status has no Pending), in the calls
and in the log callback logMessage(instanceEnvironment, status, category, message), whose
environment, category and message are checked as FMI 2's; a get that returns fmi3OK was given the
nValues that its variables have (arrays: rotor.nodeCount each, as set), a set that returns fmi3OK
one value per value reference; the guard of an output array covers what the variables have, so that
a write past nValues is seen and does not reach the heap; an unsupported function answers fmi3Error
(an instantiation: NULL) with a log line; a family without variables answers fmi3OK for no value
reference (unless the state machine refuses the call) and fmi3Error for any; fmi3DoStep sets its
four out arguments on every return on a live instance that got past the state machine (which leaves
them undefined: the standard's fmi3Error), as Booleans 0 or 1, eventHandlingNeeded and earlyReturn
false, lastSuccessfulTime finite; fmi3GetVariableDependencies returns the count
fmi3GetNumberOfVariableDependencies gave, known independents and valid kinds; fmi3GetVersion is
"3.0".

Usage::

    .venv/bin/python scripts/fuzz_fmu.py                          # 3000 calls, seed 1
    .venv/bin/python scripts/fuzz_fmu.py --calls 100000 --seed 7  # the release soak
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-state --cases 2000
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-rotor --cases 1000 --json
    .venv/bin/python scripts/fuzz_fmu.py --fmu target/fmu/AmbController.fmu --calls 100000
    .venv/bin/python scripts/fuzz_fmu.py --fmu target/fmu/RotorDrop3.fmu --calls 100000
    .venv/bin/python scripts/fuzz_fmu.py --seed 1 --replay 4      # child 4 again, its call log
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-state --replay 240   # case 240 alone

The report gives the calls made, the status counts per function, in the mutate modes the cases
per kind of input (``case_kinds``), the slowest call of each function, the calls slower than
``--slow`` (listed, not a failure) and every finding (crash, hang, invariant violation) with
its child, the last calls before it, the child's stderr (e.g. Rust's "memory allocation of ...
bytes failed") and the command that replays it: ``--replay K`` runs child K (or continuation
K.P) of the same seed alone in mode calls, case K in the mutate modes; a call sequence depends
only on the seed and the FMU's answers. The inputs of failed mutation cases (state bytes, rotor
files) are kept in ``--artifacts`` (default: a new folder under /tmp). ``--json`` prints the
report as JSON. The exit status is 0 when nothing was found, 1 on any crash, hang or violation,
2 on a usage error such as a missing FMU or mode mutate-rotor on an FMU without rotor files.

Cost, measured on 2 cores with an FMU that has no findings (commit 354aff8): the default run (3000
calls) takes about 1.5 s; the release soak ``--calls 100000`` about 45 s; ``--mode mutate-state
--cases 1000`` about 30 s and ``--mode mutate-rotor --cases 1000`` about 20 s. For a release, run
all three (about 2 minutes). On AmbController.fmu (commit c408901), ``--calls 100000`` takes about
65 s and ``--mode mutate-state --cases 1000`` about 4 s. On RotorDrop3.fmu (commit 51c26ab),
``--calls 100000`` takes about 47 s, ``--mode mutate-state --cases 1000`` about 5 s and ``--mode
mutate-rotor --cases 1000`` about 11 s. Each hang adds ``--timeout`` (default 10 s: one call may
take that long before its child is killed and the call reported as hung); a slow call that returns
adds its own time. ``--memory-limit`` (default 4096 MiB) is the children's RLIMIT_AS, so that an
allocation bomb fails fast instead of swapping.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import ctypes
import itertools
import json
import math
import os
import random
import re
import resource
import selectors
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from collections import Counter
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    c_bool,
    c_char_p,
    c_double,
    c_float,
    c_int,
    c_int8,
    c_int16,
    c_int64,
    c_size_t,
    c_ubyte,
    c_uint,
    c_uint16,
    c_uint64,
    c_void_p,
)
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "target" / "fmu" / "RotorDrop.fmu"
MODES = ("calls", "mutate-state", "mutate-rotor")

# --------------------------------------------------------------------------------------------
# FMI 2.0 constants and the C API through ctypes
# --------------------------------------------------------------------------------------------

STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
# The log category that reports each non-OK status (README: on by default).
STATUS_CATEGORY = {
    WARNING: "logStatusWarning",
    DISCARD: "logStatusDiscard",
    ERROR: "logStatusError",
    FATAL: "logStatusFatal",
}
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)
CO_SIMULATION = 1

LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
ALLOCATE = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE = CFUNCTYPE(None, c_void_p)
STEP_FINISHED = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ALLOCATE),
        ("freeMemory", FREE),
        ("stepFinished", STEP_FINISHED),
        ("componentEnvironment", c_void_p),
    ]


P = c_void_p
VRS = POINTER(c_uint)
SIZE = c_size_t
STATUS = c_int
# name: (restype, argtypes) — fmi2Functions.h, all 25 common and 9 co-simulation functions.
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (STATUS, [P, c_int, SIZE, POINTER(c_char_p)]),
    "fmi2Instantiate": (
        P,
        [c_char_p, c_int, c_char_p, c_char_p, POINTER(CallbackFunctions), c_int, c_int],
    ),
    "fmi2FreeInstance": (None, [P]),
    "fmi2SetupExperiment": (STATUS, [P, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (STATUS, [P]),
    "fmi2ExitInitializationMode": (STATUS, [P]),
    "fmi2Terminate": (STATUS, [P]),
    "fmi2Reset": (STATUS, [P]),
    "fmi2GetReal": (STATUS, [P, VRS, SIZE, POINTER(c_double)]),
    "fmi2GetInteger": (STATUS, [P, VRS, SIZE, POINTER(c_int)]),
    "fmi2GetBoolean": (STATUS, [P, VRS, SIZE, POINTER(c_int)]),
    "fmi2GetString": (STATUS, [P, VRS, SIZE, POINTER(c_char_p)]),
    "fmi2SetReal": (STATUS, [P, VRS, SIZE, POINTER(c_double)]),
    "fmi2SetInteger": (STATUS, [P, VRS, SIZE, POINTER(c_int)]),
    "fmi2SetBoolean": (STATUS, [P, VRS, SIZE, POINTER(c_int)]),
    "fmi2SetString": (STATUS, [P, VRS, SIZE, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (STATUS, [P, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (STATUS, [P, P]),
    "fmi2FreeFMUstate": (STATUS, [P, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (STATUS, [P, P, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (STATUS, [P, P, P, SIZE]),
    "fmi2DeSerializeFMUstate": (STATUS, [P, P, SIZE, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (
        STATUS,
        [P, VRS, SIZE, VRS, SIZE, POINTER(c_double), POINTER(c_double)],
    ),
    "fmi2SetRealInputDerivatives": (STATUS, [P, VRS, SIZE, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (STATUS, [P, VRS, SIZE, POINTER(c_int), POINTER(c_double)]),
    "fmi2DoStep": (STATUS, [P, c_double, c_double, c_int]),
    "fmi2CancelStep": (STATUS, [P]),
    "fmi2GetStatus": (STATUS, [P, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (STATUS, [P, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (STATUS, [P, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (STATUS, [P, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (STATUS, [P, c_int, POINTER(c_char_p)]),
}
FUNCTIONS = tuple(SIGNATURES)
assert len(FUNCTIONS) == 34

# --------------------------------------------------------------------------------------------
# FMI 3.0: the 75 functions of fmi3Functions.h through ctypes
# --------------------------------------------------------------------------------------------

# fmi3Boolean is a C bool; outputs are read as raw bytes (c_ubyte) so that a byte other than 0
# or 1 is seen, and inputs are only ever 0 or 1 (any other byte is no C bool: undefined
# behaviour on both sides, not a hostile value).
BOOL = c_ubyte
LOGGER3 = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
# The element type of each fmi3Get/Set<type> family; the first six have variables in RotorDrop3.
CTYPES3 = {
    "Float64": c_double, "Int32": c_int, "Int64": c_int64, "UInt64": c_uint64, "Boolean": BOOL,
    "String": c_char_p, "Float32": c_float, "Int8": c_int8, "UInt8": c_ubyte, "Int16": c_int16,
    "UInt16": c_uint16, "UInt32": c_uint,
}  # fmt: skip


def values3(t) -> tuple:
    """The signature of fmi3Get<type> and fmi3Set<type>."""
    return STATUS, [P, VRS, SIZE, POINTER(t), SIZE]


F64S = POINTER(c_double)
U64S = POINTER(c_uint64)
BOOLS = POINTER(BOOL)
INSTANCE_ONLY3 = (
    "ExitInitializationMode", "EnterEventMode", "Terminate", "Reset", "EnterConfigurationMode",
    "ExitConfigurationMode", "EvaluateDiscreteStates", "EnterContinuousTimeMode", "EnterStepMode",
)  # fmt: skip
# The FMU state functions have FMI 2's signatures under other names (role: FMI 2's name).
STATE_NAMES3 = {
    "GetFMUstate": "GetFMUState", "SetFMUstate": "SetFMUState", "FreeFMUstate": "FreeFMUState",
    "SerializedFMUstateSize": "SerializedFMUStateSize", "SerializeFMUstate": "SerializeFMUState",
    "DeSerializeFMUstate": "DeserializeFMUState",
}  # fmt: skip
SIGNATURES3 = {
    "fmi3GetVersion": (c_char_p, []),
    "fmi3SetDebugLogging": (STATUS, [P, c_bool, SIZE, POINTER(c_char_p)]),
    "fmi3InstantiateModelExchange": (
        P, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, P, LOGGER3],
    ),
    "fmi3InstantiateCoSimulation": (
        P, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, VRS, SIZE, P, LOGGER3, P],
    ),
    "fmi3InstantiateScheduledExecution": (
        P, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, P, LOGGER3, P, P, P],
    ),
    "fmi3FreeInstance": (None, [P]),
    "fmi3EnterInitializationMode": (STATUS, [P, c_bool, c_double, c_double, c_bool, c_double]),
    **{f"fmi3{name}": (STATUS, [P]) for name in INSTANCE_ONLY3},
    **{f"fmi3{d}{t}": values3(c) for t, c in CTYPES3.items() for d in ("Get", "Set")},
    "fmi3GetBinary": (STATUS, [P, VRS, SIZE, POINTER(c_size_t), POINTER(c_void_p), SIZE]),
    "fmi3SetBinary": (STATUS, [P, VRS, SIZE, POINTER(c_size_t), POINTER(c_void_p), SIZE]),
    "fmi3GetClock": (STATUS, [P, VRS, SIZE, BOOLS]),
    "fmi3SetClock": (STATUS, [P, VRS, SIZE, BOOLS]),
    "fmi3GetNumberOfVariableDependencies": (STATUS, [P, c_uint, POINTER(c_size_t)]),
    "fmi3GetVariableDependencies": (
        STATUS, [P, c_uint, POINTER(c_size_t), VRS, POINTER(c_size_t), POINTER(c_int), SIZE],
    ),
    **{f"fmi3{new}": SIGNATURES[f"fmi2{old}"] for old, new in STATE_NAMES3.items()},
    **{
        f"fmi3Get{kind}Derivative": (STATUS, [P, VRS, SIZE, VRS, SIZE, F64S, SIZE, F64S, SIZE])
        for kind in ("Directional", "Adjoint")
    },
    "fmi3GetIntervalDecimal": (STATUS, [P, VRS, SIZE, F64S, POINTER(c_int)]),
    "fmi3GetIntervalFraction": (STATUS, [P, VRS, SIZE, U64S, U64S, POINTER(c_int)]),
    "fmi3GetShiftDecimal": (STATUS, [P, VRS, SIZE, F64S]),
    "fmi3GetShiftFraction": (STATUS, [P, VRS, SIZE, U64S, U64S]),
    "fmi3SetIntervalDecimal": (STATUS, [P, VRS, SIZE, F64S]),
    "fmi3SetIntervalFraction": (STATUS, [P, VRS, SIZE, U64S, U64S]),
    "fmi3SetShiftDecimal": (STATUS, [P, VRS, SIZE, F64S]),
    "fmi3SetShiftFraction": (STATUS, [P, VRS, SIZE, U64S, U64S]),
    "fmi3UpdateDiscreteStates": (STATUS, [P, BOOLS, BOOLS, BOOLS, BOOLS, BOOLS, F64S]),
    "fmi3CompletedIntegratorStep": (STATUS, [P, c_bool, BOOLS, BOOLS]),
    "fmi3SetTime": (STATUS, [P, c_double]),
    "fmi3SetContinuousStates": (STATUS, [P, F64S, SIZE]),
    **{
        f"fmi3{name}": (STATUS, [P, F64S, SIZE])
        for name in (
            "GetContinuousStateDerivatives", "GetEventIndicators", "GetContinuousStates",
            "GetNominalsOfContinuousStates",
        )
    },  # fmt: skip
    "fmi3GetNumberOfEventIndicators": (STATUS, [P, POINTER(c_size_t)]),
    "fmi3GetNumberOfContinuousStates": (STATUS, [P, POINTER(c_size_t)]),
    "fmi3GetOutputDerivatives": (STATUS, [P, VRS, SIZE, POINTER(c_int), F64S, SIZE]),
    "fmi3DoStep": (STATUS, [P, c_double, c_double, c_bool, BOOLS, BOOLS, BOOLS, F64S]),
    "fmi3ActivateModelPartition": (STATUS, [P, c_uint, c_double]),
}
FUNCTIONS3 = tuple(SIGNATURES3)
assert len(FUNCTIONS3) == 75
# The families of fmi3Get/Set that RotorDrop3 has no variables of: nValueReferences = 0 is
# fmi3OK, any value reference fmi3Error.
ABSENT3 = ("Float32", "Int8", "UInt8", "Int16", "UInt16", "UInt32", "Binary", "Clock")
# What the FMU does not offer (Model Exchange, Scheduled Execution, event mode, clocks,
# derivatives): fmi3Error (instantiation: NULL) with a log line, whatever the arguments.
UNSUPPORTED3 = tuple(
    f
    for f in FUNCTIONS3
    if re.search(
        r"ModelExchange|ScheduledExecution|EventMode|StepMode|DiscreteStates|Derivative|"
        r"Interval|Shift|ContinuousTime|IntegratorStep|SetTime|ContinuousStates|"
        r"EventIndicators|ActivateModelPartition",
        f,
    )
)
assert len(UNSUPPORTED3) == 28


@dataclass
class Variable:
    name: str
    vr: int
    kind: str  # FMI 2: Real, Integer, Enumeration, Boolean, String; FMI 3: Float64, Int32, ...
    causality: str
    unit: str = ""
    start: object = None
    min: float | None = None
    max: float | None = None
    items: tuple[int, ...] = ()
    # The fmiXGet/Set family that reads it (FMI 2 reads an Enumeration as Integer, FMI 3 as Int64).
    access: str = ""
    dimension: int | None = None  # FMI 3 arrays: the value reference of their structural parameter

    @property
    def settable(self) -> bool:
        return self.causality in ("parameter", "input", "structuralParameter")


class Model:
    """What the fuzzers need from an unpacked FMU: the model description and the library."""

    def __init__(self, fmu_dir: Path):
        root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
        self.fmi3 = root.get("fmiVersion", "").startswith("3")
        self.version = "3.0" if self.fmi3 else "2.0"
        self.signatures = SIGNATURES3 if self.fmi3 else SIGNATURES
        self.guid = root.get("instantiationToken" if self.fmi3 else "guid").encode()
        cs = root.find("CoSimulation")
        platform = "x86_64-linux" if self.fmi3 else "linux64"
        self.library_path = fmu_dir / "binaries" / platform / f"{cs.get('modelIdentifier')}.so"
        self.resources = fmu_dir / "resources"
        self.categories = {c.get("name") for c in root.iter("Category")}
        enum_types = "EnumerationType" if self.fmi3 else "SimpleType"
        items = {
            t.get("name"): tuple(int(i.get("value")) for i in t.iter("Item"))
            for t in root.iter(enum_types)
        }
        self.variables: list[Variable] = []
        for sv in root.find("ModelVariables"):
            e = sv if self.fmi3 else sv[0]  # FMI 3: the type is the element itself
            v = Variable(sv.get("name"), int(sv.get("valueReference")), e.tag, sv.get("causality"))
            v.unit = e.get("unit", "")
            v.access = {"Enumeration": "Int64" if self.fmi3 else "Integer"}.get(e.tag, e.tag)
            conv = float if e.tag in ("Real", "Float64") else int
            start = e.get("start")
            if e.tag == "String" and e.find("Start") is not None:
                start = e.find("Start").get("value")  # FMI 3: <Start value=...>
            if start is not None:
                if e.tag == "Boolean":
                    v.start = int(start == "true")
                elif e.tag == "String":
                    v.start = start
                else:
                    v.start = conv(start)
            v.min = conv(e.get("min")) if e.get("min") is not None else None
            v.max = conv(e.get("max")) if e.get("max") is not None else None
            v.items = items.get(e.get("declaredType"), ())
            dim = e.find("Dimension")
            v.dimension = int(dim.get("valueReference")) if dim is not None else None
            self.variables.append(v)
        self.by_name = {v.name: v for v in self.variables}
        self.by_vr = {v.vr: v for v in self.variables}
        families = tuple(CTYPES3) if self.fmi3 else ("Real", "Integer", "Boolean", "String")
        self.by_access = {a: [v for v in self.variables if v.access == a] for a in families}
        used = {v.vr for v in self.variables}
        self.unknown_vrs = [max(used) + 1, 999, 65535, 2**31, 2**32 - 1]
        self.rotor_files = sorted(p.name for p in self.resources.glob("*.json"))
        experiment = root.find("DefaultExperiment")
        step = experiment.get("stepSize") if experiment is not None else None
        self.step_size = float(step) if step else 1e-3
        # FMI 3: the structural parameters at their start values ({value reference: value}).
        self.dims = {v.vr: v.start for v in self.variables if v.causality == "structuralParameter"}

    def has(self, *names: str) -> bool:
        """Whether the model has all these variables (most hostile values are per model)."""
        return all(n in self.by_name for n in names)

    def vr(self, name: str) -> int:
        return self.by_name[name].vr

    def load(self) -> ctypes.CDLL:
        lib = ctypes.CDLL(str(self.library_path))
        for name, (restype, argtypes) in self.signatures.items():
            f = getattr(lib, name)
            f.restype, f.argtypes = restype, argtypes
        return lib


def unpack_fmu(fmu: Path, dest: Path) -> Model:
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    return Model(dest)


# --------------------------------------------------------------------------------------------
# Hostile values
# --------------------------------------------------------------------------------------------

NAN, INF = math.nan, math.inf
# fmt: off
HOSTILE_REALS = (
    NAN, INF, -INF, 1e300, -1e300, 1.7976931348623157e308, -1.7976931348623157e308,
    5e-324, -5e-324, 1e-310, -0.0, 0.0, -1.0, 1e-12, 1e12, 1e-300,
)
# fmt: on
HOSTILE_INTEGERS = (-1, 0, 1, 3, 57, 1000, 65536, 2**31 - 1, -(2**31))
HOSTILE_BOOLEANS = (2, -1, 255, 2**31 - 1, -(2**31))
# Variables that decide the cost or the validity of a run get hostile values more often: those
# of RotorDrop, then those of AmbController (a model gets those it has: `hot_values`).
# fmt: off
HOT = {
    "solver.step": (1e-12, 1e-300, 5e-324, 0.0, -1.5e-5, 1.0, 1e300, NAN),
    "solver.tolerance": (0.0, 1e-300, 1e-15, 1.0, 2.0, NAN),
    "drop.time": (1e300, -1.0, 5e-324, 5e-4, NAN),
    "speed.initial": (0.0, 1e300, 1e7, -1.0),
    "contact.stiffness": (0.0, 1e300, 1e20),
    "modes.flexible": (0, 1, 3, -2, 56, 58, 1000, 2**31 - 1),
    "solver.method": (0, 4, -1, 2**31 - 1),
    "solver.maxStepsPerCall": (0, -1, 1, 10, 10**7 + 1, 2**31 - 1),
    "samplePeriod": (
        1e-7, math.nextafter(1e-7, 0.0), 5e-324, 0.0, -1e-4, 1.0, math.nextafter(1.0, INF), 1e300,
        NAN,
    ),
    "powerFail.time": (
        0.0, -0.0, 5e-324, 1e-3, 1e300, -1e300, 1.7976931348623157e308, -1.7976931348623157e308,
        INF, -INF, NAN,
    ),
    "powerFail.decayTime": (0.0, 5e-324, 1e-300, 1e3, math.nextafter(1e3, INF), 1e300, -1.0, NAN),
    "derivativeFilter": (0.0, 5e-324, 1.0, 1e300, -1e-4, NAN),
    "actuator.ki": (0.0, 5e-324, 1e7, -200.0),
    "kd": (1e5, 1e300),
    "derivative.order": (0, 3, -1, 1000, 2**31 - 1, -(2**31)),
    "rotor.nodeCount": (0, 1, 2, 14, 16, 255, 256, 257, 2**32 + 15, 2**63, 2**64 - 1),
}
HOT_REAL = (
    "solver.step", "solver.tolerance", "drop.time", "speed.initial", "contact.stiffness",
    "samplePeriod", "currentLimit", "actuator.biasCurrent", "lowpass.frequency",
    "powerFail.time", "powerFail.decayTime", "derivativeFilter", "actuator.ki", "kd",
)
HOT_INTEGER = ("modes.flexible", "solver.method", "solver.maxStepsPerCall", "derivative.order")
# fmt: on
HOT_NAMES = HOT_REAL + HOT_INTEGER + ("rotor.nodeCount",)
# Hostile integers per get/set family: FMI 3's 64-bit ones get 64-bit extremes.
HOSTILE_INTS = {
    "Integer": HOSTILE_INTEGERS,
    "Int32": HOSTILE_INTEGERS,
    "Int64": HOSTILE_INTEGERS + (2**31, 2**32 + 1, 2**63 - 1, -(2**63)),
    "UInt64": (0, 1, 3, 1000, 2**31, 2**32, 2**63, 2**64 - 1),
}


def hot_values(model: Model) -> dict[str, tuple]:
    """HOT for the variables this model has, and the hostile values that follow from its own
    defaults: a current limit just above the bias current (and a bias current just below the
    limit), low-pass corners at, just below and at twice the Nyquist frequency 1/(2 samplePeriod)
    of the default sample period and of the smallest and largest."""
    hot = {name: values for name, values in HOT.items() if name in model.by_name}
    start = {v.name: v.start for v in model.variables}
    if model.has("currentLimit", "actuator.biasCurrent"):
        bias, limit = start["actuator.biasCurrent"], start["currentLimit"]
        hot["currentLimit"] = (math.nextafter(bias, INF), 2 * bias, 1e4, 0.0, -1.0, 5e-324, NAN)
        hot["actuator.biasCurrent"] = (math.nextafter(limit, 0.0), 0.0, 1e-300, 1e4, NAN)
    if model.has("lowpass.frequency", "samplePeriod"):
        ts = model.by_name["samplePeriod"]
        nyquist = [0.5 / x for x in (ts.start, ts.min, ts.max) if x]
        hot["lowpass.frequency"] = tuple(
            f for fn in nyquist for f in (fn, math.nextafter(fn, 0.0), 2 * fn)
        ) + (1e6, -1.0, NAN)
    return hot
STEPS_HOSTILE = (0.0, -0.0, -1e-3, 1e-12, 5e-324, 1e300, 1e30, 1e10, INF, -INF, NAN)
ODD_BYTES = b"\xff\xfe\x01\x7f\x80%s%n\\'\""
ODD_NAMES = (None, b"", ODD_BYTES, b"n" * 10000)  # instance names


def odd_paths(model: Model, work: Path) -> list[bytes]:
    """rotor.file values that are no rotor file."""
    return [
        b"/dev/zero",
        b"/dev/null",
        b"../../../etc/passwd",
        b"/nonexistent/rotor.json",
        b"missing.json",
        str(work).encode(),  # a directory
        str(model.resources).encode(),
        b".",
        b"",
        b"rotor_default.json\xff",
        b"rotor" + ODD_BYTES + b".json",
        b"x" * 5000,
        b"file:///etc/passwd",
    ]


@dataclass(frozen=True)
class Shown:
    """A C argument together with how the call log shows it."""

    value: object
    text: str


def fmt(x) -> str:
    """An argument as it appears in a call log."""
    if isinstance(x, Shown):
        return x.text
    if x is None:
        return "NULL"
    if isinstance(x, float):
        return repr(x)
    if isinstance(x, bytes):
        return repr(x if len(x) <= 60 else x[:40] + b"...(%d bytes)" % len(x))
    if isinstance(x, ctypes.Array):
        return fmt(list(x))
    if isinstance(x, (list, tuple)):
        inner = ", ".join(fmt(e) for e in x[:8])
        return f"[{inner}{', ...' if len(x) > 8 else ''}]"
    return str(x)


GUARD = 4  # extra elements after every output array, checked for writes past n
SENTINELS = {
    c_double: -7.77e-77,
    c_int: -123456789,
    c_char_p: b"<sentinel>",
    ctypes.c_ubyte: 0xA5,
    c_size_t: 0x5A5A,  # also c_uint64 (the same ctypes type)
    c_int64: -0x5A5A5A5A5A,
    c_float: c_float(-7.77e-7).value,  # as a float32 reads back
    c_int8: -91,
    c_int16: -23131,
    c_uint16: 0xA55A,
    c_uint: 0xA55AA55A,
    c_void_p: 0x5A5A5A5A,
}


def array(ctype, values):
    return (ctype * len(values))(*values)


def out_array(ctype, n: int, text: str, guard: int = GUARD) -> Shown:
    """An output array of n elements and `guard` more, all set to the sentinel of `ctype`."""
    return Shown(array(ctype, [SENTINELS[ctype]] * (n + guard)), f"{text}[{n}]")


# --------------------------------------------------------------------------------------------
# Child side: one fuzz case in its own process
# --------------------------------------------------------------------------------------------

ENV_TOKEN = 0x5EED  # componentEnvironment: the logger must get it back unchanged
CTYPES = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_char_p}


class Instance:
    """The fuzzer's belief about one live instance."""

    def __init__(self, ptr: int, label: str, logger: bool, dims: dict | None = None):
        self.ptr = ptr
        self.label = label
        self.logger = logger  # was given a logger callback
        self.mode = "instantiated"  # instantiated config init step failed terminated fatal ?
        self.t = 0.0
        self.start = 0.0
        self.stop: float | None = None
        # Statuses whose log category is known to be on; the fuzzer's own fmi2SetDebugLogging
        # calls that may switch one off remove it.
        self.trusted = set(STATUS_CATEGORY) if logger else set()
        # FMI 3: the structural parameters as set ({value reference: value}; None: not known,
        # e.g. after a deserialized state was set).
        self.start_dims = dict(dims or {})
        self.dims: dict | None = dict(self.start_dims)

    @property
    def c(self) -> Shown:
        return Shown(self.ptr, self.label)

    def reset(self):
        self.mode, self.t, self.start, self.stop = "instantiated", 0.0, 0.0, None
        self.dims = dict(self.start_dims)


def copy_dims(dims: dict | None) -> dict | None:
    return None if dims is None else dict(dims)


@dataclass
class FmuState:
    """A live FMU state and what the fuzzer knows of it (mode, time and FMI 3 structural
    parameters when taken)."""

    ptr: int
    label: str
    mode: str
    t: float
    dims: dict | None = None

    @property
    def s(self) -> Shown:
        return Shown(self.ptr, self.label)


@dataclass
class Blob:
    """A serialized state and the mode, time and structural parameters of the state it came
    from."""

    data: bytes
    mode: str
    t: float
    dims: dict | None = None


class Child:
    """Runs FMI calls, writes each one to stdout (a JSON line) before and after it, and checks
    the invariants. The parent reads the lines: a call without an answer is the one that hung
    or crashed.

    What differs between the FMI versions (names, signatures, the logger, instantiation,
    nValues, fmi3DoStep's out arguments) is in the mixins `Fmi2` and `Fmi3`; a mode's class is
    combined with one of them (`child_main`)."""

    # Set by the mixin: the C name prefix, the largest valid status, the family of the reals,
    # the element type of each get/set family, the logger's C type.
    prefix = ""
    max_status = 0
    real = ""
    CTYPES: dict = {}
    LOGGER_TYPE = None

    def __init__(self, spec: dict):
        self.spec = spec
        self.rng = random.Random(f"{spec['seed']}:{spec['mode']}:{spec['child']}")
        self.work = Path(spec["work"])
        self.model = Model(Path(spec["fmu_dir"]))
        self.hot = hot_values(self.model)
        self.lib = self.model.load()
        self.messages: list[str] = []
        self.log_problems: list[str] = []
        self.n = 0
        self.violations = 0
        self.called: Counter = Counter()  # calls per function
        self.labels: dict[int, str] = {}  # live handles as the call log shows them
        self.serial = itertools.count(1)
        self.instances: list[Instance] = []
        self.states: list[FmuState] = []
        self.freed: list[Shown] = []  # freed instances and states (stale handles)
        self.blobs: list[Blob] = []
        self.foreign = ctypes.create_string_buffer(1 << 16)  # zeros: no instance, no state
        self.logger = self.LOGGER_TYPE(self._log)
        libc = ctypes.CDLL(None)
        self.calloc = ctypes.cast(libc.calloc, ALLOCATE)
        self.free = ctypes.cast(libc.free, FREE)
        self.emit(ev="ready")

    # ---- what the mixins provide

    @classmethod
    def fn(cls, role: str) -> str:
        """The C name of a function by its role (FMI 2's name without "fmi2")."""
        raise NotImplementedError

    def instantiate(self) -> Instance | None:
        raise NotImplementedError

    def value_args(self, vr_arr, n: int, values, nv: int | None) -> tuple:
        """The arguments of a get/set call after the instance."""
        raise NotImplementedError

    def n_values(self, inst: Instance | None, vrs: list[int] | None, n: int) -> tuple[int, bool]:
        """(values that n value references `vrs` have, whether that is known for sure)."""
        raise NotImplementedError

    def last_successful_time(self, inst: Instance) -> float | None:
        raise NotImplementedError

    def do_step(self, inst: Instance | None, t: float, h: float, no_prior=0, c=None) -> int:
        raise NotImplementedError

    def enter_initialization(self, inst: Instance) -> int:
        """Into initialization mode (start 0, no stop time, no tolerance); the status."""
        raise NotImplementedError

    # ---- protocol and invariants

    def emit(self, **record):
        sys.stdout.write(json.dumps(record) + "\n")
        sys.stdout.flush()

    def violation(self, fn: str, what: str):
        self.violations += 1
        self.emit(ev="violation", i=self.n, fn=fn, what=what)

    def check_log(self, env, status, category, message) -> str | None:
        """Records a log message and checks what both versions' loggers get; returns the
        category."""
        cat = category.decode(errors="replace") if category is not None else None
        text = message.decode(errors="replace") if message is not None else None
        self.messages.append(f"[{cat}] {text}")
        if env != ENV_TOKEN:
            self.log_problems.append(f"logger got componentEnvironment {env}, not {ENV_TOKEN}")
        if not 0 <= status <= self.max_status:
            self.log_problems.append(f"logger got status {status}")
        if cat not in self.model.categories:
            self.log_problems.append(f"logger got undeclared category {cat!r}")
        return text

    @property
    def foreign_ptr(self) -> Shown:
        return Shown(ctypes.addressof(self.foreign), "foreign")

    def call(self, fn: str, *args, inst: Instance | None = None):
        """Calls `fn` with `args` (raw ctypes values or `Shown`). `inst`: the live instance
        the call is on (None: NULL, foreign or no instance), whose non-OK statuses must come
        with a log line. Returns the raw result."""
        self.n += 1
        self.called[fn] += 1
        self.messages, self.log_problems = [], []
        self.emit(ev="call", i=self.n, fn=fn, args=", ".join(fmt(a) for a in args))
        t0 = time.perf_counter()
        result = getattr(self.lib, fn)(*[a.value if isinstance(a, Shown) else a for a in args])
        dt = time.perf_counter() - t0
        restype = self.model.signatures[fn][0]
        valid = restype is STATUS and 0 <= result <= self.max_status
        if restype is STATUS:
            status = STATUS_NAMES[result] if valid else f"invalid {result}"
        else:
            status = {P: "instance" if result else "NULL", c_char_p: "string"}.get(restype, "void")
        # The message that says why (a status category's), for the call log.
        why = [m for m in self.messages if m.startswith("[logStatus")] or self.messages[-1:]
        quiet = status in ("OK", "instance", "string", "void")
        log = why[0][:300] if why and not quiet else None
        self.emit(ev="ret", i=self.n, fn=fn, status=status, dt=round(dt, 6), log=log)
        for p in self.log_problems:
            self.violation(fn, p)
        if restype is STATUS:
            if not valid:
                self.violation(fn, f"returned {result}, not an {self.prefix}Status")
            elif result != OK and inst is not None and result in inst.trusted:
                if not self.messages:
                    self.violation(
                        fn, f"returned {self.prefix}{STATUS_NAMES[result]} without a log line"
                    )
        return result

    def refused_for_state(self) -> bool:
        """Whether the last call was refused by the state machine (not called in its mode)."""
        return any("illegal call sequence" in m for m in self.messages)

    def told(self, inst: Instance | None, st: int) -> bool:
        """Whether the last call on `inst` that returned `st` was live and, for an error, would
        have said why (so that a refusal by the state machine is known)."""
        return inst is not None and (st != ERROR or ERROR in inst.trusted)

    def check_guard(self, fn: str, out: Shown, n: int):
        """An output array of `out_array` must be untouched after its first n elements."""
        if any(x != SENTINELS[out.value._type_] for x in out.value[n:]):
            self.violation(fn, f"wrote past the {n} elements it was given")

    def label(self, ptr: int, prefix: str) -> str:
        """The call log's name of a live handle ("c3": an instance, "s4": a state)."""
        if ptr not in self.labels:
            self.labels[ptr] = f"{prefix}{next(self.serial)}"
        return self.labels[ptr]

    def new_state(self, ptr: int, mode: str, t: float, dims: dict | None = None) -> FmuState:
        label = self.label(ptr, "s")
        state = FmuState(ptr, label, mode, t, dims)
        self.states = [s for s in self.states if s.ptr != ptr] + [state]
        return state

    def forget(self, ptr: int):
        """A freed handle: its label goes (the address may come back), it is kept as stale."""
        self.freed.append(Shown(ptr, f"freed {self.labels.pop(ptr)}"))

    # ---- building blocks shared by the modes

    def instantiated(self, fn: str, ptr, gave_logger: bool, dims=None) -> Instance | None:
        """The instance an instantiation returned (None: NULL, which must have been logged)."""
        if not ptr:
            if gave_logger and not self.messages:
                self.violation(fn, "returned NULL without a log line")
            return None
        inst = Instance(ptr, self.label(ptr, "c"), gave_logger, dims)
        self.instances.append(inst)
        return inst

    def free_instance(self, inst: Instance):
        self.call(self.fn("FreeInstance"), inst.c)
        self.instances.remove(inst)
        self.forget(inst.ptr)

    def set_values(self, inst: Instance, access: str, pairs: list[tuple[int, object]]) -> int:
        vrs, values = [vr for vr, _ in pairs], [x for _, x in pairs]
        vr_arr, val_arr = array(c_uint, vrs), array(self.CTYPES[access], values)
        args = self.value_args(vr_arr, len(pairs), val_arr, None)
        return self.call(self.fn(f"Set{access}"), inst.c, *args, inst=inst)

    def set_named(self, inst: Instance, name: str, value) -> int:
        """Sets one variable by name, through its own get/set family."""
        v = self.model.by_name[name]
        return self.set_values(inst, v.access, [(v.vr, value)])

    def get_values(
        self, access: str, c: Shown | None, inst, vrs, n: int, null_values=False, nv=None
    ):
        """fmiXGet<access> of `vrs` (None: NULL) with n passed (FMI 3: and nValues `nv`, by
        default as many as the variables have); checks the output guard, and on OK the values
        (finite reals, Booleans 0 or 1, no NULL string) and (FMI 3) that a wrong nValues was
        refused. Returns (status, values)."""
        ctype = self.CTYPES[access]
        fn = self.fn(f"Get{access}")
        need, sure = self.n_values(inst, vrs, n)
        nv = need if nv is None else nv
        # The guard covers what the variables have, so that an FMU that writes them all into a
        # too small array is caught here and does not overwrite the heap.
        out = None if null_values else out_array(ctype, nv, access, GUARD + max(need - nv, 0))
        vr_arr = None if vrs is None else array(c_uint, vrs)
        status = self.call(fn, c, *self.value_args(vr_arr, n, out, nv), inst=inst)
        if out is None:
            return status, []
        self.check_guard(fn, out, nv)
        values = list(out.value[:nv])
        if status == OK:
            ok = f"returned {self.prefix}OK"
            if access == self.real and not all(map(math.isfinite, values)):
                bad = [(vr, x) for vr, x in zip(vrs or [], values) if not math.isfinite(x)]
                self.violation(fn, f"{ok} with non-finite values {bad[:4]}")
            if access == "Boolean" and any(x not in (0, 1) for x in values):
                self.violation(fn, f"{ok} with Booleans {values[:8]}")
            if access == "String" and None in values:
                self.violation(fn, f"{ok} with a NULL string")
            if sure and nv != need:
                self.violation(fn, f"{ok} for nValues = {nv}, but the variables have {need}")
        return status, values

    def sync_time(self, inst: Instance):
        """Asks the FMU for its time after a call that may have moved it."""
        if inst.mode in ("step", "failed", "terminated", "?"):
            t = self.last_successful_time(inst)
            if t is not None:
                inst.t = t

    def get_state(self, inst: Instance, reuse: FmuState | None = None) -> FmuState | None:
        """fmiXGetFMUstate into a new slot, or into `reuse` (which the FMU may overwrite)."""
        slot = c_void_p(reuse.ptr if reuse else None)
        text = f"&{reuse.label}" if reuse else "&(NULL)"
        fn = self.fn("GetFMUstate")
        status = self.call(fn, inst.c, Shown(ctypes.byref(slot), text), inst=inst)
        if reuse is not None and slot.value != reuse.ptr:
            self.states.remove(reuse)  # replaced: the old pointer is no longer known to live
        if status != OK or not slot.value:
            return None
        return self.new_state(slot.value, inst.mode, inst.t, copy_dims(inst.dims))

    def serialize(self, inst: Instance, state: FmuState, short=0) -> bytes | None:
        """fmiXSerializedFMUstateSize, then fmiXSerializeFMUstate into a buffer `short` bytes
        smaller than that size (which must be refused)."""
        size = out_array(c_size_t, 1, "&size")
        fn_size, fn = self.fn("SerializedFMUstateSize"), self.fn("SerializeFMUstate")
        st = self.call(fn_size, inst.c, state.s, size, inst=inst)
        self.check_guard(fn_size, size, 1)
        if st != OK:
            return None
        need = size.value[0]
        if not 0 < need < 1 << 30:
            self.violation(fn_size, f"returned {self.prefix}OK with size {need}")
            return None
        n = need - short
        buf = out_array(ctypes.c_ubyte, n, "byte")
        st = self.call(fn, inst.c, state.s, buf, n, inst=inst)
        self.check_guard(fn, buf, n)
        if st != OK:
            return None
        if short:
            self.violation(fn, f"returned {self.prefix}OK for {n} < {need} bytes")
            return None
        data = bytes(buf.value[:n])
        self.blobs.append(Blob(data, state.mode, state.t, state.dims))
        return data

    def deserialize(
        self, inst, data: bytes | None, size: int, text: str, mode="?", t=NAN, c=None, dims=None
    ) -> FmuState | None:
        """fmiXDeSerializeFMUstate of `data` (None: NULL) with `size` passed (≤ len(data))."""
        slot = c_void_p(None)
        buf = None if data is None else ctypes.create_string_buffer(data, len(data))
        c = inst.c if c is None else c
        st = self.call(
            self.fn("DeSerializeFMUstate"),
            c,
            Shown(buf, text),
            size,
            Shown(ctypes.byref(slot), "&s"),
            inst=inst,
        )
        if st != OK or not slot.value:
            return None
        return self.new_state(slot.value, mode, t, dims)

    def set_state(self, inst: Instance, state: FmuState) -> int:
        st = self.call(self.fn("SetFMUstate"), inst.c, state.s, inst=inst)
        if st == OK:
            inst.mode, inst.t, inst.dims = state.mode, state.t, copy_dims(state.dims)
            self.sync_time(inst)
        return st

    def free_state(self, inst: Instance, state: FmuState) -> int:
        slot = c_void_p(state.ptr)
        fn = self.fn("FreeFMUstate")
        st = self.call(fn, inst.c, Shown(ctypes.byref(slot), f"&{state.label}"), inst=inst)
        if st == OK:
            self.states.remove(state)
            self.forget(state.ptr)
        return st

    def stepped(self, inst: Instance, st: int, t: float, h: float, t_last: float | None = None):
        """The belief after a step from t by h that returned `st` (`t_last`: the FMU's last
        successful time if it told it, FMI 3)."""
        if st == OK:
            inst.mode = "step"
            if t_last is not None:
                inst.t = t_last
            else:
                inst.t = t + h if inst.stop is None else min(t + h, inst.stop)
        elif st == FATAL:
            inst.mode = "fatal"
        else:
            inst.mode = "failed" if st == DISCARD else "?"
            if t_last is None:
                self.sync_time(inst)
            else:
                inst.t = t_last

    def simple(self, fn: str, inst: Instance) -> int:
        return self.call(fn, inst.c, inst=inst)

    def initialize(self, inst: Instance) -> bool:
        """Start 0, no stop time, enter and exit initialization; True if the instance is then
        at step complete."""
        if self.enter_initialization(inst) != OK:
            return False
        inst.mode = "init"
        if self.simple(self.fn("ExitInitializationMode"), inst) != OK:
            inst.mode = "?"
            return False
        inst.mode = "step"
        return True

    def outputs(self) -> list[int]:
        return [v.vr for v in self.model.by_access[self.real] if v.causality == "output"]

    def step_a_few(self, inst: Instance, n: int, h=1e-3):
        """n steps from the FMU's own time (any status is fine), reading every real output."""
        for _ in range(n):
            t = self.last_successful_time(inst)
            if t is None:
                return
            if self.do_step(inst, t, h) == FATAL:
                return
            outs = self.outputs()
            self.get_values(self.real, inst.c, inst, outs, len(outs))

    def self_test(self, what: str):
        """Deliberate failures that the parent must report (tests of the fuzzer itself)."""
        self.n += 1
        self.emit(ev="call", i=self.n, fn="selfTest", args=what)
        if what == "crash":
            os.kill(os.getpid(), signal.SIGSEGV)
        elif what == "hang":
            time.sleep(3600)
        self.emit(ev="ret", i=self.n, fn="selfTest", status="OK", dt=0.0, log=None)
        self.violation("selfTest", "deliberate violation (--self-test violation)")


class Fmi2(Child):
    """The FMI 2.0 API: fmi2* functions, the callback struct, fmi2GetRealStatus for the time."""

    prefix = "fmi2"
    max_status = 5
    real = "Real"
    CTYPES = CTYPES
    LOGGER_TYPE = LOGGER

    @classmethod
    def fn(cls, role: str) -> str:
        return "fmi2" + role

    @classmethod
    def role(cls, fn: str) -> str:
        return fn[4:]

    def _log(self, env, name, status, category, format_, message):
        text = self.check_log(env, status, category, message)
        if format_ != b"%s":
            self.log_problems.append(f"logger got format {format_!r}, not '%s'")
        if text is None:
            self.log_problems.append("logger got a NULL message")

    def callbacks(self, logger=True) -> CallbackFunctions:
        return CallbackFunctions(
            self.logger if logger else LOGGER(), self.calloc, self.free, STEP_FINISHED(), ENV_TOKEN
        )

    def instantiate(
        self, name=b"fuzz", kind=CO_SIMULATION, guid=None, uri=None, callbacks=None, logging_on=0
    ) -> Instance | None:
        """fmi2Instantiate (`callbacks` "NULL": no struct at all)."""
        guid = self.model.guid if guid is None else guid
        uri = self.model.resources.as_uri().encode() if uri is None else uri
        cb = self.callbacks() if callbacks is None else callbacks
        if cb == "NULL":
            functions, gave_logger = Shown(None, "NULL"), False
        else:
            gave_logger = bool(cb.logger)
            text = f"functions(logger={'yes' if gave_logger else 'NULL'})"
            functions = Shown(ctypes.pointer(cb), text)
        ptr = self.call("fmi2Instantiate", name, kind, guid, uri, functions, 0, logging_on)
        return self.instantiated("fmi2Instantiate", ptr, gave_logger)

    def value_args(self, vr_arr, n, values, nv):
        return vr_arr, n, values

    def n_values(self, inst, vrs, n):
        return n, True

    def last_successful_time(self, inst: Instance) -> float | None:
        out = out_array(c_double, 1, "&t")
        kind = Shown(LAST_SUCCESSFUL_TIME, "fmi2LastSuccessfulTime")
        status = self.call("fmi2GetRealStatus", inst.c, kind, out, inst=inst)
        self.check_guard("fmi2GetRealStatus", out, 1)
        if status != OK:
            return None
        t = out.value[0]
        if not math.isfinite(t):
            self.violation("fmi2GetRealStatus", f"returned fmi2OK with time {t}")
            return None
        return t

    def do_step(self, inst, t, h, no_prior=0, c=None) -> int:
        st = self.call("fmi2DoStep", inst.c if c is None else c, t, h, no_prior, inst=inst)
        if inst is not None:
            self.stepped(inst, st, t, h)
        return st

    def enter_initialization(self, inst: Instance) -> int:
        self.call("fmi2SetupExperiment", inst.c, 0, 0.0, 0.0, 0, 0.0, inst=inst)
        return self.simple("fmi2EnterInitializationMode", inst)


# fmi3DoStep's out arguments, in order.
DO_STEP_OUTS = (
    (BOOL, "eventHandlingNeeded"),
    (BOOL, "terminateSimulation"),
    (BOOL, "earlyReturn"),
    (c_double, "lastSuccessfulTime"),
)


class Fmi3(Child):
    """The FMI 3.0 API: fmi3* functions (FMI 2's roles under FMI 3's names), the logger as an
    argument, nValues, the structural parameters' array lengths, fmi3DoStep's out arguments,
    the independent variable for the time."""

    prefix = "fmi3"
    max_status = 4  # fmi3Status has no Pending
    real = "Float64"
    CTYPES = CTYPES3
    LOGGER_TYPE = LOGGER3
    ROLES = {"Instantiate": "InstantiateCoSimulation", **STATE_NAMES3}
    # CallFuzzer: whether fmi3DoStep sometimes gets a NULL out argument.
    hostile_outs = False

    @classmethod
    def fn(cls, role: str) -> str:
        return "fmi3" + cls.ROLES.get(role, role)

    @classmethod
    def role(cls, fn: str) -> str:
        return {v: k for k, v in cls.ROLES.items()}.get(fn[4:], fn[4:])

    def _log(self, env, status, category, message):
        if self.check_log(env, status, category, message) is None:
            self.log_problems.append("logger got a NULL message")

    @property
    def foreign_ptr(self) -> Shown:
        """Half the time a freed instance or state (the registry must refuse it)."""
        if self.freed and self.rng.random() < 0.5:
            return self.rng.choice(self.freed)
        return super().foreign_ptr

    def instantiate(
        self, name=b"fuzz", token=None, path=None, logger=True, logging_on=0, event_mode=0,
        early=0, required=None, n_required=0, visible=0,
    ) -> Instance | None:  # fmt: skip
        """fmi3InstantiateCoSimulation (resource path: the resources folder, with a '/')."""
        token = self.model.guid if token is None else token
        path = f"{self.model.resources}/".encode() if path is None else path
        log = Shown(self.logger, "logMessage") if logger else Shown(LOGGER3(), "NULL")
        fn = "fmi3InstantiateCoSimulation"
        flags = (visible, logging_on, event_mode, early)
        env = Shown(ENV_TOKEN, "env")
        ptr = self.call(fn, name, token, path, *flags, required, n_required, env, log, None)
        return self.instantiated(fn, ptr, logger, self.model.dims)

    def value_args(self, vr_arr, n, values, nv):
        return vr_arr, n, values, n if nv is None else nv

    def n_values(self, inst, vrs, n):
        if vrs is None:
            return n, False
        dims = inst.dims if inst is not None else None
        total, sure = 0, True
        for vr in vrs:
            v = self.model.by_vr.get(vr)
            if v is None or v.dimension is None:
                total += 1
            else:
                sure = sure and dims is not None
                total += (self.model.dims if dims is None else dims)[v.dimension]
        return total, sure

    def last_successful_time(self, inst: Instance) -> float | None:
        """The independent variable (FMI 3: lastSuccessfulTime of the last fmi3DoStep)."""
        time_vr = [v.vr for v in self.model.variables if v.causality == "independent"]
        st, values = self.get_values(self.real, inst.c, inst, time_vr, 1)
        return values[0] if st == OK and values else None

    def do_step(self, inst, t, h, no_prior=0, c=None) -> int:
        """fmi3DoStep with its out arguments in guarded arrays: on every return that got past
        the state machine they must be set (Booleans 0 or 1, no event, no early return, a
        finite lastSuccessfulTime)."""
        fn = "fmi3DoStep"
        outs = [out_array(ctype, 1, f"&{name}") for ctype, name in DO_STEP_OUTS]
        if self.hostile_outs and self.rng.random() < 0.04:
            outs[self.rng.randrange(len(outs))] = Shown(None, "NULL")
        st = self.call(fn, inst.c if c is None else c, t, h, no_prior, *outs, inst=inst)
        got = {}
        for (ctype, name), out in zip(DO_STEP_OUTS, outs):
            if out.value is not None:
                self.check_guard(fn, out, 1)
                if out.value[0] != SENTINELS[ctype]:
                    got[name] = out.value[0]
        bad = {k: x for k, x in got.items() if k != "lastSuccessfulTime" and x not in (0, 1)}
        if bad:
            self.violation(fn, f"set Booleans {bad} that are neither 0 nor 1")
        if got.get("earlyReturn") == 1:
            self.violation(fn, 'earlyReturn = true, but mightReturnEarlyFromDoStep="false"')
        if got.get("eventHandlingNeeded") == 1:
            self.violation(fn, "eventHandlingNeeded = true, but eventModeUsed was false")
        t_last = got.get("lastSuccessfulTime")
        if t_last is not None and not math.isfinite(t_last):
            self.violation(fn, f"set lastSuccessfulTime = {t_last}")
            t_last = None
        complete = inst is not None and all(out.value is not None for out in outs)
        # A refusal by the state machine (an fmi3Error) is known only from its log line.
        told = self.told(inst, st)
        if complete and told and len(got) < len(outs) and not self.refused_for_state():
            unset = [name for _, name in DO_STEP_OUTS if name not in got]
            status = STATUS_NAMES[st] if 0 <= st <= self.max_status else st
            self.violation(fn, f"returned fmi3{status} without setting {', '.join(unset)}")
        if inst is not None:
            self.stepped(inst, st, t, h, t_last)
        return st

    def enter_initialization(self, inst: Instance) -> int:
        fn = "fmi3EnterInitializationMode"
        return self.call(fn, inst.c, 0, 0.0, 0.0, 0, 0.0, inst=inst)


# --------------------------------------------------------------------------------------------
# Mode "calls": the random call-sequence fuzzer
# --------------------------------------------------------------------------------------------

# Weights of the next call by the believed mode of the current instance; with probability
# P_ANY any of the 34 functions instead (FMI 3: P_ANY3, half of them the least called so far).
P_ANY = 0.15
P_ANY3 = 0.25
# fmt: off
PLAN = {
    "none": {"fmi2Instantiate": 1},
    "instantiated": {
        "fmi2SetReal": 4, "fmi2SetInteger": 2, "fmi2SetBoolean": 1, "fmi2SetString": 2,
        "fmi2SetupExperiment": 3, "fmi2EnterInitializationMode": 4, "fmi2SetDebugLogging": 1,
        "fmi2GetFMUstate": 1, "fmi2SetFMUstate": 1, "fmi2Reset": 0.5, "fmi2FreeInstance": 0.3,
        "fmi2Instantiate": 0.2,
    },
    "init": {
        "fmi2SetReal": 3, "fmi2SetInteger": 1, "fmi2SetBoolean": 1, "fmi2SetString": 1,
        "fmi2GetReal": 3, "fmi2GetInteger": 1, "fmi2GetBoolean": 1, "fmi2GetString": 1,
        "fmi2ExitInitializationMode": 5, "fmi2GetFMUstate": 1, "fmi2SetFMUstate": 0.5,
        "fmi2Reset": 0.5, "fmi2FreeInstance": 0.2,
    },
    "step": {
        "fmi2DoStep": 10, "fmi2GetReal": 4, "fmi2SetReal": 2, "fmi2SetBoolean": 1,
        "fmi2GetBoolean": 1, "fmi2GetInteger": 0.5, "fmi2GetString": 0.5, "fmi2GetFMUstate": 2,
        "fmi2SetFMUstate": 2, "fmi2FreeFMUstate": 1, "fmi2SerializedFMUstateSize": 0.5,
        "fmi2SerializeFMUstate": 1.5, "fmi2DeSerializeFMUstate": 1.5, "fmi2GetStatus": 0.5,
        "fmi2GetRealStatus": 0.5, "fmi2GetBooleanStatus": 0.5, "fmi2Terminate": 0.5,
        "fmi2Reset": 0.7, "fmi2FreeInstance": 0.3, "fmi2Instantiate": 0.2,
        "fmi2SetDebugLogging": 0.3,
    },
    "failed": {
        "fmi2GetRealStatus": 2, "fmi2GetBooleanStatus": 2, "fmi2GetStatus": 1, "fmi2GetReal": 2,
        "fmi2SetFMUstate": 3, "fmi2Reset": 2, "fmi2Terminate": 1, "fmi2FreeInstance": 0.5,
        "fmi2DoStep": 1,
    },
    "terminated": {
        "fmi2GetReal": 2, "fmi2GetBoolean": 1, "fmi2GetFMUstate": 1, "fmi2SetFMUstate": 1,
        "fmi2Reset": 3, "fmi2FreeInstance": 2, "fmi2DoStep": 0.5,
    },
    "?": {
        "fmi2DoStep": 3, "fmi2Reset": 3, "fmi2SetFMUstate": 2, "fmi2GetReal": 1,
        "fmi2GetRealStatus": 1, "fmi2FreeInstance": 1, "fmi2Terminate": 1,
        "fmi2ExitInitializationMode": 1, "fmi2EnterInitializationMode": 1,
    },
}
# fmt: on
# FMI 3's plan is FMI 2's in FMI 3's names (fmi2SetupExperiment is part of
# fmi3EnterInitializationMode, fmi3GetFloat64 of the independent variable tells the time), with
# the 64-bit families, the dependencies and Configuration Mode, where the structural parameter
# rotor.nodeCount is set, added, and more steps (P_ANY3 goes mostly to what FMI 2 does not have).
PLAN3_NAMES = {
    "SetupExperiment": "EnterInitializationMode", "GetReal": "GetFloat64", "SetReal": "SetFloat64",
    "GetInteger": "GetInt32", "SetInteger": "SetInt32", "GetRealStatus": "GetFloat64",
    "GetBooleanStatus": "GetBoolean", "GetStatus": None,
}  # fmt: skip
PLAN3_MORE = {
    "instantiated": {"SetInt64": 1, "SetUInt64": 1.5, "EnterConfigurationMode": 1.5},
    "config": {
        "SetUInt64": 4, "GetUInt64": 2, "GetFloat64": 1.5, "SetFloat64": 0.5,
        "ExitConfigurationMode": 4, "GetFMUstate": 0.5, "SetFMUstate": 0.5, "Reset": 0.5,
        "FreeInstance": 0.2, "EnterInitializationMode": 0.3,
    },
    "init": {
        "GetInt64": 0.5, "GetUInt64": 0.3, "SetInt64": 0.5, "GetNumberOfVariableDependencies": 0.3,
    },
    "step": {
        "DoStep": 4, "GetInt64": 0.5, "GetUInt64": 0.3, "GetVariableDependencies": 0.5,
        "GetNumberOfVariableDependencies": 0.3,
    },
    "?": {"ExitConfigurationMode": 0.3},
}  # fmt: skip


def plan3() -> dict[str, dict[str, float]]:
    plan = {}
    for mode in list(PLAN) + ["config"]:
        weights: Counter = Counter()
        pairs = itertools.chain(
            ((f[4:], w) for f, w in PLAN.get(mode, {}).items()), PLAN3_MORE.get(mode, {}).items()
        )
        for role, w in pairs:
            role = PLAN3_NAMES.get(role, role)
            if role is not None:
                weights[Fmi3.fn(role)] += w
        plan[mode] = dict(weights)
    return plan


MAX_INSTANCES = 3


class CallFuzzer(Child):
    """Mode calls: `spec["calls"]` random calls; each function has an f_<role> method that
    draws its arguments and calls it (`action`). The shared methods are here, those of one
    FMI version in `CallFuzzer2` and `CallFuzzer3`."""

    plan: dict = {}
    functions: tuple = ()
    p_any = P_ANY

    def pick_any(self) -> str:
        return self.rng.choice(self.functions)

    def action(self, fn: str):
        """The method that calls `fn`: its f_<role>, or the get/set of its family."""
        role = self.role(fn)
        method = getattr(self, "f_" + role, None)
        if method is not None:
            return method
        get_set, family = role[:3], role[3:]
        assert get_set in ("Get", "Set") and family in self.CTYPES, fn
        return lambda: (self._get if get_set == "Get" else self._set)(family)

    def run(self):
        rng = self.rng
        while self.n < self.spec["calls"]:
            if self.spec["self_test"] and self.n >= 3:
                self.self_test(self.spec["self_test"])
                self.spec["self_test"] = None
            inst = self.instances[-1] if self.instances else None
            if inst is not None and inst.mode == "fatal":
                return  # fmi2Fatal: nothing more may be called
            if rng.random() < self.p_any:
                fn = self.pick_any()
            else:
                plan = self.plan[inst.mode if inst else "none"]
                fn = rng.choices(list(plan), list(plan.values()))[0]
            if fn == self.fn("Instantiate") and len(self.instances) >= MAX_INSTANCES:
                fn = self.fn("FreeInstance")
            self.action(fn)()
            if len(self.instances) > 1 and rng.random() < 0.05:
                self.instances.append(self.instances.pop(0))  # another current instance

    # ---- argument pickers

    def component(self) -> tuple[Shown, Instance | None]:
        """The instance to call: mostly the current one, sometimes NULL or a foreign pointer."""
        r = self.rng.random()
        if r < 0.04 or not self.instances:
            return Shown(None, "NULL"), None
        if r < 0.08:
            return self.foreign_ptr, None
        inst = self.instances[-1]
        return inst.c, inst

    def pick_state(self) -> tuple[Shown, FmuState | None]:
        """A live state, mostly; sometimes NULL or a foreign pointer."""
        r = self.rng.random()
        if self.states and r < 0.85:
            s = self.rng.choice(self.states)
            return s.s, s
        return (Shown(None, "NULL"), None) if r < 0.93 else (self.foreign_ptr, None)

    def real_value(self, v: Variable | None) -> float:
        rng = self.rng
        r = rng.random()
        if v is not None and v.name in self.hot and r < 0.4:
            return float(rng.choice(self.hot[v.name]))
        if v is None or r > 0.75 or not isinstance(v.start, float):
            return rng.choice(HOSTILE_REALS)
        if v.causality == "input":  # a displacement [m] (the controller's sensors) or a force
            scale = 1e-3 if v.unit == "m" else 2000.0
            return rng.uniform(-scale, scale)
        x = v.start * 2 ** rng.uniform(-1, 1) if v.start else rng.uniform(0, 1e-3)
        if v.min is not None:
            x = max(x, v.min)
        if v.max is not None:
            x = min(x, v.max)
        return x

    def integer_value(self, v: Variable | None, access="Integer") -> int:
        rng = self.rng
        r = rng.random()
        if v is not None and v.causality == "structuralParameter":
            if r < 0.5:  # mostly right: a wrong one fails the initialization
                return v.start
            r = 2 * r - 1
        if v is not None and v.name in self.hot and r < 0.3:
            return rng.choice(self.hot[v.name])
        if v is None or r > 0.75:
            return rng.choice(HOSTILE_INTS[access])
        if v.items:
            return rng.choice(v.items)
        if v.name == "modes.flexible":
            return rng.choice((2, 4, 8, 16, 32))
        # In range, and not above the start value: a larger budget or count is valid, but may
        # make a correct FMU slow, which is not what this fuzzer looks for.
        hi = v.max if v.max is not None else 10
        if isinstance(v.start, int):
            hi = min(hi, max(v.start, 10))
        return rng.randint(v.min or 0, hi)

    def string_value(self, v: Variable | None) -> bytes | None:
        rng = self.rng
        r = rng.random()
        if r < 0.05:
            return None
        if v is not None and v.name == "rotor.file" and self.model.rotor_files and r < 0.55:
            name = rng.choice(self.model.rotor_files)
            return (
                name.encode() if rng.random() < 0.7 else str(self.model.resources / name).encode()
            )
        return rng.choice(odd_paths(self.model, self.work))

    hostile_booleans = HOSTILE_BOOLEANS

    def value(self, access: str, v: Variable | None):
        """A value for a set call of `access` (v: the variable if it is of that type)."""
        if access == self.real:
            return self.real_value(v)
        if access in HOSTILE_INTS:
            return self.integer_value(v, access)
        if access == "Boolean":
            return self.rng.choice((0, 1) if self.rng.random() < 0.8 else self.hostile_booleans)
        return self.string_value(v)

    def pick_variables(self, access: str, setting: bool) -> list[Variable | int]:
        """Variables for a get/set call of `access`: mostly of that type (settable ones when
        setting, often the HOT ones), sometimes of another type, or unknown value references
        (ints). A model without variables of that type (AmbController has no String) gets the
        others and unknown ones, and n = 0 now and then."""
        rng = self.rng
        own = self.model.by_access[access]
        settable = [v for v in own if v.settable] or own
        # The hot variables of this model (and FMU version) in this family.
        hot = [h for h in HOT_NAMES if h in self.hot and self.model.by_name[h].access == access]
        hot = hot if setting else []
        n = rng.choices((0, 1, 2, 4, len(own)), (0.08, 0.6, 0.17, 0.1, 0.05))[0]
        picked = []
        for _ in range(n):
            r = rng.random()
            if r < 0.8 and own:
                if hot and rng.random() < 0.25:
                    picked.append(self.model.by_name[rng.choice(hot)])
                else:
                    picked.append(rng.choice(settable if setting and r < 0.7 else own))
            elif r < 0.9:
                picked.append(rng.choice(self.model.variables))
            else:
                picked.append(rng.choice(self.model.unknown_vrs))
        return picked

    def operands(self, access: str, setting: bool) -> tuple[list, bool, bool, int]:
        """(variables, vr[] NULL, value[] NULL, n) of a get/set call: sometimes NULL arrays
        with n > 0, never an n larger than an array that is not NULL."""
        picked = self.pick_variables(access, setting)
        r = self.rng.random()
        if r < 0.1 and not picked and self.model.by_access[access]:
            picked.append(self.rng.choice(self.model.by_access[access]))
        if r < 0.04:
            return picked, True, False, len(picked)
        if r < 0.08:
            return picked, False, True, len(picked)
        if r < 0.1:
            return picked, True, True, self.rng.choice((1, 2**31, 2**64 - 1))
        return picked, False, False, len(picked)

    # ---- the functions that FMI 2 and FMI 3 share (by FMI 2's name)

    def f_GetVersion(self):
        fn = self.fn("GetVersion")
        s = self.call(fn)
        if s != self.model.version.encode():
            self.violation(fn, f"returned {s!r}")

    def f_SetDebugLogging(self):
        rng = self.rng
        c, inst = self.component()
        on = rng.choice((0, 1, 1, 2, -1))
        names = sorted(self.model.categories) + ["logAll"]
        cats = [rng.choice(names).encode() for _ in range(rng.choice((0, 0, 1, 2, 3)))]
        if rng.random() < 0.2:
            cats.append(rng.choice([None, b"", b"logBogus", ODD_BYTES]))
        if rng.random() < 0.05:
            arr, n = Shown(None, "NULL"), max(len(cats), 1)
        else:
            arr, n = array(c_char_p, cats or [None]), len(cats)
        # Conservative belief: a status category this call may switch off is no longer
        # trusted; one it switches on is trusted again only if the call succeeds.
        hits = {
            s
            for s, name in STATUS_CATEGORY.items()
            if not cats or name.encode() in cats or b"logAll" in cats
        }
        if inst is not None and not on:
            inst.trusted -= hits
        st = self.call(self.fn("SetDebugLogging"), c, on, n, arr, inst=inst)
        if inst is not None and inst.logger and on and st == OK and not isinstance(arr, Shown):
            inst.trusted |= hits

    def instantiation_picker(self):
        """(whether this instantiation is hostile, pick(valid, odd): the valid argument, or in
        a hostile one now and then one of the odd ones)."""
        rng = self.rng
        hostile = rng.random() < 0.3

        def pick(valid, odd):
            return rng.choice(odd) if hostile and rng.random() < 0.4 else valid

        return hostile, pick

    def odd_tokens(self) -> tuple:
        """GUIDs or instantiation tokens that are not this FMU's."""
        return (None, b"", b"{wrong}", self.model.guid + b" ")

    def f_FreeInstance(self):
        c, inst = self.component()
        if inst is None:
            self.call(self.fn("FreeInstance"), c)
        else:
            self.free_instance(inst)

    def experiment(self, fn: str) -> tuple[int, Instance | None]:
        """fmi2SetupExperiment or fmi3EnterInitializationMode (the same arguments): mostly a
        start at 0 and a stop time, sometimes hostile ones."""
        rng = self.rng
        c, inst = self.component()
        hostile = rng.random() < 0.3
        tol_defined = rng.choice((0, 1))
        tol = rng.choice((1e-6, 1e-4, 0.0, -1.0, NAN, INF, 1e-300)) if hostile else 1e-6
        start = rng.choice((0.0, 1.0, 1e6, 1e12, -5.0, NAN, INF, 1e300, 5e-324)) if hostile else 0.0
        stop_defined = rng.choice((0, 1))
        if hostile:
            stop = rng.choice((start, start - 1.0, NAN, INF, 1e300, start + 1e-3))
        else:
            stop = start + rng.uniform(0.002, 0.05)
        st = self.call(fn, c, tol_defined, tol, start, stop_defined, stop, inst=inst)
        if inst is not None and st == OK:
            inst.start, inst.t = start, start
            inst.stop = stop if stop_defined else None
        return st, inst

    def f_ExitInitializationMode(self):
        c, inst = self.component()
        st = self.call(self.fn("ExitInitializationMode"), c, inst=inst)
        if inst is not None:
            if st == OK:
                inst.mode, inst.t = "step", inst.start
            elif inst.mode == "init":
                inst.mode = "?"

    def transition(self, fn: str, mode: str):
        """A call with the instance alone that, on OK, puts the instance in `mode`."""
        c, inst = self.component()
        if self.call(fn, c, inst=inst) == OK and inst:
            inst.mode = mode

    def f_Terminate(self):
        self.transition(self.fn("Terminate"), "terminated")

    def f_Reset(self):
        c, inst = self.component()
        if self.call(self.fn("Reset"), c, inst=inst) == OK and inst:
            inst.reset()

    def pick_nv(self, inst: Instance | None, vrs: list[int] | None, n: int) -> int | None:
        """FMI 3's nValues of a get/set call (None: as many as the variables have)."""
        return None

    def _get(self, access: str):
        c, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=False)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        vrs = None if null_vr else vrs
        nv = self.pick_nv(inst, vrs, n)
        st, values = self.get_values(access, c, inst, vrs, n, null_val, nv)
        if st == OK:  # then every variable is of this family: an enumeration is one of its items
            for v, x in zip(picked, values):
                if isinstance(v, Variable) and v.items and x not in v.items:
                    fn = self.fn(f"Get{access}")
                    self.violation(fn, f"'{v.name}' = {x}, not one of {v.items}")

    def _set(self, access: str):
        c, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=True)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        values = [
            self.value(access, v if isinstance(v, Variable) and v.access == access else None)
            for v in picked
        ]
        vr_arr = None if null_vr else array(c_uint, vrs)
        nv = self.pick_nv(inst, None if null_vr else vrs, n)
        val_arr = None
        if not null_val:  # never an nValues larger than the array: it is filled up
            full = values + (values or [0])[:1] * ((nv or 0) - len(values))
            val_arr = array(self.CTYPES[access], full)
        args = self.value_args(vr_arr, n, val_arr, nv)
        fn = self.fn(f"Set{access}")
        st = self.call(fn, c, *args, inst=inst)
        self.after_set(fn, inst, picked, values, st, n, nv)

    def after_set(self, fn, inst, picked: list, values: list, st: int, n: int, nv: int | None):
        """FMI 3: what a set changes in the belief, and nValues."""

    def f_GetFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        r = rng.random()
        fn = self.fn("GetFMUstate")
        if inst is not None and r < 0.85:
            reuse = rng.choice(self.states) if self.states and r < 0.2 else None
            self.get_state(inst, reuse)
        elif r < 0.93:
            self.call(fn, c, None, inst=inst)
        else:
            slot = c_void_p(ctypes.addressof(self.foreign))
            st = self.call(fn, c, Shown(ctypes.byref(slot), "&foreign"), inst=inst)
            if st == OK and slot.value not in (None, ctypes.addressof(self.foreign)):
                self.new_state(slot.value, inst.mode if inst else "?", NAN)

    def f_SetFMUstate(self):
        c, inst = self.component()
        s, state = self.pick_state()
        if inst is not None and state is not None:
            self.set_state(inst, state)
        else:
            self.call(self.fn("SetFMUstate"), c, s, inst=inst)

    def f_FreeFMUstate(self):
        c, inst = self.component()
        s, state = self.pick_state()
        fn = self.fn("FreeFMUstate")
        if inst is not None and state is not None:
            self.free_state(inst, state)
        elif self.rng.random() < 0.5:
            self.call(fn, c, None, inst=inst)
        else:
            slot = c_void_p(s.value)
            self.call(fn, c, Shown(ctypes.byref(slot), f"&{s.text}"), inst=inst)

    def f_SerializedFMUstateSize(self):
        c, inst = self.component()
        s, _ = self.pick_state()
        size = None if self.rng.random() < 0.1 else out_array(c_size_t, 1, "&size")
        fn = self.fn("SerializedFMUstateSize")
        self.call(fn, c, s, size, inst=inst)
        if size is not None:
            self.check_guard(fn, size, 1)

    def f_SerializeFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        s, state = self.pick_state()
        fn = self.fn("SerializeFMUstate")
        if inst is not None and state is not None and rng.random() < 0.85:
            data = self.serialize(inst, state, short=rng.choice((0, 0, 0, 0, 1, 8)))
            if data is not None and rng.random() < 0.5:
                text = f"bytes[{len(data)}] (just serialized)"
                restored = self.deserialize(
                    inst, data, len(data), text, state.mode, state.t, dims=state.dims
                )
                if restored is None:
                    fn = self.fn("DeSerializeFMUstate")
                    self.violation(fn, "rejected a state just serialized")
        else:
            n = rng.choice((0, 16, 1 << 20))
            buf = None if rng.random() < 0.5 else out_array(ctypes.c_ubyte, n, "byte")
            self.call(fn, c, s, buf, n, inst=inst)
            if buf is not None:
                self.check_guard(fn, buf, n)

    def f_DeSerializeFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        r = rng.random()
        if inst is None or r < 0.1:
            data = rng.randbytes(64)
            if rng.random() < 0.3:
                self.call(self.fn("DeSerializeFMUstate"), c, data, 64, None, inst=inst)
            else:
                self.deserialize(inst, data, 64, "garbage[64]", c=c)
        elif self.blobs and r < 0.75:
            blob = rng.choice(self.blobs)
            if rng.random() < 0.5:
                data, desc = mutate_state(rng, blob.data)
                self.deserialize(inst, data, len(data), f"mutated({'; '.join(desc)})")
            else:
                n = rng.choice((len(blob.data), len(blob.data) - 1, 0, len(blob.data) // 2))
                whole = n == len(blob.data)
                text = f"bytes[{len(blob.data)}]"
                mode, dims = (blob.mode, blob.dims) if whole else ("?", None)
                self.deserialize(inst, blob.data, n, text, mode, blob.t, dims=dims)
        elif r < 0.85:
            self.deserialize(inst, None, rng.choice((1, 2**40)), "NULL")
        else:
            data = rng.randbytes(rng.choice((0, 7, 20, 100, 2000)))
            data = data if rng.random() < 0.5 else b"RDFMUST\0" + data
            self.deserialize(inst, data, len(data), f"garbage[{len(data)}]")

    def f_DoStep(self):
        rng = self.rng
        c, inst = self.component()
        t = inst.t if inst is not None else 0.0
        if rng.random() > 0.85:
            t = rng.choice((t + 1e-3, t - 1e-3, t * (1 + 4e-16), t + 1e-9, NAN, INF, -1.0))
        r = rng.random()
        if r < 0.8:
            h = 10 ** rng.uniform(-5, -3)
        elif r < 0.85:
            h = rng.choice((1e-4, 1e-3, 1e-2))
        else:
            h = rng.choice(STEPS_HOSTILE)
        no_prior = rng.choice((0, 1))
        self.do_step(inst, t, h, no_prior, c=c)


class CallFuzzer2(CallFuzzer, Fmi2):
    """Mode calls over the 34 fmi2 functions."""

    plan = PLAN
    functions = FUNCTIONS

    def f_GetTypesPlatform(self):
        s = self.call("fmi2GetTypesPlatform")
        if s != b"default":
            self.violation("fmi2GetTypesPlatform", f"returned {s!r}")

    def f_Instantiate(self):
        rng = self.rng
        hostile, pick = self.instantiation_picker()
        res = self.model.resources
        uris = (res.as_uri(), f"file:{res}", f"file://localhost{res}")
        odd_uris = (
            None,
            b"",
            b"file:///nonexistent/",
            res.as_uri().encode().replace(b"/", b"%252F"),
            b"http://example.com/",
            b"file://\xff",
            b"resources",
        )
        no_struct = hostile and rng.random() < 0.1
        self.instantiate(
            name=pick(b"fuzz", ODD_NAMES),
            kind=pick(CO_SIMULATION, (0, 2, -1)),
            guid=pick(self.model.guid, self.odd_tokens()),
            uri=pick(rng.choice(uris).encode(), odd_uris),
            callbacks="NULL" if no_struct else self.callbacks(not (hostile and rng.random() < 0.1)),
            logging_on=rng.choice((0, 1, 2)),
        )

    def f_SetupExperiment(self):
        self.experiment("fmi2SetupExperiment")

    def f_EnterInitializationMode(self):
        self.transition("fmi2EnterInitializationMode", "init")

    def f_GetDirectionalDerivative(self):
        c, inst = self.component()
        reals = [v.vr for v in self.model.by_access["Real"]]
        reals = reals if len(reals) >= 2 else reals + self.model.unknown_vrs
        u, z = self.rng.sample(reals, 2), self.rng.sample(reals, 2)
        dz = out_array(c_double, 2, "double")
        self.call(
            "fmi2GetDirectionalDerivative",
            c,
            array(c_uint, z),
            2,
            array(c_uint, u),
            2,
            array(c_double, [1.0, NAN]),
            dz,
            inst=inst,
        )
        self.check_guard("fmi2GetDirectionalDerivative", dz, 2)

    def _derivatives(self, fn: str):
        c, inst = self.component()
        inputs = [v.vr for v in self.model.by_access["Real"] if v.causality == "input"]
        vrs = [self.rng.choice(inputs + self.model.unknown_vrs) for _ in range(2)]
        order = array(c_int, [self.rng.choice((1, 0, -1, 2**31 - 1)) for _ in range(2)])
        values = out_array(c_double, 2, "double")
        self.call(fn, c, array(c_uint, vrs), 2, order, values, inst=inst)
        self.check_guard(fn, values, 2)

    def f_SetRealInputDerivatives(self):
        self._derivatives("fmi2SetRealInputDerivatives")

    def f_GetRealOutputDerivatives(self):
        self._derivatives("fmi2GetRealOutputDerivatives")

    def f_CancelStep(self):
        c, inst = self.component()
        self.call("fmi2CancelStep", c, inst=inst)

    def _status(self, access: str):
        c, inst = self.component()
        kind = self.rng.choice((0, 1, 2, 3, 3, -1, 99))
        fn = f"fmi2Get{access}Status"
        ctype = {"": c_int, "Real": c_double, "String": c_char_p}.get(access, c_int)
        out = None if self.rng.random() < 0.1 else out_array(ctype, 1, "&value")
        st = self.call(fn, c, kind, out, inst=inst)
        if out is None:
            return
        self.check_guard(fn, out, 1)
        x = out.value[0]
        if st == OK and access == "Real" and not math.isfinite(x):
            self.violation(fn, f"returned fmi2OK with {x}")
        if st == OK and access == "" and not 0 <= x <= 5:
            self.violation(fn, f"returned fmi2OK with status value {x}")
        if st == OK and access == "Boolean" and x not in (0, 1):
            self.violation(fn, f"returned fmi2OK with Boolean {x}")

    def f_GetStatus(self):
        self._status("")

    def f_GetRealStatus(self):
        self._status("Real")

    def f_GetIntegerStatus(self):
        self._status("Integer")

    def f_GetBooleanStatus(self):
        self._status("Boolean")

    def f_GetStringStatus(self):
        self._status("String")


class CallFuzzer3(CallFuzzer, Fmi3):
    """Mode calls over the 75 fmi3 functions: those that FMI 2 has too (above), instantiation
    (eventModeUsed = true among the hostile arguments), fmi3EnterInitializationMode with the
    experiment, Configuration Mode, the dependencies; the families without variables and the
    functions the FMU does not offer from their signatures (`absent`, `unsupported`)."""

    plan = plan3()
    functions = FUNCTIONS3
    p_any = P_ANY3
    hostile_booleans = (0, 1)  # a C bool is 0 or 1 (see BOOL)
    hostile_outs = True

    def __init__(self, spec: dict):
        super().__init__(spec)
        # The round of `pick_any`: all 75 in an order of the seed's, child K starting 12 further
        # than child K - 1 (a child of 150 calls goes about 20 further), so that a few children
        # call each of them.
        order = list(self.functions)
        random.Random(f"{spec['seed']}:order").shuffle(order)
        start = int(spec["child"].partition(".")[0]) * 12 % len(order)
        self.round = itertools.islice(itertools.cycle(order), start, None)

    def pick_any(self) -> str:
        """Mostly the next function of the round, else any."""
        if self.rng.random() < 0.3:
            return super().pick_any()
        return next(self.round)

    def action(self, fn: str):
        role = self.role(fn)
        if fn in UNSUPPORTED3:
            return lambda: self.unsupported(fn)
        if role[3:] in ABSENT3:
            return lambda: self.absent(fn)
        return super().action(fn)

    def pick_variables(self, access: str, setting: bool) -> list[Variable | int]:
        """FMI 2's, and often an array of the family among them (rotor.nodes.x/y/z)."""
        picked = super().pick_variables(access, setting)
        arrays = [v for v in self.model.by_access[access] if v.dimension is not None]
        if arrays and self.rng.random() < 0.3:
            picked.insert(self.rng.randrange(len(picked) + 1), self.rng.choice(arrays))
        return picked

    def pick_vr(self) -> int:
        """Any value reference: of any variable, or unknown."""
        return self.rng.choice([v.vr for v in self.model.variables] + self.model.unknown_vrs)

    def pick_nv(self, inst, vrs, n):
        need, _ = self.n_values(inst, vrs, n)
        if self.rng.random() < 0.85:
            return need
        return self.rng.choice((0, max(need - 1, 0), need + 1, need + self.rng.randint(2, 20)))

    def after_set(self, fn, inst, picked, values, st, n, nv):
        if st != OK:
            return
        if nv is not None and nv != n:  # nothing settable is an array
            self.violation(fn, f"returned fmi3OK for nValues = {nv} and {n} value references")
        if inst is not None and inst.dims is not None:
            for v, x in zip(picked, values):
                if isinstance(v, Variable) and v.causality == "structuralParameter":
                    inst.dims[v.vr] = x

    def f_Instantiate(self):
        """fmi3InstantiateCoSimulation, sometimes with hostile arguments: name, token, resource
        path (not a folder, no '/', a URI), no logger, eventModeUsed = true (there is no event
        mode: refused), required intermediate variables."""
        rng = self.rng
        hostile, pick = self.instantiation_picker()
        res = str(self.model.resources)
        odd_paths = (
            None, b"", b"/nonexistent/", res.encode(), self.model.resources.as_uri().encode(),
            f"{res}/rotor_default.json".encode(), b"resources/", b"/dev/null/", ODD_BYTES,
        )  # fmt: skip
        required, n_required = None, 0
        if hostile and rng.random() < 0.2:
            required, n_required = rng.choice(
                ((array(c_uint, [57, 999]), 2), (None, 3), (array(c_uint, [2**32 - 1]), 1))
            )
        self.instantiate(
            name=pick(b"fuzz", ODD_NAMES),
            token=pick(self.model.guid, self.odd_tokens()),
            path=pick(f"{res}/".encode(), odd_paths),
            logger=not (hostile and rng.random() < 0.1),
            logging_on=rng.choice((0, 1)),
            event_mode=int(rng.random() < 0.06),
            early=rng.choice((0, 1)),
            required=required,
            n_required=n_required,
            visible=rng.choice((0, 1)),
        )

    def f_EnterInitializationMode(self):
        st, inst = self.experiment("fmi3EnterInitializationMode")
        if st == OK and inst:
            inst.mode = "init"

    def f_EnterConfigurationMode(self):
        self.transition("fmi3EnterConfigurationMode", "config")

    def f_ExitConfigurationMode(self):
        self.transition("fmi3ExitConfigurationMode", "instantiated")

    def pick_dependent(self) -> int:
        outputs = [v.vr for v in self.model.variables if v.causality == "output"]
        return self.rng.choice(outputs) if self.rng.random() < 0.7 else self.pick_vr()

    def dependency_count(self, c, inst, vr: int) -> int | None:
        fn = "fmi3GetNumberOfVariableDependencies"
        out = None if self.rng.random() < 0.08 else out_array(c_size_t, 1, "&n")
        st = self.call(fn, c, vr, out, inst=inst)
        if out is None:
            return None
        self.check_guard(fn, out, 1)
        if st != OK:
            return None
        k = out.value[0]
        if k > len(self.model.variables):
            self.violation(fn, f"returned fmi3OK with {k} dependencies")
            return None
        return k

    def f_GetNumberOfVariableDependencies(self):
        c, inst = self.component()
        self.dependency_count(c, inst, self.pick_dependent())

    def f_GetVariableDependencies(self):
        """The count first (usually), then the dependencies into guarded arrays of that many
        or a wrong number of elements; on OK, known independents and valid kinds."""
        rng = self.rng
        fn = "fmi3GetVariableDependencies"
        c, inst = self.component()
        vr = self.pick_dependent()
        k = self.dependency_count(c, inst, vr)
        n = k if k is not None and rng.random() < 0.8 else rng.choice((0, 1, 3, 50))
        types = (c_size_t, c_uint, c_size_t, c_int)
        texts = ("elementIndicesOfDependent", "independents", "elementIndicesOfIndependents")
        outs = [
            Shown(None, "NULL") if rng.random() < 0.04 else out_array(t, n, text)
            for t, text in zip(types, texts + ("dependencyKinds",))
        ]
        st = self.call(fn, c, vr, *outs, n, inst=inst)
        for out in outs:
            if out.value is not None:
                self.check_guard(fn, out, n)
        if st != OK:
            return
        if k is not None and n != k:
            self.violation(fn, f"returned fmi3OK for nDependencies = {n}, but there are {k}")
        _, independents, _, kinds = (list(o.value[:n]) if o.value is not None else [] for o in outs)
        unknown = [x for x in independents if x not in self.model.by_vr]
        if unknown or any(not 0 <= x <= 5 for x in kinds):
            self.violation(fn, f"returned independents {unknown[:4]} or kinds {kinds[:8]}")

    def signature_args(self, fn: str, c: Shown, vrs: list[int]) -> tuple[list, list]:
        """Arguments for `fn` from its signature: the instance `c`, value references `vrs`
        (sometimes NULL), every count their number, every array that many guarded elements
        (or one; sometimes NULL), other scalars hostile. Returns (arguments, [(array, n)])."""
        rng = self.rng
        argtypes = self.model.signatures[fn][1]
        n = len(vrs)
        k = n if SIZE in argtypes else 1
        args, outs = [c], []
        for t in argtypes[1:]:
            if t is VRS:
                a = None if rng.random() < 0.08 else array(c_uint, vrs)
            elif t is SIZE:
                a = n
            elif t is c_double:
                a = rng.choice((0.0, 1e-3, -1.0) + HOSTILE_REALS[:5])
            elif t is c_bool:
                a = rng.choice((0, 1))
            elif t is c_uint:
                a = self.pick_vr()
            else:  # an array (or a single out argument)
                a = None if rng.random() < 0.08 else out_array(t._type_, k, "buf")
                if a is not None:
                    outs.append((a, k))
            args.append(a)
        return args, outs

    def absent(self, fn: str):
        """A get or set of a family without variables: n = 0 is fmi3OK (unless the state
        machine refuses the call there), any value reference fmi3Error."""
        rng = self.rng
        c, inst = self.component()
        vrs = [] if rng.random() < 0.4 else [self.pick_vr() for _ in range(rng.choice((1, 2, 4)))]
        args, outs = self.signature_args(fn, c, vrs)
        st = self.call(fn, *args, inst=inst)
        for a, k in outs:
            self.check_guard(fn, a, k)
        family = self.role(fn)[3:]
        if vrs and st == OK:
            self.violation(fn, f"returned fmi3OK for {len(vrs)} value references of no {family}")
        if not vrs and st != OK and self.told(inst, st) and not self.refused_for_state():
            self.violation(fn, "refused nValueReferences = 0 (no variables asked for)")

    def unsupported(self, fn: str):
        """A function the FMU does not offer: fmi3Error (an instantiation: NULL) with a log
        line, whatever the arguments; arrays and out arguments untouched past their n."""
        rng = self.rng
        if self.model.signatures[fn][0] is P:
            return self.refused_instantiation(fn)
        c, inst = self.component()
        vrs = [self.pick_vr() for _ in range(rng.choice((0, 1, 2, 5)))]
        args, outs = self.signature_args(fn, c, vrs)
        st = self.call(fn, *args, inst=inst)
        for a, k in outs:
            self.check_guard(fn, a, k)
        if st != ERROR:
            status = STATUS_NAMES[st] if 0 <= st <= 4 else st
            self.violation(fn, f"returned fmi3{status}, not fmi3Error, for what it does not offer")

    def refused_instantiation(self, fn: str):
        """fmi3InstantiateModelExchange or ...ScheduledExecution: NULL, logged if it can be."""
        rng = self.rng
        logger = rng.random() < 0.9
        log = Shown(self.logger, "logMessage") if logger else Shown(LOGGER3(), "NULL")
        token = rng.choice((self.model.guid, None, b"{wrong}"))
        path = f"{self.model.resources}/".encode()
        head = (b"fuzz", token, path, 0, rng.choice((0, 1)), Shown(ENV_TOKEN, "env"), log)
        rest = (None,) * (len(self.model.signatures[fn][1]) - len(head))
        ptr = self.call(fn, *head, *rest)
        inst = self.instantiated(fn, ptr, logger)
        if inst is not None:
            self.violation(fn, "returned an instance, but the FMU offers only co-simulation")
            self.free_instance(inst)


def covered(cls, fn: str) -> bool:
    """Whether the call fuzzer `cls` has a way to call `fn`."""
    role = cls.role(fn)
    family = role[3:] if role[:3] in ("Get", "Set") else None
    return hasattr(cls, "f_" + role) or family in cls.CTYPES or family in ABSENT3


assert all(covered(CallFuzzer2, f) for f in FUNCTIONS)
assert all(f in UNSUPPORTED3 or covered(CallFuzzer3, f) for f in FUNCTIONS3)


# --------------------------------------------------------------------------------------------
# Mode "mutate-state"
# --------------------------------------------------------------------------------------------

HEADER_LEN = 20
F64_BOMBS = (1e300, -1e300, NAN, -0.0, INF, -INF, 5e-324, 1.7976931348623157e308, 0.0, -1.0)
LENGTH_BOMBS = (0, 1, 2**16, 2**31, 2**32 - 1)


def state_layout(blob: bytes) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """(f64 fields, u32 length fields) of a serialized state as (offset, name), read after the
    layout documented in src/fmi/fmu_state.rs. Reading stops where the layout does not fit."""
    f64s: list[tuple[int, str]] = []
    lengths: list[tuple[int, str]] = []
    pos = HEADER_LEN

    def u32(name):
        nonlocal pos
        (v,) = struct.unpack_from("<I", blob, pos)
        lengths.append((pos, name))
        pos += 4
        return v

    def f64(name):
        nonlocal pos
        struct.unpack_from("<d", blob, pos)
        f64s.append((pos, name))
        pos += 8

    def f64_array(name):
        for k in range(u32(name + ".len")):
            f64(f"{name}[{k}]")

    try:
        n = u32("guid.len")
        pos += n + 1  # the GUID, the mode
        f64("startTime")
        for name in ("stopTime", "tolerance"):
            pos += 1
            f64(name)
        f64("lastSuccessfulTime")
        pos += 1 + 4  # terminated, last step status
        f64_array("inputs")
        for k in range(u32("parameters.len")):
            tag = blob[pos]
            pos += 1
            if tag == 0:
                f64(f"parameter[{k}]")
            elif tag == 3:
                n = u32(f"parameter[{k}].len")
                pos += n
            else:
                pos += 4 if tag == 1 else 1
            pos += 1  # format 4: whether the parameter was set
        pos += 1
        f64_array("calculated")
        # format 3: the structural parameters (u64 each) before the model state
        pos += 8 * u32("structural.len")
        pos += 1
        f64_array("sim")
    except (struct.error, IndexError):
        pass
    return f64s, lengths


def mutate_state(rng: random.Random, blob: bytes) -> tuple[bytes, list[str]]:
    """1 to 3 random mutations of a serialized state; returns the bytes and what was done.
    f64 overwrites go mostly to the simulation state, a quarter of them to fields that hold the
    state's time or 0 (time-like: the time, grid origins, drop times)."""
    data = bytearray(blob)
    f64s, lengths = state_layout(blob)
    sim = [f for f in f64s if f[1].startswith("sim[")]
    header = [f for f in f64s if not f[1].startswith("sim[")] or f64s
    t_state = struct.unpack_from("<d", blob, sim[0][0])[0] if sim else 0.0
    time_like = [f for f in sim if struct.unpack_from("<d", blob, f[0])[0] in (0.0, t_state)]
    time_like = time_like or f64s
    desc = []
    for _ in range(rng.choice((1, 1, 2, 3))):
        op = rng.choices(
            ("f64", "bitflip", "byte", "length", "truncate", "extend"), (50, 15, 10, 10, 7, 8)
        )[0]
        intact = len(data) >= len(blob)  # the parsed offsets are still inside
        if op == "f64" and f64s and intact:
            off, name = rng.choice(rng.choices((sim or f64s, time_like, header), (50, 25, 25))[0])
            old = struct.unpack_from("<d", data, off)[0]
            new = rng.choice(F64_BOMBS + (old * 1e6, old + 1.0, old - 1e-3))
            struct.pack_into("<d", data, off, new)
            desc.append(f"f64 {name} @{off}: {old!r} -> {new!r}")
        elif op == "length" and lengths and intact:
            off, name = rng.choice(lengths)
            old = struct.unpack_from("<I", data, off)[0]
            new = rng.choice(LENGTH_BOMBS + ((old + 1) % 2**32, max(old - 1, 0)))
            struct.pack_into("<I", data, off, new)
            desc.append(f"u32 {name} @{off}: {old} -> {new}")
        elif op == "truncate" and len(data) > 1:
            n = rng.randrange(len(data))
            del data[n:]
            desc.append(f"truncated to {n} bytes")
        elif op == "extend":
            extra = rng.randbytes(rng.choice((1, 8, 64)))
            data += extra
            patch = len(data) >= HEADER_LEN and rng.random() < 0.5
            if patch:
                struct.pack_into("<Q", data, 12, len(data) - HEADER_LEN)
            desc.append(f"extended by {len(extra)} bytes{', length patched' if patch else ''}")
        elif data:
            off = rng.randrange(len(data))
            old = data[off]
            data[off] = old ^ (1 << rng.randrange(8)) if op == "bitflip" else rng.randrange(256)
            desc.append(f"byte @{off}: {old:#04x} -> {data[off]:#04x}")
    return bytes(data), desc


class Mutator(Child):
    """Runs the cases `spec["cases"]` one after the other, each seeded by its own number (so
    that `--replay CASE` repeats one alone). A case's input files are deleted unless it
    violated an invariant; the parent keeps those of a crash or hang."""

    def run(self):
        for case in self.spec["cases"]:
            self.emit(ev="case", case=case, what="(making the input)", files=[])
            self.rng = random.Random(f"{self.spec['seed']}:{self.spec['mode']}:{case}")
            violations = self.violations
            self.files: list[Path] = []
            self.case(case)
            for inst in list(self.instances):
                for s in list(self.states):
                    self.free_state(inst, s)
                self.free_instance(inst)
            if self.violations == violations:
                for f in self.files:
                    f.unlink()

    def start_case(self, case: int, what: str, files: dict[str, bytes], kind: str):
        """Writes the case's input files and tells the parent what the case is (`kind`: the
        kind of input, counted in the report's case_kinds)."""
        for name, data in files.items():
            (self.work / name).write_bytes(data)
            self.files.append(self.work / name)
        self.emit(ev="case", case=case, what=what, files=list(files), kind=kind)

    def case(self, case: int):
        raise NotImplementedError


class StateMutator(Mutator):
    """A valid state (after a few steps; RotorDrop: with each solver, before or after the drop;
    AmbController: with and without the low-pass, before or after its power failure), mutated,
    restored into the same or a fresh instance, and stepped from."""

    def __init__(self, spec: dict):
        super().__init__(spec)
        if self.model.has("solver.method", "drop.time"):
            self.prepare = self.prepare_rotordrop
        elif self.model.has("samplePeriod", "lowpass.frequency", "powerFail.time", "powerFail"):
            self.prepare = self.prepare_controller
        else:
            self.prepare = self.prepare_any

    def prepare_rotordrop(self, inst: Instance) -> str | None:
        """Parameters, initialization and steps of a RotorDrop case; returns the kind of state
        (None: initialization failed)."""
        rng = self.rng
        method = rng.choice((1, 1, 2, 3))
        before_drop = rng.random() < 0.5
        self.set_named(inst, "solver.method", method)
        if before_drop:
            self.set_named(inst, "drop.time", 0.05)
        if not self.initialize(inst):
            return None
        for _ in range(rng.randint(1, 4) if before_drop else rng.randint(8, 25)):
            self.do_step(inst, inst.t, 1e-3)
        return f"solver.method={method}, {'before' if before_drop else 'after'} the drop"

    def prepare_controller(self, inst: Instance) -> str | None:
        """An AmbController case: the low-pass off or on (up to near its Nyquist frequency),
        derivative.order 1 or 2, a decaying or instant power failure by powerFail.time or by
        the input powerFail at a sample (or a timed one still pending, or none), then samples
        of random sensor displacements (some of them saturate)."""
        rng, m = self.rng, self.model
        ts = m.by_name["samplePeriod"].start
        lowpass = rng.choice((0.0, 0.0, 0.0, 300.0, 1500.0, 0.45 / ts))
        order = rng.choice((1, 2))
        decay = rng.choice((0.0, 5 * ts))
        steps = rng.randint(3, 30)
        fail_at = rng.randint(1, steps - 1)  # the sample at which the power fails
        how = rng.choice(("none", "pending", "time", "input"))
        fail_time = {"pending": (steps + 5) * ts, "time": fail_at * ts}.get(how, -1.0)
        params = {"lowpass.frequency": lowpass, "powerFail.decayTime": decay}
        params["powerFail.time"] = fail_time
        self.set_values(inst, "Real", [(m.vr(k), x) for k, x in params.items()])
        self.set_values(inst, "Integer", [(m.vr("derivative.order"), order)])
        if not self.initialize(inst):
            return None
        sensors = [v.vr for v in m.by_access["Real"] if v.causality == "input"]
        flags = [v.vr for v in m.by_access["Boolean"] if v.causality == "output"]
        for k in range(steps):
            self.set_values(inst, "Real", [(vr, rng.uniform(-1e-3, 1e-3)) for vr in sensors])
            if how == "input" and k == fail_at:
                self.set_values(inst, "Boolean", [(m.vr("powerFail"), 1)])
            self.do_step(inst, inst.t, ts)
            self.get_values("Boolean", inst.c, inst, flags, len(flags))
        st, failed = self.get_values("Boolean", inst.c, inst, [m.vr("failed")], 1)
        when = "after" if st == OK and failed[0] == 1 else "before"
        detail = f"order {order}, power failure {how} (decay {decay:g} s)"
        return f"low-pass {'on' if lowpass else 'off'}, {when} the power failure; {detail}"

    def prepare_any(self, inst: Instance) -> str | None:
        """Another model: its defaults, a few steps of its default step size."""
        if not self.initialize(inst):
            return None
        for _ in range(self.rng.randint(1, 10)):
            self.do_step(inst, inst.t, self.model.step_size)
        return "defaults"

    def case(self, case: int):
        rng = self.rng
        inst = self.instantiate()
        if inst is None:
            return
        kind = self.prepare(inst)
        if kind is None:
            return
        state = self.get_state(inst)
        blob = self.serialize(inst, state) if state is not None else None
        if blob is None:
            return
        mutated, desc = mutate_state(rng, blob)
        what = f"{kind}, t={inst.t:.3g}: " + "; ".join(desc)
        files = {f"state_{case}.bin": mutated, f"state_{case}.orig.bin": blob}
        self.start_case(case, what, files, kind=kind.partition(";")[0])
        target = inst if rng.random() < 0.6 else self.instantiate()
        if target is None:
            return
        restored = self.deserialize(target, mutated, len(mutated), f"mutated bytes[{len(mutated)}]")
        if restored is not None and self.set_state(target, restored) == OK:
            self.step_a_few(target, 3)


# --------------------------------------------------------------------------------------------
# Mode "mutate-rotor"
# --------------------------------------------------------------------------------------------

SIZE_KEYS = ("max_element_length", "length", "start", "end", "position", "outer_diameter")
NUMBER_BOMBS = (0, -1.0, 1e-300, 1e300, -1e300, 1e-5, 1e9, 10**30, "NaN", "Infinity", NAN, INF)
NEST = "@NEST@"  # replaced by 100000 nested arrays in the written file


def json_paths(doc, path=()):
    """Every (path, value) of a JSON document, the root first."""
    yield path, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(doc, list):
        for k, v in enumerate(doc):
            yield from json_paths(v, path + (k,))


def json_set(doc, path, value):
    """`doc` with the value at `path` replaced (the root: `value` itself)."""
    if not path:
        return value
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def show_path(path) -> str:
    return ".".join(map(str, path)) or "the root"


def mutate_rotor(rng: random.Random, text: str) -> tuple[bytes, list[str]]:
    """1 to 3 JSON-aware mutations of a rotor file, or (a quarter of the cases) raw byte
    mutations; returns the bytes and what was done."""
    doc = json.loads(text)
    desc = []
    raw = rng.random() < 0.25
    for _ in range(0 if raw else rng.choice((1, 1, 2, 3))):
        paths = list(json_paths(doc))
        numbers = [
            (p, v) for p, v in paths if isinstance(v, (int, float)) and not isinstance(v, bool)
        ]
        sized = [(p, v) for p, v in numbers if p and p[-1] in SIZE_KEYS]
        dicts = [(p, v) for p, v in paths if isinstance(v, dict)]
        lists = [(p, v) for p, v in paths if isinstance(v, list) and v]
        op = rng.choices(
            ("number", "delete", "unknown", "duplicate", "huge", "type", "nest"),
            (40, 12, 8, 12, 8, 12, 3),
        )[0]
        if op == "number" and numbers:
            p, v = rng.choice(sized if sized and rng.random() < 0.5 else numbers)
            new = rng.choice(NUMBER_BOMBS + (-v, v * 1e6, v * 1e-6))
            doc = json_set(doc, p, new)
            desc.append(f"{show_path(p)}: {v!r} -> {new!r}")
        elif op == "delete" and len(paths) > 1:
            p, _ = rng.choice(paths[1:])
            parent = doc
            for k in p[:-1]:
                parent = parent[k]
            del parent[p[-1]]
            desc.append(f"deleted {show_path(p)}")
        elif op == "unknown" and dicts:
            p, d = rng.choice(dicts)
            d["fuzz_unknown_key"] = rng.choice((1, "x", [1, 2], {"a": None}))
            desc.append(f"an unknown key in {show_path(p)}")
        elif op in ("duplicate", "huge") and lists:
            p, v = rng.choice(lists)
            if op == "duplicate":
                new = v * rng.choice((10, 100, 1000))
            else:
                new = [v[0]] * rng.choice((257, 1000, 100000))
            doc = json_set(doc, p, new)
            desc.append(f"{show_path(p)}: {len(v)} -> {len(new)} entries")
            break  # the entries are shared: no more mutations, and none of a huge document
        elif op == "nest":
            p, _ = rng.choice(paths)
            doc = json_set(doc, p, NEST)
            desc.append(f"{show_path(p)}: 100000 nested arrays")
        else:
            p, v = rng.choice(paths)
            new = rng.choice(([], {}, "text", 1, None, True, [None]))
            doc = json_set(doc, p, new)
            desc.append(f"{show_path(p)}: {type(v).__name__} -> {new!r}")
    data = json.dumps(doc, indent=1).encode()
    data = data.replace(json.dumps(NEST).encode(), b"[" * 100000 + b"]" * 100000, 1)
    if not raw:
        return data, desc
    data = bytearray(data)
    for _ in range(rng.choice((1, 2, 4, 16))):
        op = rng.choice(("bitflip", "byte", "insert", "truncate"))
        off = rng.randrange(len(data))
        if op == "bitflip":
            data[off] ^= 1 << rng.randrange(8)
        elif op == "byte":
            data[off] = rng.choice(
                (0, 0xFF, 0x80, ord("9"), ord("-"), ord("["), rng.randrange(256))
            )
        elif op == "insert":
            data[off:off] = rng.choice((b"\x00", b"\xef\xbb\xbf", b"1e999", b"-", b"9" * 400))
        else:
            del data[max(off, 1) :]
        desc.append(f"raw {op} @{off}")
    return bytes(data), desc


class RotorMutator(Mutator):
    """A mutated rotor file as rotor.file: initialization, the calculated parameters read in
    initialization mode, a few steps."""

    def case(self, case: int):
        source = self.rng.choice(self.model.rotor_files)
        data, desc = mutate_rotor(self.rng, (self.model.resources / source).read_text())
        path = self.work / f"rotor_{case}.json"
        what = f"{source} ({len(data)} bytes): " + "; ".join(desc)
        self.start_case(case, what, {path.name: data}, kind=source)
        inst = self.instantiate()
        if inst is None:
            return
        self.set_named(inst, "rotor.file", str(path).encode())
        if self.enter_initialization(inst) == OK:
            inst.mode = "init"
            calc = [v.vr for v in self.model.variables if v.causality == "calculatedParameter"]
            self.get_values(self.real, inst.c, inst, calc, len(calc))
            if self.simple(self.fn("ExitInitializationMode"), inst) == OK:
                inst.mode = "step"
                self.step_a_few(inst, 3)


# --------------------------------------------------------------------------------------------
# Parent side: children, timeouts, aggregation, report
# --------------------------------------------------------------------------------------------

MAX_PARTS = 20  # children of one call sequence (continuations after crashes and hangs)


@dataclass
class ChildResult:
    child: str  # "K", or "K.P" for the P-th continuation of child K after a crash or hang
    outcome: str = "ok"  # ok, crash, hang
    detail: str = ""
    calls: list[dict] = field(default_factory=list)
    violations: list[dict] = field(default_factory=list)
    case: dict | None = None  # mutate modes: the case being run last
    kinds: Counter = field(default_factory=Counter)  # mutate modes: the kinds of input made
    stderr: str = ""

    @property
    def pending(self) -> dict | None:
        """The call that did not return (hang or crash)."""
        return self.calls[-1] if self.calls and "status" not in self.calls[-1] else None


def child_main(spec: dict):
    limit = spec["memory_limit"] << 20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    mode = {"calls": CallFuzzer, "mutate-state": StateMutator, "mutate-rotor": RotorMutator}
    cls = mode[spec["mode"]]
    if cls is CallFuzzer:
        cls = CallFuzzer3 if spec["fmi3"] else CallFuzzer2
    else:  # the mode with the FMI version's API
        api = Fmi3 if spec["fmi3"] else Fmi2
        cls = type(cls.__name__ + api.prefix[-1], (cls, api), {})
    cls(spec).run()
    print(json.dumps({"ev": "done"}), flush=True)


def run_child(spec: dict, timeout: float) -> ChildResult:
    """Runs one child; kills it when one call (or its start) takes longer than `timeout`."""
    res = ChildResult(spec["child"])
    err_path = Path(spec["work"]) / f"child_{spec['child']}.stderr"
    with open(err_path, "wb") as err:
        proc = subprocess.Popen(
            [sys.executable, str(Path(__file__).resolve()), "--child", json.dumps(spec)],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=err,
        )
    fd = proc.stdout.fileno()
    sel = selectors.DefaultSelector()
    sel.register(fd, selectors.EVENT_READ)
    buf, done, last = b"", False, time.monotonic()
    while True:
        remaining = timeout - (time.monotonic() - last)
        if remaining <= 0:
            proc.kill()
            res.outcome = "hang"
            p = res.pending
            res.detail = f"{p['fn'] + '(' + p['args'] + ')' if p else 'start-up'} did not return"
            res.detail += f" within {timeout:g} s"
            break
        if not sel.select(remaining):
            continue
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            break
        last = time.monotonic()
        *lines, buf = (buf + chunk).split(b"\n")
        for line in lines:
            try:
                rec = json.loads(line)
            except ValueError:
                continue  # not ours (something else wrote to stdout)
            ev = rec.pop("ev")
            if ev == "call":
                res.calls.append({**rec, "case": res.case["case"]} if res.case else rec)
            elif ev == "ret":
                res.calls[-1].update(status=rec["status"], dt=rec["dt"], log=rec["log"])
            elif ev == "violation":
                res.violations.append({**rec, "case": res.case})
            elif ev == "case":
                res.case = rec
                if rec.get("kind"):
                    res.kinds[rec["kind"]] += 1
            done = done or ev == "done"
    sel.close()
    proc.stdout.close()
    rc = proc.wait()
    err = err_path.read_text(errors="replace").strip()
    res.stderr = err if len(err) <= 1600 else f"{err[:800]}\n[...]\n{err[-800:]}"
    if res.outcome != "hang" and not done:
        res.outcome = "crash"
        how = f"signal {signal.Signals(-rc).name}" if rc < 0 else f"exit code {rc}"
        p = res.pending
        res.detail = f"{how} in {p['fn']}({p['args']})" if p else f"{how} outside an FMI call"
    return res


def run_sequence(spec: dict, timeout: float) -> list[ChildResult]:
    """One child and, after a crash or a hang, its continuations (K.1, K.2, …): in mode calls
    until its budget of calls is spent, in the mutate modes with the cases after the one that
    failed."""
    results = []
    for part in range(MAX_PARTS if spec["mode"] == "calls" else len(spec["cases"])):
        child = spec["child"] if part == 0 else f"{spec['child']}.{part}"
        res = run_child({**spec, "child": child}, timeout)
        results.append(res)
        if res.outcome == "ok":
            break
        if spec["mode"] == "calls":
            spec = {**spec, "calls": spec["calls"] - max(len(res.calls), 1)}
            more = spec["calls"] > 0
        else:
            cases = spec["cases"]
            failed = res.case["case"] if res.case else cases[0]
            spec = {**spec, "cases": cases[cases.index(failed) + 1 :]}
            more = bool(spec["cases"])
        if not more:
            break
        spec["self_test"] = None
    return results


def call_text(c: dict) -> str:
    s = f"#{c['i']} {c['fn']}({c['args']})"
    if "status" not in c:
        return s + " -> (no return)"
    s += f" -> {c['status']}"
    return s + (f"   log: {c['log'][:160]}" if c.get("log") else "")


def findings_of(res: ChildResult, mode: str, seed: int, reproduce: str) -> list[dict]:
    """The findings of one child. `reproduce`: the command line that replays, without the
    child (mode calls) or case (mutate modes) it ends with."""

    def common(case: dict | None) -> dict:
        f = {"mode": mode, "seed": seed, "child": res.child}
        if case is None:
            return {**f, "reproduce": reproduce + res.child}
        return {
            **f,
            "case": case["case"],
            "input": case["what"],
            "files": case["files"],
            "reproduce": reproduce + str(case["case"]),
        }

    out = []
    if res.outcome != "ok":
        p = res.pending
        out.append(
            {
                **common(res.case),
                "kind": res.outcome,
                "function": p["fn"] if p else None,
                "call": f"{p['fn']}({p['args']})" if p else None,
                "detail": res.detail,
                "last_calls": [call_text(c) for c in res.calls[-12:]],
                "stderr": res.stderr,
            }
        )
    by_number = {c["i"]: c for c in res.calls}
    for v in res.violations:
        c = by_number.get(v["i"])
        out.append(
            {
                **common(v["case"]),
                "kind": "violation",
                "function": v["fn"],
                "call": call_text(c) if c else None,
                "detail": v["what"],
                "last_calls": [call_text(x) for x in res.calls if v["i"] - 8 <= x["i"] <= v["i"]],
            }
        )
    return out


def signature(f: dict) -> tuple:
    """Findings with the same signature count as one problem in the text report: kind,
    function, and the violation's message or the first stderr line, without numbers."""

    def strip(text: str) -> str:
        return re.sub(r"'[^']*'|\[[^\]]*\]|[-+]?\d[\d.e+-]*", "#", text)

    first_err = (f.get("stderr") or "").partition("\n")[0]
    detail = f["detail"] if f["kind"] == "violation" else first_err
    return f["kind"], f["function"], strip(detail)


class UsageError(Exception):
    """A run that cannot start (exit status 2, the message on one line)."""


def run(args: argparse.Namespace) -> dict:
    fmu = Path(args.fmu).resolve()
    if not fmu.is_file():
        raise UsageError(f"{args.fmu} does not exist: build it with ./scripts/build_fmu.sh")
    tmp = Path(tempfile.mkdtemp(prefix="rotordrop-fuzz-work-"))
    try:
        model = unpack_fmu(fmu, tmp / "fmu")
        if args.mode == "mutate-rotor" and not (model.has("rotor.file") and model.rotor_files):
            raise UsageError(
                f"--mode mutate-rotor needs an FMU with a rotor.file parameter and rotor files "
                f"in its resources; {fmu.name} has none (use --mode calls or mutate-state)"
            )
        work = tmp / "work"
        work.mkdir()
        common = {
            "mode": args.mode,
            "seed": args.seed,
            "fmu_dir": str(tmp / "fmu"),
            "work": str(work),
            "memory_limit": args.memory_limit,
            "self_test": None,
            "fmi3": model.fmi3,
        }
        k, m = args.calls_per_instance, args.cases_per_child
        if args.replay is not None:
            what = {"calls": k} if args.mode == "calls" else {"cases": [int(args.replay)]}
            specs = [{**common, "child": args.replay, **what}]
        elif args.mode == "calls":
            budgets = [min(k, args.calls - i) for i in range(0, args.calls, k)]
            specs = [{**common, "child": str(i), "calls": b} for i, b in enumerate(budgets)]
        else:
            specs = [
                {**common, "child": str(i // m), "cases": list(range(i, min(i + m, args.cases)))}
                for i in range(0, args.cases, m)
            ]
        specs[0]["self_test"] = args.self_test
        t0 = time.monotonic()
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            runs = list(pool.map(lambda s: run_sequence(s, args.timeout), specs))
        wall = time.monotonic() - t0
        results = [r for rs in runs for r in rs]
        reproduce = f"scripts/fuzz_fmu.py --fmu {fmu} --mode {args.mode} --seed {args.seed} "
        if args.mode == "calls":
            reproduce += f"--calls-per-instance {k} "
        reproduce += f"--timeout {args.timeout:g} --replay "
        findings = [f for r in results for f in findings_of(r, args.mode, args.seed, reproduce)]
        artifacts = None
        if any(f.get("files") for f in findings):
            artifacts = Path(args.artifacts or tempfile.mkdtemp(prefix="rotordrop-fuzz-"))
            artifacts.mkdir(parents=True, exist_ok=True)
            for f in findings:
                for name in f.get("files", []):
                    shutil.copy(work / name, artifacts / name)
                f["files"] = [str(artifacts / name) for name in f.get("files", [])]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    counts: dict[str, Counter] = {}
    slowest: dict[str, dict] = {}
    slow = []
    for r in results:
        for c in r.calls:
            counts.setdefault(c["fn"], Counter())[c.get("status", "(no return)")] += 1
            dt = c.get("dt", 0.0)
            where = {"child": r.child, **({"case": c["case"]} if "case" in c else {})}
            timed = {"dt": dt, "call": call_text(c), **where}
            if dt >= slowest.get(c["fn"], {}).get("dt", 0.0):
                slowest[c["fn"]] = timed
            if dt > args.slow:
                slow.append(timed)
    n_calls = sum(len(r.calls) for r in results)
    report = {
        "fmu": str(fmu),
        "mode": args.mode,
        "seed": args.seed,
        "children": len(results),
        "calls": n_calls,
        "wall_seconds": round(wall, 2),
        "jobs": args.jobs,
        "timeout": args.timeout,
        "crashes": sum(r.outcome == "crash" for r in results),
        "hangs": sum(r.outcome == "hang" for r in results),
        "violations": sum(len(r.violations) for r in results),
        "status_counts": {fn: dict(c) for fn, c in sorted(counts.items())},
        "slowest": dict(sorted(slowest.items())),
        "slow_calls": sorted(slow, key=lambda x: -x["dt"]),
        "findings": findings,
        "artifacts": str(artifacts) if artifacts else None,
    }
    if args.mode != "calls":
        report["case_kinds"] = dict(sorted(sum((r.kinds for r in results), Counter()).items()))
    if args.replay is not None:
        report["call_log"] = [call_text(c) for r in results for c in r.calls]
    return report


def print_report(rep: dict):
    print(
        f"fuzz_fmu {rep['mode']}: seed {rep['seed']}, {rep['children']} children, "
        f"{rep['calls']} calls in {rep['wall_seconds']} s ({rep['jobs']} jobs): "
        f"{rep['crashes']} crashes, {rep['hangs']} hangs, {rep['violations']} violations"
    )
    if rep.get("case_kinds"):
        print("\ncases per kind of input:")
        for kind, n in rep["case_kinds"].items():
            print(f"  {n:6d}  {kind}")
    print("\nstatus counts per function [slowest call]:")
    for fn, c in rep["status_counts"].items():
        counts = ", ".join(f"{k} {v}" for k, v in sorted(c.items()))
        print(f"  {fn:30s} {counts}  [{rep['slowest'][fn]['dt'] * 1e3:.1f} ms]")
    if "call_log" in rep:
        print("\ncall log:")
        for line in rep["call_log"]:
            print("  " + line)
    groups: dict[tuple, list[dict]] = {}
    for f in rep["findings"]:
        groups.setdefault(signature(f), []).append(f)
    if groups:
        print(f"\n{len(rep['findings'])} findings, {len(groups)} distinct:")
    for n, fs in enumerate(groups.values(), 1):
        f = fs[0]
        print(f"\n[{n}] {f['kind'].upper()}: {f['detail']}")
        print(f"    child {f['child']}, {len(fs)} occurrence(s)")
        for o in fs[1:9]:
            what = f"case {o['case']}: {o['input']}" if "case" in o else o["call"] or o["detail"]
            print(f"    also child {o['child']}: {what[:200]}")
        if "case" in f:
            print(f"    case {f['case']}: {f['input']}")
        for path in f.get("files", []):
            print(f"    input: {path}")
        if f.get("stderr"):
            print("    stderr: " + f["stderr"].replace("\n", "\n            "))
        print("    last calls:")
        for line in f["last_calls"]:
            print("      " + line)
        print(f"    reproduce: {f['reproduce']}")
    if rep["slow_calls"]:
        print(f"\n{len(rep['slow_calls'])} calls took longer than --slow (not a failure):")
        for c in rep["slow_calls"][:10]:
            case = f", case {c['case']}" if "case" in c else ""
            print(f"  {c['dt']:.2f} s  child {c['child']}{case}: {c['call'][:200]}")
    if rep["artifacts"]:
        print(f"\ninputs of the failed cases kept in {rep['artifacts']}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU (default: %(default)s)")
    ap.add_argument("--mode", choices=MODES, default="calls", help="default: %(default)s")
    ap.add_argument("--calls", type=int, default=3000, help="calls in all (mode calls)")
    ap.add_argument("--calls-per-instance", type=int, default=200, help="calls per child")
    ap.add_argument("--cases", type=int, default=200, help="mutated inputs (mutate modes)")
    ap.add_argument("--cases-per-child", type=int, default=25, help="cases per child")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds one FMI call may take")
    ap.add_argument("--slow", type=float, default=1.0, help="list calls slower than this [s]")
    ap.add_argument(
        "--jobs", type=int, default=min(2, os.cpu_count() or 1), help="children at once"
    )
    ap.add_argument("--memory-limit", type=int, default=4096, help="children's RLIMIT_AS [MiB]")
    ap.add_argument(
        "--replay", metavar="K", help="run only child K (or K.P), or case K, print its calls"
    )
    ap.add_argument("--artifacts", help="folder for the inputs of failed mutation cases")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    ap.add_argument("--self-test", choices=("crash", "hang", "violation"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child_main(json.loads(args.child))
        return 0
    sizes = (args.calls, args.calls_per_instance, args.cases, args.cases_per_child, args.jobs)
    if min(sizes) < 1 or args.timeout <= 0:
        ap.error("the sizes, --jobs and --timeout must be positive")
    try:
        rep = run(args)
    except UsageError as e:
        print(f"fuzz_fmu: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(rep, indent=1))
    else:
        print_report(rep)
    return 1 if rep["crashes"] or rep["hangs"] or rep["violations"] else 0


if __name__ == "__main__":
    sys.exit(main())

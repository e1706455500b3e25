#!/usr/bin/env python3
"""Hostile-input fuzzers for the raw FMI 2.0 C API of RotorDrop.fmu (the default) and
AmbController.fmu (issue 12, item 7).

The FMU is unzipped into a temporary folder and its ``binaries/linux64/<modelIdentifier>.so`` is
driven through ctypes, not through fmpy's wrappers (which hide raw statuses). The work runs in child
processes (this script re-executed with a hidden ``--child`` option, ``--jobs`` at a time) under
an address-space limit, so that a crash of the library (a signal, e.g. SIGABRT from a failed
allocation), a hang or a memory bomb is caught and reported with what reproduces it. After a
crash or a hang the rest of that child's work continues in a new child ("K.1", "K.2", ...).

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

Usage::

    .venv/bin/python scripts/fuzz_fmu.py                          # 3000 calls, seed 1
    .venv/bin/python scripts/fuzz_fmu.py --calls 100000 --seed 7  # the release soak
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-state --cases 2000
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-rotor --cases 1000 --json
    .venv/bin/python scripts/fuzz_fmu.py --fmu target/fmu/AmbController.fmu --calls 100000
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

Cost, measured on 2 cores with an FMU that has no findings (commit 354aff8): the default run
(3000 calls) takes about 1.5 s; the release soak ``--calls 100000`` about 45 s; ``--mode
mutate-state --cases 1000`` about 30 s and ``--mode mutate-rotor --cases 1000`` about 20 s. For
a release, run all three (about 2 minutes). On AmbController.fmu (commit c408901), ``--calls
100000`` takes about 65 s and ``--mode mutate-state --cases 1000`` about 4 s. Each hang adds
``--timeout`` (default 10 s: one call may take that long before its child is killed and the
call reported as hung); a slow call that returns adds its own time. ``--memory-limit`` (default
4096 MiB) is the children's RLIMIT_AS, so that an allocation bomb fails fast instead of
swapping.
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
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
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


@dataclass
class Variable:
    name: str
    vr: int
    kind: str  # Real, Integer, Enumeration, Boolean, String
    causality: str
    unit: str = ""
    start: object = None
    min: float | None = None
    max: float | None = None
    items: tuple[int, ...] = ()

    @property
    def access(self) -> str:
        """The fmi2Get/Set family that reads it (an Enumeration is read as Integer)."""
        return "Integer" if self.kind == "Enumeration" else self.kind

    @property
    def settable(self) -> bool:
        return self.causality in ("parameter", "input")


class Model:
    """What the fuzzers need from an unpacked FMU: the model description and the library."""

    def __init__(self, fmu_dir: Path):
        root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
        self.guid = root.get("guid").encode()
        cs = root.find("CoSimulation")
        self.library_path = fmu_dir / "binaries" / "linux64" / f"{cs.get('modelIdentifier')}.so"
        self.resources = fmu_dir / "resources"
        self.categories = {c.get("name") for c in root.iter("Category")}
        items = {
            t.get("name"): tuple(int(i.get("value")) for i in t.iter("Item"))
            for t in root.iter("SimpleType")
        }
        self.variables: list[Variable] = []
        for sv in root.find("ModelVariables"):
            e = sv[0]
            v = Variable(sv.get("name"), int(sv.get("valueReference")), e.tag, sv.get("causality"))
            v.unit = e.get("unit", "")
            conv = float if e.tag == "Real" else int
            if e.get("start") is not None:
                if e.tag == "Boolean":
                    v.start = int(e.get("start") == "true")
                elif e.tag == "String":
                    v.start = e.get("start")
                else:
                    v.start = conv(e.get("start"))
            v.min = conv(e.get("min")) if e.get("min") is not None else None
            v.max = conv(e.get("max")) if e.get("max") is not None else None
            v.items = items.get(e.get("declaredType"), ())
            self.variables.append(v)
        self.by_name = {v.name: v for v in self.variables}
        self.by_access = {
            a: [v for v in self.variables if v.access == a]
            for a in ("Real", "Integer", "Boolean", "String")
        }
        used = {v.vr for v in self.variables}
        self.unknown_vrs = [max(used) + 1, 999, 65535, 2**31, 2**32 - 1]
        self.rotor_files = sorted(p.name for p in self.resources.glob("*.json"))
        experiment = root.find("DefaultExperiment")
        step = experiment.get("stepSize") if experiment is not None else None
        self.step_size = float(step) if step else 1e-3

    def has(self, *names: str) -> bool:
        """Whether the model has all these variables (most hostile values are per model)."""
        return all(n in self.by_name for n in names)

    def vr(self, name: str) -> int:
        return self.by_name[name].vr

    def load(self) -> ctypes.CDLL:
        lib = ctypes.CDLL(str(self.library_path))
        for name, (restype, argtypes) in SIGNATURES.items():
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
}
HOT_REAL = (
    "solver.step", "solver.tolerance", "drop.time", "speed.initial", "contact.stiffness",
    "samplePeriod", "currentLimit", "actuator.biasCurrent", "lowpass.frequency",
    "powerFail.time", "powerFail.decayTime", "derivativeFilter", "actuator.ki", "kd",
)
HOT_INTEGER = ("modes.flexible", "solver.method", "solver.maxStepsPerCall", "derivative.order")
# fmt: on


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
    c_size_t: 0x5A5A,
}


def array(ctype, values):
    return (ctype * len(values))(*values)


def out_array(ctype, n: int, text: str) -> Shown:
    """An output array of n elements and GUARD more, all set to the sentinel of `ctype`."""
    return Shown(array(ctype, [SENTINELS[ctype]] * (n + GUARD)), f"{text}[{n}]")


# --------------------------------------------------------------------------------------------
# Child side: one fuzz case in its own process
# --------------------------------------------------------------------------------------------

ENV_TOKEN = 0x5EED  # componentEnvironment: the logger must get it back unchanged
CTYPES = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_char_p}


class Instance:
    """The fuzzer's belief about one live instance."""

    def __init__(self, ptr: int, label: str, logger: bool):
        self.ptr = ptr
        self.label = label
        self.logger = logger  # was given a logger callback
        self.mode = "instantiated"  # instantiated init step failed terminated fatal ?
        self.t = 0.0
        self.start = 0.0
        self.stop: float | None = None
        # Statuses whose log category is known to be on; the fuzzer's own fmi2SetDebugLogging
        # calls that may switch one off remove it.
        self.trusted = set(STATUS_CATEGORY) if logger else set()

    @property
    def c(self) -> Shown:
        return Shown(self.ptr, self.label)

    def reset(self):
        self.mode, self.t, self.start, self.stop = "instantiated", 0.0, 0.0, None


@dataclass
class FmuState:
    """A live FMU state and what the fuzzer knows of it (mode and time when taken)."""

    ptr: int
    label: str
    mode: str
    t: float

    @property
    def s(self) -> Shown:
        return Shown(self.ptr, self.label)


@dataclass
class Blob:
    """A serialized state and the mode and time of the state it came from."""

    data: bytes
    mode: str
    t: float


class Child:
    """Runs FMI calls, writes each one to stdout (a JSON line) before and after it, and checks
    the invariants. The parent reads the lines: a call without an answer is the one that hung
    or crashed."""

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
        self.labels: dict[int, str] = {}  # live handles as the call log shows them
        self.serial = itertools.count(1)
        self.instances: list[Instance] = []
        self.states: list[FmuState] = []
        self.blobs: list[Blob] = []
        self.foreign = ctypes.create_string_buffer(1 << 16)  # zeros: no instance, no state
        self.logger = LOGGER(self._log)
        libc = ctypes.CDLL(None)
        self.calloc = ctypes.cast(libc.calloc, ALLOCATE)
        self.free = ctypes.cast(libc.free, FREE)
        self.emit(ev="ready")

    # ---- protocol and invariants

    def emit(self, **record):
        sys.stdout.write(json.dumps(record) + "\n")
        sys.stdout.flush()

    def violation(self, fn: str, what: str):
        self.violations += 1
        self.emit(ev="violation", i=self.n, fn=fn, what=what)

    def _log(self, env, name, status, category, format_, message):
        cat = category.decode(errors="replace") if category is not None else None
        text = message.decode(errors="replace") if message is not None else None
        self.messages.append(f"[{cat}] {text}")
        if env != ENV_TOKEN:
            self.log_problems.append(f"logger got componentEnvironment {env}, not {ENV_TOKEN}")
        if not 0 <= status <= 5:
            self.log_problems.append(f"logger got status {status}")
        if cat not in self.model.categories:
            self.log_problems.append(f"logger got undeclared category {cat!r}")
        if format_ != b"%s":
            self.log_problems.append(f"logger got format {format_!r}, not '%s'")
        if text is None:
            self.log_problems.append("logger got a NULL message")

    def callbacks(self, logger=True) -> CallbackFunctions:
        return CallbackFunctions(
            self.logger if logger else LOGGER(), self.calloc, self.free, STEP_FINISHED(), ENV_TOKEN
        )

    @property
    def foreign_ptr(self) -> Shown:
        return Shown(ctypes.addressof(self.foreign), "foreign")

    def call(self, fn: str, *args, inst: Instance | None = None):
        """Calls `fn` with `args` (raw ctypes values or `Shown`). `inst`: the live instance
        the call is on (None: NULL, foreign or no instance), whose non-OK statuses must come
        with a log line. Returns the raw result."""
        self.n += 1
        self.messages, self.log_problems = [], []
        self.emit(ev="call", i=self.n, fn=fn, args=", ".join(fmt(a) for a in args))
        t0 = time.perf_counter()
        result = getattr(self.lib, fn)(*[a.value if isinstance(a, Shown) else a for a in args])
        dt = time.perf_counter() - t0
        restype = SIGNATURES[fn][0]
        if restype is STATUS:
            status = STATUS_NAMES[result] if 0 <= result <= 5 else f"invalid {result}"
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
            if not 0 <= result <= 5:
                self.violation(fn, f"returned {result}, not an fmi2Status")
            elif result != OK and inst is not None and result in inst.trusted:
                if not self.messages:
                    self.violation(fn, f"returned fmi2{STATUS_NAMES[result]} without a log line")
        return result

    def check_guard(self, fn: str, out: Shown, n: int):
        """An output array of `out_array` must be untouched after its first n elements."""
        if any(x != SENTINELS[out.value._type_] for x in out.value[n:]):
            self.violation(fn, f"wrote past the {n} elements it was given")

    def label(self, ptr: int, prefix: str) -> str:
        """The call log's name of a live handle ("c3": an instance, "s4": a state)."""
        if ptr not in self.labels:
            self.labels[ptr] = f"{prefix}{next(self.serial)}"
        return self.labels[ptr]

    def new_state(self, ptr: int, mode: str, t: float) -> FmuState:
        label = self.label(ptr, "s")
        state = FmuState(ptr, label, mode, t)
        self.states = [s for s in self.states if s.ptr != ptr] + [state]
        return state

    # ---- building blocks shared by the modes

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
        if not ptr:
            if gave_logger and not self.messages:
                self.violation("fmi2Instantiate", "returned NULL without a log line")
            return None
        inst = Instance(ptr, self.label(ptr, "c"), gave_logger)
        self.instances.append(inst)
        return inst

    def free_instance(self, inst: Instance):
        self.call("fmi2FreeInstance", inst.c)
        self.instances.remove(inst)
        del self.labels[inst.ptr]  # the address may come back for a new instance

    def set_values(self, inst: Instance, access: str, pairs: list[tuple[int, object]]) -> int:
        vrs, values = [vr for vr, _ in pairs], [x for _, x in pairs]
        return self.call(
            f"fmi2Set{access}",
            inst.c,
            array(c_uint, vrs),
            len(pairs),
            array(CTYPES[access], values),
            inst=inst,
        )

    def get_values(self, access: str, c: Shown | None, inst, vrs, n: int, null_values=False):
        """fmi2Get<access> of `vrs` (None: NULL) with n passed; checks the output guard, and
        on fmi2OK the values (finite Reals, Booleans 0 or 1, no NULL string). Returns (status,
        values)."""
        ctype = CTYPES[access]
        fn = f"fmi2Get{access}"
        out = None if null_values else out_array(ctype, n, access)
        vr_arr = None if vrs is None else array(c_uint, vrs)
        status = self.call(fn, c, vr_arr, n, out, inst=inst)
        if out is None:
            return status, []
        self.check_guard(fn, out, n)
        values = list(out.value[:n])
        if status == OK:
            if access == "Real" and not all(map(math.isfinite, values)):
                bad = [(vr, x) for vr, x in zip(vrs or [], values) if not math.isfinite(x)]
                self.violation(fn, f"returned fmi2OK with non-finite values {bad[:4]}")
            if access == "Boolean" and any(x not in (0, 1) for x in values):
                self.violation(fn, f"returned fmi2OK with Booleans {values[:8]}")
            if access == "String" and None in values:
                self.violation(fn, "returned fmi2OK with a NULL string")
        return status, values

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

    def sync_time(self, inst: Instance):
        """Asks the FMU for its time after a call that may have moved it."""
        if inst.mode in ("step", "failed", "terminated", "?"):
            t = self.last_successful_time(inst)
            if t is not None:
                inst.t = t

    def get_state(self, inst: Instance, reuse: FmuState | None = None) -> FmuState | None:
        """fmi2GetFMUstate into a new slot, or into `reuse` (which the FMU may overwrite)."""
        slot = c_void_p(reuse.ptr if reuse else None)
        text = f"&{reuse.label}" if reuse else "&(NULL)"
        status = self.call("fmi2GetFMUstate", inst.c, Shown(ctypes.byref(slot), text), inst=inst)
        if reuse is not None and slot.value != reuse.ptr:
            self.states.remove(reuse)  # replaced: the old pointer is no longer known to live
        if status != OK or not slot.value:
            return None
        return self.new_state(slot.value, inst.mode, inst.t)

    def serialize(self, inst: Instance, state: FmuState, short=0) -> bytes | None:
        """fmi2SerializedFMUstateSize, then fmi2SerializeFMUstate into a buffer `short` bytes
        smaller than that size (which must be refused)."""
        size = out_array(c_size_t, 1, "&size")
        st = self.call("fmi2SerializedFMUstateSize", inst.c, state.s, size, inst=inst)
        self.check_guard("fmi2SerializedFMUstateSize", size, 1)
        if st != OK:
            return None
        need = size.value[0]
        if not 0 < need < 1 << 30:
            self.violation("fmi2SerializedFMUstateSize", f"returned fmi2OK with size {need}")
            return None
        n = need - short
        buf = out_array(ctypes.c_ubyte, n, "byte")
        st = self.call("fmi2SerializeFMUstate", inst.c, state.s, buf, n, inst=inst)
        self.check_guard("fmi2SerializeFMUstate", buf, n)
        if st != OK:
            return None
        if short:
            self.violation("fmi2SerializeFMUstate", f"returned fmi2OK for {n} < {need} bytes")
            return None
        data = bytes(buf.value[:n])
        self.blobs.append(Blob(data, state.mode, state.t))
        return data

    def deserialize(
        self, inst, data: bytes | None, size: int, text: str, mode="?", t=NAN, c=None
    ) -> FmuState | None:
        """fmi2DeSerializeFMUstate of `data` (None: NULL) with `size` passed (≤ len(data))."""
        slot = c_void_p(None)
        buf = None if data is None else ctypes.create_string_buffer(data, len(data))
        c = inst.c if c is None else c
        st = self.call(
            "fmi2DeSerializeFMUstate",
            c,
            Shown(buf, text),
            size,
            Shown(ctypes.byref(slot), "&s"),
            inst=inst,
        )
        if st != OK or not slot.value:
            return None
        return self.new_state(slot.value, mode, t)

    def set_state(self, inst: Instance, state: FmuState) -> int:
        st = self.call("fmi2SetFMUstate", inst.c, state.s, inst=inst)
        if st == OK:
            inst.mode, inst.t = state.mode, state.t
            self.sync_time(inst)
        return st

    def free_state(self, inst: Instance, state: FmuState) -> int:
        slot = c_void_p(state.ptr)
        st = self.call(
            "fmi2FreeFMUstate", inst.c, Shown(ctypes.byref(slot), f"&{state.label}"), inst=inst
        )
        if st == OK:
            self.states.remove(state)
            del self.labels[state.ptr]  # the address may come back
        return st

    def do_step(self, inst: Instance, t: float, h: float, no_prior=0) -> int:
        st = self.call("fmi2DoStep", inst.c, t, h, no_prior, inst=inst)
        if st == OK:
            inst.mode = "step"
            inst.t = t + h if inst.stop is None else min(t + h, inst.stop)
        elif st == FATAL:
            inst.mode = "fatal"
        else:
            inst.mode = "failed" if st == DISCARD else "?"
            self.sync_time(inst)
        return st

    def simple(self, fn: str, inst: Instance) -> int:
        return self.call(fn, inst.c, inst=inst)

    def initialize(self, inst: Instance) -> bool:
        """Setup (start 0, no stop time), enter and exit initialization; True if the instance
        is then at step complete."""
        self.call("fmi2SetupExperiment", inst.c, 0, 0.0, 0.0, 0, 0.0, inst=inst)
        if self.simple("fmi2EnterInitializationMode", inst) != OK:
            return False
        inst.mode = "init"
        if self.simple("fmi2ExitInitializationMode", inst) != OK:
            inst.mode = "?"
            return False
        inst.mode = "step"
        return True

    def outputs(self) -> list[int]:
        return [v.vr for v in self.model.by_access["Real"] if v.causality == "output"]

    def step_a_few(self, inst: Instance, n: int, h=1e-3):
        """n steps from the FMU's own time (any status is fine), reading every Real output."""
        for _ in range(n):
            t = self.last_successful_time(inst)
            if t is None:
                return
            if self.do_step(inst, t, h) == FATAL:
                return
            outs = self.outputs()
            self.get_values("Real", inst.c, inst, outs, len(outs))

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


# --------------------------------------------------------------------------------------------
# Mode "calls": the random call-sequence fuzzer
# --------------------------------------------------------------------------------------------

# Weights of the next call by the believed mode of the current instance; with probability
# P_ANY any of the 34 functions instead.
P_ANY = 0.15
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
MAX_INSTANCES = 3


class CallFuzzer(Child):
    """Mode calls: `spec["calls"]` random calls; each function has an f_<name> method that
    draws its arguments and calls it."""

    def run(self):
        rng = self.rng
        while self.n < self.spec["calls"]:
            if self.spec["self_test"] and self.n >= 3:
                self.self_test(self.spec["self_test"])
                self.spec["self_test"] = None
            inst = self.instances[-1] if self.instances else None
            if inst is not None and inst.mode == "fatal":
                return  # fmi2Fatal: nothing more may be called
            if rng.random() < P_ANY:
                fn = rng.choice(FUNCTIONS)
            else:
                plan = PLAN[inst.mode if inst else "none"]
                fn = rng.choices(list(plan), list(plan.values()))[0]
            if fn == "fmi2Instantiate" and len(self.instances) >= MAX_INSTANCES:
                fn = "fmi2FreeInstance"
            getattr(self, "f_" + fn[4:])()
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

    def integer_value(self, v: Variable | None) -> int:
        rng = self.rng
        r = rng.random()
        if v is not None and v.name in self.hot and r < 0.3:
            return rng.choice(self.hot[v.name])
        if v is None or r > 0.75:
            return rng.choice(HOSTILE_INTEGERS)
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

    def value(self, access: str, v: Variable | None):
        """A value for a set call of `access` (v: the variable if it is of that type)."""
        if access == "Real":
            return self.real_value(v)
        if access == "Integer":
            return self.integer_value(v)
        if access == "Boolean":
            return self.rng.choice((0, 1) if self.rng.random() < 0.8 else HOSTILE_BOOLEANS)
        return self.string_value(v)

    def pick_variables(self, access: str, setting: bool) -> list[Variable | int]:
        """Variables for a get/set call of `access`: mostly of that type (settable ones when
        setting, often the HOT ones), sometimes of another type, or unknown value references
        (ints). A model without variables of that type (AmbController has no String) gets the
        others and unknown ones, and n = 0 now and then."""
        rng = self.rng
        own = self.model.by_access[access]
        settable = [v for v in own if v.settable] or own
        hot = {"Real": HOT_REAL, "Integer": HOT_INTEGER}.get(access, ()) if setting else ()
        hot = [h for h in hot if h in self.hot]  # variables of this model (and FMU version)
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

    # ---- the 34 functions

    def f_GetTypesPlatform(self):
        s = self.call("fmi2GetTypesPlatform")
        if s != b"default":
            self.violation("fmi2GetTypesPlatform", f"returned {s!r}")

    def f_GetVersion(self):
        s = self.call("fmi2GetVersion")
        if s != b"2.0":
            self.violation("fmi2GetVersion", f"returned {s!r}")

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
        st = self.call("fmi2SetDebugLogging", c, on, n, arr, inst=inst)
        if inst is not None and inst.logger and on and st == OK and not isinstance(arr, Shown):
            inst.trusted |= hits

    def f_Instantiate(self):
        rng = self.rng
        hostile = rng.random() < 0.3

        def pick(valid, odd):
            return rng.choice(odd) if hostile and rng.random() < 0.4 else valid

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
            name=pick(b"fuzz", (None, b"", ODD_BYTES, b"n" * 10000)),
            kind=pick(CO_SIMULATION, (0, 2, -1)),
            guid=pick(self.model.guid, (None, b"", b"{wrong}", self.model.guid + b" ")),
            uri=pick(rng.choice(uris).encode(), odd_uris),
            callbacks="NULL" if no_struct else self.callbacks(not (hostile and rng.random() < 0.1)),
            logging_on=rng.choice((0, 1, 2)),
        )

    def f_FreeInstance(self):
        c, inst = self.component()
        if inst is None:
            self.call("fmi2FreeInstance", c)
        else:
            self.free_instance(inst)

    def f_SetupExperiment(self):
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
        st = self.call(
            "fmi2SetupExperiment", c, tol_defined, tol, start, stop_defined, stop, inst=inst
        )
        if inst is not None and st == OK:
            inst.start, inst.t = start, start
            inst.stop = stop if stop_defined else None

    def f_EnterInitializationMode(self):
        c, inst = self.component()
        if self.call("fmi2EnterInitializationMode", c, inst=inst) == OK and inst:
            inst.mode = "init"

    def f_ExitInitializationMode(self):
        c, inst = self.component()
        st = self.call("fmi2ExitInitializationMode", c, inst=inst)
        if inst is not None:
            if st == OK:
                inst.mode, inst.t = "step", inst.start
            elif inst.mode == "init":
                inst.mode = "?"

    def f_Terminate(self):
        c, inst = self.component()
        if self.call("fmi2Terminate", c, inst=inst) == OK and inst:
            inst.mode = "terminated"

    def f_Reset(self):
        c, inst = self.component()
        if self.call("fmi2Reset", c, inst=inst) == OK and inst:
            inst.reset()

    def _get(self, access: str):
        c, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=False)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        st, values = self.get_values(access, c, inst, None if null_vr else vrs, n, null_val)
        if st == OK and access == "Integer":
            for v, x in zip(picked, values):
                if isinstance(v, Variable) and v.items and x not in v.items:
                    self.violation("fmi2GetInteger", f"'{v.name}' = {x}, not one of {v.items}")

    def f_GetReal(self):
        self._get("Real")

    def f_GetInteger(self):
        self._get("Integer")

    def f_GetBoolean(self):
        self._get("Boolean")

    def f_GetString(self):
        self._get("String")

    def _set(self, access: str):
        c, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=True)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        values = [
            self.value(access, v if isinstance(v, Variable) and v.access == access else None)
            for v in picked
        ]
        vr_arr = None if null_vr else array(c_uint, vrs)
        val_arr = None if null_val else array(CTYPES[access], values)
        self.call(f"fmi2Set{access}", c, vr_arr, n, val_arr, inst=inst)

    def f_SetReal(self):
        self._set("Real")

    def f_SetInteger(self):
        self._set("Integer")

    def f_SetBoolean(self):
        self._set("Boolean")

    def f_SetString(self):
        self._set("String")

    def f_GetFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        r = rng.random()
        if inst is not None and r < 0.85:
            reuse = rng.choice(self.states) if self.states and r < 0.2 else None
            self.get_state(inst, reuse)
        elif r < 0.93:
            self.call("fmi2GetFMUstate", c, None, inst=inst)
        else:
            slot = c_void_p(ctypes.addressof(self.foreign))
            st = self.call("fmi2GetFMUstate", c, Shown(ctypes.byref(slot), "&foreign"), inst=inst)
            if st == OK and slot.value not in (None, ctypes.addressof(self.foreign)):
                self.new_state(slot.value, inst.mode if inst else "?", NAN)

    def f_SetFMUstate(self):
        c, inst = self.component()
        s, state = self.pick_state()
        if inst is not None and state is not None:
            self.set_state(inst, state)
        else:
            self.call("fmi2SetFMUstate", c, s, inst=inst)

    def f_FreeFMUstate(self):
        c, inst = self.component()
        s, state = self.pick_state()
        if inst is not None and state is not None:
            self.free_state(inst, state)
        elif self.rng.random() < 0.5:
            self.call("fmi2FreeFMUstate", c, None, inst=inst)
        else:
            slot = c_void_p(s.value)
            self.call("fmi2FreeFMUstate", c, Shown(ctypes.byref(slot), f"&{s.text}"), inst=inst)

    def f_SerializedFMUstateSize(self):
        c, inst = self.component()
        s, _ = self.pick_state()
        size = None if self.rng.random() < 0.1 else out_array(c_size_t, 1, "&size")
        self.call("fmi2SerializedFMUstateSize", c, s, size, inst=inst)
        if size is not None:
            self.check_guard("fmi2SerializedFMUstateSize", size, 1)

    def f_SerializeFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        s, state = self.pick_state()
        if inst is not None and state is not None and rng.random() < 0.85:
            data = self.serialize(inst, state, short=rng.choice((0, 0, 0, 0, 1, 8)))
            if data is not None and rng.random() < 0.5:
                text = f"bytes[{len(data)}] (just serialized)"
                if self.deserialize(inst, data, len(data), text, state.mode, state.t) is None:
                    self.violation("fmi2DeSerializeFMUstate", "rejected a state just serialized")
        else:
            n = rng.choice((0, 16, 1 << 20))
            buf = None if rng.random() < 0.5 else out_array(ctypes.c_ubyte, n, "byte")
            self.call("fmi2SerializeFMUstate", c, s, buf, n, inst=inst)
            if buf is not None:
                self.check_guard("fmi2SerializeFMUstate", buf, n)

    def f_DeSerializeFMUstate(self):
        rng = self.rng
        c, inst = self.component()
        r = rng.random()
        if inst is None or r < 0.1:
            data = rng.randbytes(64)
            if rng.random() < 0.3:
                self.call("fmi2DeSerializeFMUstate", c, data, 64, None, inst=inst)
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
                self.deserialize(inst, blob.data, n, text, blob.mode if whole else "?", blob.t)
        elif r < 0.85:
            self.deserialize(inst, None, rng.choice((1, 2**40)), "NULL")
        else:
            data = rng.randbytes(rng.choice((0, 7, 20, 100, 2000)))
            data = data if rng.random() < 0.5 else b"RDFMUST\0" + data
            self.deserialize(inst, data, len(data), f"garbage[{len(data)}]")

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
        if inst is None:
            self.call("fmi2DoStep", c, t, h, no_prior)
        else:
            self.do_step(inst, t, h, no_prior)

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


assert all(hasattr(CallFuzzer, "f_" + f[4:]) for f in FUNCTIONS)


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
        self.set_values(inst, "Integer", [(self.model.vr("solver.method"), method)])
        if before_drop:
            self.set_values(inst, "Real", [(self.model.vr("drop.time"), 0.05)])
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
        self.set_values(inst, "String", [(self.model.vr("rotor.file"), str(path).encode())])
        self.call("fmi2SetupExperiment", inst.c, 0, 0.0, 0.0, 0, 0.0, inst=inst)
        if self.simple("fmi2EnterInitializationMode", inst) == OK:
            inst.mode = "init"
            calc = [v.vr for v in self.model.variables if v.causality == "calculatedParameter"]
            self.get_values("Real", inst.c, inst, calc, len(calc))
            if self.simple("fmi2ExitInitializationMode", inst) == OK:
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
    cls = {"calls": CallFuzzer, "mutate-state": StateMutator, "mutate-rotor": RotorMutator}
    cls[spec["mode"]](spec).run()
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

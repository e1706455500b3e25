#!/usr/bin/env python3
"""Hostile-input fuzzers for RotorDrop.fmu's raw FMI 2.0 C API (issue 12, item 7).

The FMU is unzipped into a temporary folder and its ``binaries/linux64/RotorDrop.so`` is driven
through ctypes, not through fmpy's wrappers (which hide raw statuses). Every fuzz case runs in a
child process (this script re-executed with a hidden ``--child`` option) under an address-space
limit, so that a crash (a signal, e.g. SIGABRT from a failed allocation), a hang or a memory bomb
of the library is caught, and reported with what is needed to reproduce it.

Modes (``--mode``):

``calls`` (default)
    A seeded random FMI call-sequence fuzzer: ``--calls`` calls in all, in children of
    ``--calls-per-instance`` calls each. A child instantiates (and frees, and instantiates again)
    and draws calls from all 34 fmi2 functions, mostly following the FMI state machine but also
    in the wrong state, with valid and hostile arguments: unknown value references and wrong
    types, NaN/inf/huge/denormal reals, huge and negative integers, NULL arrays with n > 0,
    strings with odd bytes, communication steps of 0, < 0, 1e-12, 1e300 (with and without a stop
    time), communication points that do not match, ``solver.step`` of 1e-12, ``rotor.file`` of
    /dev/zero, ../../../etc/passwd, a missing file or a directory, FMU state get/set/free/
    serialize/deserialize round trips and garbage, reset, terminate, free.
``mutate-state``
    ``--cases`` serialized FMU states (RK4, adaptive or modal RK4; before and after the drop),
    each mutated (bit flips, byte overwrites, f64 fields set to 1e300/NaN/-0/huge, length fields
    changed, truncation, extension), then fmi2DeSerializeFMUstate, fmi2SetFMUstate and a few
    fmi2DoStep(t, 1e-3). Any status is fine; a crash, a hang or a violated invariant is not.
``mutate-rotor``
    ``--cases`` rotor files from the FMU's resources folder, mutated JSON-aware (numbers to 0,
    negative, 1e-300, 1e300, NaN; keys deleted or added; sections duplicated; huge arrays; wrong
    types; deep nesting) or byte-wise, set as ``rotor.file`` (absolute path), then initialization
    (reading the calculated parameters in initialization mode) and a few steps.

Invariants checked in every child, for every call: the status is one of 0..5; a call returns
within ``--timeout`` seconds; an fmi2GetReal (and fmi2GetRealStatus) that returns fmi2OK returns
only finite numbers, an fmi2GetBoolean only 0 or 1, an fmi2GetString no NULL; no call writes past
the n elements (or bytes) it was given; every non-OK status of a call on a live instance comes
with at least one log message (unless the fuzzer itself switched that status category off with
fmi2SetDebugLogging), and so does a failed fmi2Instantiate that was given a logger; every log
message has a declared category, status 0..5, format "%s" and the componentEnvironment that was
given; a state serialized a moment ago deserializes with fmi2OK; fmi2GetVersion is "2.0" and
fmi2GetTypesPlatform "default".

Usage::

    .venv/bin/python scripts/fuzz_fmu.py                          # 3000 calls, seed 1
    .venv/bin/python scripts/fuzz_fmu.py --calls 100000 --seed 7  # release soak
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-state --cases 200
    .venv/bin/python scripts/fuzz_fmu.py --mode mutate-rotor --cases 200 --json
    .venv/bin/python scripts/fuzz_fmu.py --seed 1 --replay 4      # one child again, full call log

The report gives the calls made, the status counts per function, the slowest call of each
function and every finding (crash, hang, invariant violation) with its child, the last calls
before it, the child's stderr (e.g. Rust's "memory allocation of … bytes failed") and the command
that replays it (``--replay K`` re-runs child K of the same seed and mode; the sequence depends
only on the seed and the FMU's answers). The inputs of failed mutation cases (state bytes, rotor
files) are kept in ``--artifacts`` (default: a new folder under /tmp). ``--json`` prints the
report as JSON. The exit status is 0 when nothing was found, 1 on any crash, hang or violation,
2 on a usage error (such as a missing FMU).

Cost: with a correct FMU the default run (3000 calls) takes about 10 s on 2 cores, each mutation
mode about 0.1 s per case. For release checks run the soak ``--calls 100000`` (about 5 minutes on
2 cores, ``--jobs`` children at a time) and 1000 cases of each mutation mode (about 2 minutes
each). ``--timeout`` (default 10 s) bounds one FMI call: a child whose call takes longer is killed
and reported as hung, and each hang costs that long. ``--memory-limit`` (default 4096 MiB) is the
children's RLIMIT_AS.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import ctypes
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
        self.dir = fmu_dir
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
# Variables that decide the cost or the validity of a run get hostile values more often.
HOT = {
    "solver.step": (1e-12, 1e-300, 5e-324, 0.0, -1.5e-5, 1.0, 1e300, NAN),
    "solver.tolerance": (0.0, 1e-300, 1e-15, 1.0, 2.0, NAN),
    "drop.time": (1e300, -1.0, 5e-324, 5e-4, NAN),
    "speed.initial": (0.0, 1e300, 1e7, -1.0),
    "contact.stiffness": (0.0, 1e300, 1e20),
    "modes.flexible": (0, 1, 3, -2, 56, 58, 1000, 2**31 - 1),
    "solver.method": (0, 4, -1, 2**31 - 1),
}
HOT_REAL = ("solver.step", "solver.tolerance", "drop.time", "speed.initial", "contact.stiffness")
HOT_INTEGER = ("modes.flexible", "solver.method")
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


def fmt(x) -> str:
    """An argument as it appears in a call log."""
    if x is None:
        return "NULL"
    if isinstance(x, float):
        return repr(x)
    if isinstance(x, bytes):
        return repr(x if len(x) <= 60 else x[:40] + b"..." + b"(%d bytes)" % len(x))
    if isinstance(x, (list, tuple)):
        inner = ", ".join(fmt(e) for e in x[:8])
        return f"[{inner}{', …' if len(x) > 8 else ''}]"
    return str(x)


# --------------------------------------------------------------------------------------------
# Child side: one fuzz case in its own process
# --------------------------------------------------------------------------------------------

GUARD = 4  # extra elements after every output array, checked for writes past n
SENTINEL_REAL = -7.77e-77
SENTINEL_INT = -123456789
SENTINEL_STR = b"<sentinel>"
SENTINEL_BYTE = 0xA5
ENV_TOKEN = 0x5EED  # componentEnvironment: the logger must get it back unchanged


class Instance:
    """The fuzzer's belief about one live instance."""

    def __init__(self, ptr: int, label: str):
        self.ptr = ptr
        self.label = label
        self.mode = "instantiated"  # instantiated init step failed terminated ?
        self.t = 0.0
        self.start = 0.0
        self.stop: float | None = None
        # Statuses whose log category is known to be on (cleared by the fuzzer's own
        # fmi2SetDebugLogging calls that may switch them off).
        self.trusted = set(STATUS_CATEGORY)

    def reset(self):
        self.mode, self.t, self.start, self.stop = "instantiated", 0.0, 0.0, None


@dataclass
class FmuState:
    """A live FMU state and what the fuzzer knows of it (mode and time when taken)."""

    ptr: int
    label: str
    mode: str
    t: float


@dataclass
class Blob:
    data: bytes
    mode: str
    t: float


class Child:
    """Runs FMI calls, logs each one to stdout (JSON lines) before and after it, and checks the
    invariants. The parent reads the lines: a call without an answer is the one that hung or
    crashed."""

    def __init__(self, spec: dict):
        self.spec = spec
        self.rng = random.Random(f"{spec['seed']}:{spec['mode']}:{spec['index']}")
        self.work = Path(spec["work"])
        self.model = Model(Path(spec["fmu_dir"]))
        self.lib = self.model.load()
        self.messages: list[str] = []
        self.log_problems: list[str] = []
        self.n = 0
        self.labels: dict[int, str] = {}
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
        self.emit(ev="violation", i=self.n, fn=fn, what=what)

    def _log(self, env, name, status, category, fmt_, message):
        cat = category.decode(errors="replace") if category is not None else None
        text = message.decode(errors="replace") if message is not None else None
        self.messages.append(f"[{cat}] {text}")
        if env != ENV_TOKEN:
            self.log_problems.append(f"logger got componentEnvironment {env}, not {ENV_TOKEN}")
        if not 0 <= status <= 5:
            self.log_problems.append(f"logger got status {status}")
        if cat not in self.model.categories:
            self.log_problems.append(f"logger got undeclared category {cat!r}")
        if fmt_ != b"%s":
            self.log_problems.append(f"logger got format {fmt_!r}, not '%s'")
        if text is None:
            self.log_problems.append("logger got a NULL message")

    def callbacks(self, logger=True) -> CallbackFunctions:
        return CallbackFunctions(
            self.logger if logger else LOGGER(),
            self.calloc,
            self.free,
            STEP_FINISHED(),
            ENV_TOKEN,
        )

    def label(self, ptr) -> str:
        if not ptr:
            return "NULL"
        if ptr == ctypes.addressof(self.foreign):
            return "foreign"
        return self.labels.get(ptr, hex(ptr))

    def call(self, fn: str, args: list, *cargs, inst: Instance | None = None, logs=True):
        """Calls `fn` with the ctypes arguments `cargs`; `args` is how the log shows them.
        `inst`: the live instance the call is on (None: NULL, foreign or none), whose non-OK
        statuses must be logged. Returns the raw result."""
        self.n += 1
        self.messages, self.log_problems = [], []
        text = ", ".join(a if isinstance(a, str) else fmt(a) for a in args)
        self.emit(ev="call", i=self.n, fn=fn, args=text)
        t0 = time.perf_counter()
        result = getattr(self.lib, fn)(*cargs)
        dt = time.perf_counter() - t0
        restype = SIGNATURES[fn][0]
        if restype is STATUS:
            status = STATUS_NAMES[result] if 0 <= result <= 5 else f"invalid {result}"
        elif restype is P:
            status = "instance" if result else "NULL"
        elif restype is c_char_p:
            status = "string"
        else:
            status = "void"
        quiet = status in ("OK", "instance", "string", "void")
        first = self.messages[0][:300] if self.messages and not quiet else None
        self.emit(ev="ret", i=self.n, fn=fn, status=status, dt=round(dt, 6), log=first)
        for p in self.log_problems:
            self.violation(fn, p)
        if restype is STATUS:
            if not 0 <= result <= 5:
                self.violation(fn, f"returned {result}, not an fmi2Status")
            elif result != OK and inst is not None and result in inst.trusted and logs:
                if not self.messages:
                    self.violation(fn, f"returned fmi2{STATUS_NAMES[result]} without a log line")
        return result

    # ---- building blocks shared by the modes

    def instantiate(
        self,
        name=b"fuzz",
        kind=CO_SIMULATION,
        guid=None,
        resources=None,
        callbacks=None,
        visible=0,
        logging_on=0,
        args=None,
    ) -> Instance | None:
        guid = self.model.guid if guid is None else guid
        resources = self.model.resources.as_uri().encode() if resources is None else resources
        cb = self.callbacks() if callbacks is None else callbacks
        cb_ptr = None if cb == "NULL" else ctypes.pointer(cb)
        shown = args or [name, kind, guid, resources, "functions", visible, logging_on]
        ptr = self.call(
            "fmi2Instantiate",
            shown,
            name,
            kind,
            guid,
            resources,
            cb_ptr,
            visible,
            logging_on,
            logs=False,
        )
        gave_logger = cb != "NULL" and bool(cb.logger)
        if not ptr:
            if gave_logger and not self.messages:
                self.violation("fmi2Instantiate", "returned NULL without a log line")
            return None
        inst = Instance(ptr, f"c{len(self.labels) + 1}")
        if not gave_logger:
            inst.trusted = set()
        self.labels[ptr] = inst.label
        self.instances.append(inst)
        return inst

    def free_instance(self, inst: Instance):
        self.call("fmi2FreeInstance", [inst.label], inst.ptr)
        self.instances.remove(inst)

    def set_values(self, inst: Instance, access: str, pairs: list[tuple[int, object]]) -> int:
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_char_p}[access]
        vrs = (c_uint * len(pairs))(*[vr for vr, _ in pairs])
        vals = (ctype * len(pairs))(*[x for _, x in pairs])
        shown = [inst.label, [vr for vr, _ in pairs], len(pairs), [x for _, x in pairs]]
        return self.call(f"fmi2Set{access}", shown, inst.ptr, vrs, len(pairs), vals, inst=inst)

    def get_reals(
        self, inst: Instance | None, ptr, vrs: list[int] | None, n: int, null_values=False
    ) -> tuple[int, list[float]]:
        """fmi2GetReal with guard elements; checks finiteness on OK and writes past n."""
        vr_arr = None if vrs is None else (c_uint * len(vrs))(*vrs)
        out = None if null_values else (c_double * (n + GUARD))(*[SENTINEL_REAL] * (n + GUARD))
        shown = [self.label(ptr), vrs, n, "NULL" if null_values else f"double[{n}]"]
        status = self.call("fmi2GetReal", shown, ptr, vr_arr, n, out, inst=inst)
        if out is None:
            return status, []
        self.check_guard("fmi2GetReal", out, n, SENTINEL_REAL)
        values = list(out[:n])
        if status == OK:
            bad = [(vr, x) for vr, x in zip(vrs or [], values) if not math.isfinite(x)]
            if bad:
                self.violation("fmi2GetReal", f"returned fmi2OK with non-finite values {bad[:4]}")
        return status, values

    def check_guard(self, fn: str, arr, n: int, sentinel):
        if any(arr[k] != sentinel for k in range(n, n + GUARD)):
            self.violation(fn, f"wrote past the {n} elements it was given")

    def last_successful_time(self, inst: Instance) -> float | None:
        out = (c_double * (1 + GUARD))(*[SENTINEL_REAL] * (1 + GUARD))
        status = self.call(
            "fmi2GetRealStatus",
            [inst.label, "fmi2LastSuccessfulTime", "&t"],
            inst.ptr,
            LAST_SUCCESSFUL_TIME,
            out,
            inst=inst,
        )
        self.check_guard("fmi2GetRealStatus", out, 1, SENTINEL_REAL)
        if status != OK:
            return None
        if not math.isfinite(out[0]):
            self.violation("fmi2GetRealStatus", f"returned fmi2OK with time {out[0]}")
            return None
        return out[0]

    def sync_time(self, inst: Instance):
        """Asks the FMU for its time after a call that may have moved it."""
        if inst.mode in ("step", "failed", "terminated", "?"):
            t = self.last_successful_time(inst)
            if t is not None:
                inst.t = t

    def get_state(self, inst: Instance, slot: c_void_p | None = None) -> FmuState | None:
        slot = c_void_p(None) if slot is None else slot
        old = slot.value
        status = self.call(
            "fmi2GetFMUstate",
            [inst.label, f"&{self.label(old)}"],
            inst.ptr,
            ctypes.byref(slot),
            inst=inst,
        )
        if status != OK or not slot.value:
            return None
        for s in [s for s in self.states if s.ptr in (old, slot.value)]:
            self.states.remove(s)
        label = self.labels.get(slot.value) if slot.value == old else None
        label = label or f"s{len(self.labels) + 1}"
        self.labels[slot.value] = label
        state = FmuState(slot.value, label, inst.mode, inst.t)
        self.states.append(state)
        return state

    def serialize(self, inst: Instance, state: FmuState, short=0) -> bytes | None:
        size = (c_size_t * (1 + GUARD))(*[0x5A5A] * (1 + GUARD))
        st = self.call(
            "fmi2SerializedFMUstateSize",
            [inst.label, state.label, "&size"],
            inst.ptr,
            state.ptr,
            size,
            inst=inst,
        )
        self.check_guard("fmi2SerializedFMUstateSize", size, 1, 0x5A5A)
        if st != OK:
            return None
        need = size[0]
        if not 0 < need < 1 << 30:
            self.violation("fmi2SerializedFMUstateSize", f"returned fmi2OK with size {need}")
            return None
        n = need - short
        buf = (ctypes.c_ubyte * (n + GUARD))(*[SENTINEL_BYTE] * (n + GUARD))
        st = self.call(
            "fmi2SerializeFMUstate",
            [inst.label, state.label, f"byte[{n}]", n],
            inst.ptr,
            state.ptr,
            buf,
            n,
            inst=inst,
        )
        self.check_guard("fmi2SerializeFMUstate", buf, n, SENTINEL_BYTE)
        if st != OK:
            return None
        if short:
            self.violation("fmi2SerializeFMUstate", f"returned fmi2OK for {n} < {need} bytes")
            return None
        data = bytes(buf[:n])
        self.blobs.append(Blob(data, state.mode, state.t))
        return data

    def deserialize(
        self, inst: Instance, data: bytes | None, size: int, mode="?", t=NAN, shown="bytes"
    ) -> FmuState | None:
        slot = c_void_p(None)
        buf = None if data is None else ctypes.create_string_buffer(data, len(data))
        st = self.call(
            "fmi2DeSerializeFMUstate",
            [inst.label, shown, size, "&s"],
            inst.ptr,
            buf,
            size,
            ctypes.byref(slot),
            inst=inst,
        )
        if st != OK or not slot.value:
            return None
        label = f"s{len(self.labels) + 1}"
        self.labels[slot.value] = label
        state = FmuState(slot.value, label, mode, t)
        self.states.append(state)
        return state

    def set_state(self, inst: Instance, state: FmuState) -> int:
        st = self.call("fmi2SetFMUstate", [inst.label, state.label], inst.ptr, state.ptr, inst=inst)
        if st == OK:
            inst.mode, inst.t = state.mode, state.t
            self.sync_time(inst)
        return st

    def free_state(self, inst: Instance, state: FmuState) -> int:
        slot = c_void_p(state.ptr)
        st = self.call(
            "fmi2FreeFMUstate",
            [inst.label, f"&{state.label}"],
            inst.ptr,
            ctypes.byref(slot),
            inst=inst,
        )
        if st == OK:
            self.states.remove(state)
        return st

    def do_step(self, inst: Instance, t: float, h: float, no_prior=0) -> int:
        st = self.call(
            "fmi2DoStep", [inst.label, t, h, no_prior], inst.ptr, t, h, no_prior, inst=inst
        )
        if st == OK:
            inst.mode = "step"
            inst.t = t + h if inst.stop is None else min(t + h, inst.stop)
        elif st == DISCARD:
            inst.mode = "failed"
            self.sync_time(inst)
        elif st == FATAL:
            inst.mode = "fatal"
        else:
            inst.mode = "?"
            self.sync_time(inst)
        return st

    def simple(self, fn: str, inst: Instance) -> int:
        return self.call(fn, [inst.label], inst.ptr, inst=inst)

    def initialize(self, inst: Instance, start=0.0, stop: float | None = None) -> bool:
        """Setup, enter and exit initialization; True if the instance is at step complete."""
        self.call(
            "fmi2SetupExperiment",
            [inst.label, 0, 0.0, start, int(stop is not None), stop or 0.0],
            inst.ptr,
            0,
            0.0,
            start,
            int(stop is not None),
            stop or 0.0,
            inst=inst,
        )
        inst.start, inst.stop, inst.t = start, stop, start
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
        t = self.last_successful_time(inst)
        for _ in range(n):
            if t is None or inst.mode == "fatal":
                return
            self.do_step(inst, t, h)
            outs = self.outputs()
            self.get_reals(inst, inst.ptr, outs, len(outs))
            t = self.last_successful_time(inst)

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
    def run(self, budget: int):
        rng = self.rng
        while self.n < budget:
            if self.spec.get("self_test") and self.n >= 3:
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
                self.instances.append(self.instances.pop(0))  # switch the current instance

    # ---- argument pickers

    def component(self) -> tuple[int | None, Instance | None]:
        """The instance to call: mostly the current one, sometimes NULL or a foreign pointer."""
        r = self.rng.random()
        if r < 0.04 or not self.instances:
            return None, None
        if r < 0.08:
            return ctypes.addressof(self.foreign), None
        inst = self.instances[-1]
        return inst.ptr, inst

    def real_value(self, v: Variable | None) -> float:
        rng = self.rng
        r = rng.random()
        if v is not None and v.name in HOT and r < 0.4:
            return float(rng.choice(HOT[v.name]))
        if v is None or r > 0.75 or not isinstance(v.start, float):
            return rng.choice(HOSTILE_REALS)
        if v.causality == "input":
            return rng.uniform(-2000.0, 2000.0)
        x = v.start * 2 ** rng.uniform(-1, 1) if v.start else rng.uniform(0, 1e-3)
        if v.min is not None:
            x = max(x, v.min)
        if v.max is not None:
            x = min(x, v.max)
        return x

    def integer_value(self, v: Variable | None) -> int:
        rng = self.rng
        r = rng.random()
        if v is not None and v.name in HOT and r < 0.3:
            return rng.choice(HOT[v.name])
        if v is None or r > 0.75:
            return rng.choice(HOSTILE_INTEGERS)
        if v.items:
            return rng.choice(v.items)
        if v.name == "modes.flexible":
            return rng.choice((2, 4, 8, 16, 32))
        lo, hi = v.min if v.min is not None else 0, v.max if v.max is not None else 10
        return rng.randint(lo, hi)

    def boolean_value(self) -> int:
        return (
            self.rng.choice((0, 1))
            if self.rng.random() < 0.8
            else self.rng.choice(HOSTILE_BOOLEANS)
        )

    def string_value(self, v: Variable | None) -> bytes | None:
        rng = self.rng
        r = rng.random()
        if r < 0.05:
            return None
        if v is not None and v.name == "rotor.file" and r < 0.55:
            name = rng.choice(self.model.rotor_files)
            return (
                name.encode() if rng.random() < 0.7 else str(self.model.resources / name).encode()
            )
        return rng.choice(odd_paths(self.model, self.work))

    def value(self, access: str, v: Variable | None):
        if access == "Real":
            return self.real_value(v)
        if access == "Integer":
            return self.integer_value(v)
        if access == "Boolean":
            return self.boolean_value()
        return self.string_value(v)

    def pick_variables(self, access: str, setting: bool) -> list[Variable | int]:
        """Variables for a get/set call of `access`: mostly of that type (settable ones when
        setting), sometimes of another type or unknown value references (returned as ints)."""
        rng = self.rng
        own = self.model.by_access[access]
        n = rng.choices((0, 1, 2, 4, len(own)), (0.08, 0.6, 0.17, 0.1, 0.05))[0]
        picked = []
        for _ in range(n):
            r = rng.random()
            if r < 0.8:
                pool = [v for v in own if v.settable] if setting and rng.random() < 0.85 else own
                hot = [
                    self.model.by_name[h]
                    for h in (
                        HOT_REAL if access == "Real" else HOT_INTEGER if access == "Integer" else ()
                    )
                    if setting
                ]
                picked.append(rng.choice(hot) if hot and rng.random() < 0.25 else rng.choice(pool))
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
        if r < 0.1 and not picked:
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
        s = self.call("fmi2GetTypesPlatform", [])
        if s != b"default":
            self.violation("fmi2GetTypesPlatform", f"returned {s!r}")

    def f_GetVersion(self):
        s = self.call("fmi2GetVersion", [])
        if s != b"2.0":
            self.violation("fmi2GetVersion", f"returned {s!r}")

    def f_SetDebugLogging(self):
        rng = self.rng
        ptr, inst = self.component()
        on = rng.choice((0, 1, 1, 2, -1))
        names = sorted(self.model.categories)
        cats = [rng.choice(names + ["logAll"]) for _ in range(rng.choice((0, 0, 1, 2, 3)))]
        if rng.random() < 0.2:
            cats.append(rng.choice([None, b"", b"logBogus", ODD_BYTES]))
        cats = [c.encode() if isinstance(c, str) else c for c in cats]
        null_array = rng.random() < 0.05
        arr = None if null_array else (c_char_p * max(len(cats), 1))(*cats)
        n = max(len(cats), 1) if null_array else len(cats)
        if inst is not None:
            # Conservative belief: every status category this call may switch off is no
            # longer trusted; one it switches on is trusted again only if the call succeeds.
            hits = {
                s
                for s, c in STATUS_CATEGORY.items()
                if not cats or c.encode() in cats or b"logAll" in cats
            }
            if not on:
                inst.trusted -= hits
        st = self.call(
            "fmi2SetDebugLogging",
            [self.label(ptr), on, n, "NULL" if null_array else cats],
            ptr,
            on,
            n,
            arr,
            inst=inst,
        )
        if inst is not None and on and st == OK and not null_array:
            inst.trusted |= hits

    def f_Instantiate(self):
        rng = self.rng
        hostile = rng.random() < 0.3

        def pick(valid, odd):
            return rng.choice(odd) if hostile and rng.random() < 0.4 else valid

        res = self.model.resources
        name = pick(b"fuzz", (None, b"", ODD_BYTES, b"n" * 10000))
        kind = pick(CO_SIMULATION, (0, 2, -1))
        guid = pick(self.model.guid, (None, b"", b"{wrong}", self.model.guid + b" "))
        uri = pick(
            rng.choice((res.as_uri(), f"file:{res}", f"file://localhost{res}")).encode(),
            (
                None,
                b"",
                b"file:///nonexistent/",
                res.as_uri().encode().replace(b"/", b"%252F"),
                b"http://example.com/",
                b"file://\xff",
                b"resources",
            ),
        )
        logger = not (hostile and rng.random() < 0.1)
        cb = "NULL" if hostile and rng.random() < 0.1 else self.callbacks(logger)
        logging_on = rng.choice((0, 1, 2))
        shown = [
            name,
            kind,
            guid,
            uri,
            "NULL" if cb == "NULL" else f"functions(logger={'yes' if logger else 'NULL'})",
            0,
            logging_on,
        ]
        self.instantiate(name, kind, guid, uri, cb, 0, logging_on, args=shown)

    def f_FreeInstance(self):
        ptr, inst = self.component()
        if inst is None:
            self.call("fmi2FreeInstance", [self.label(ptr)], ptr)
        else:
            self.free_instance(inst)

    def f_SetupExperiment(self):
        rng = self.rng
        ptr, inst = self.component()
        hostile = rng.random() < 0.3
        tol_defined = rng.choice((0, 1))
        tol = rng.choice((1e-6, 1e-4, 0.0, -1.0, NAN, INF, 1e-300)) if hostile else 1e-6
        start = rng.choice((0.0, 1.0, 1e6, 1e12, -5.0, NAN, INF, 1e300, 5e-324)) if hostile else 0.0
        stop_defined = rng.choice((0, 1))
        if hostile:
            stop = rng.choice((start, start - 1.0, NAN, INF, 1e300, start + 1e-3))
        else:
            stop = start + rng.uniform(0.002, 0.05)
        args = [tol_defined, tol, start, stop_defined, stop]
        st = self.call("fmi2SetupExperiment", [self.label(ptr), *args], ptr, *args, inst=inst)
        if inst is not None and st == OK:
            inst.start, inst.t = start, start
            inst.stop = stop if stop_defined else None

    def f_EnterInitializationMode(self):
        ptr, inst = self.component()
        if self.call("fmi2EnterInitializationMode", [self.label(ptr)], ptr, inst=inst) == OK:
            inst.mode = "init"

    def f_ExitInitializationMode(self):
        ptr, inst = self.component()
        st = self.call("fmi2ExitInitializationMode", [self.label(ptr)], ptr, inst=inst)
        if inst is not None:
            if st == OK:
                inst.mode, inst.t = "step", inst.start
            elif inst.mode == "init":
                inst.mode = "?"

    def f_Terminate(self):
        ptr, inst = self.component()
        if self.call("fmi2Terminate", [self.label(ptr)], ptr, inst=inst) == OK:
            inst.mode = "terminated"

    def f_Reset(self):
        ptr, inst = self.component()
        if self.call("fmi2Reset", [self.label(ptr)], ptr, inst=inst) == OK:
            inst.reset()

    def _get(self, access: str):
        ptr, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=False)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        vrs_arg = None if null_vr else vrs
        if access == "Real":
            self.get_reals(inst, ptr, vrs_arg, n, null_values=null_val)
            return
        ctype, sentinel = (c_char_p, SENTINEL_STR) if access == "String" else (c_int, SENTINEL_INT)
        out = None if null_val else (ctype * (n + GUARD))(*[sentinel] * (n + GUARD))
        vr_arr = None if null_vr else (c_uint * len(vrs))(*vrs)
        fn = f"fmi2Get{access}"
        shown = [self.label(ptr), vrs_arg, n, "NULL" if null_val else f"{access}[{n}]"]
        st = self.call(fn, shown, ptr, vr_arr, n, out, inst=inst)
        if out is None:
            return
        self.check_guard(fn, out, n, sentinel)
        if st != OK:
            return
        values = list(out[:n])
        if access == "String" and None in values:
            self.violation(fn, "returned fmi2OK with a NULL string")
        if access == "Boolean" and any(x not in (0, 1) for x in values):
            self.violation(fn, f"returned fmi2OK with Booleans {values}")
        if access == "Integer":
            for v, x in zip(picked, values):
                if isinstance(v, Variable) and v.items and x not in v.items:
                    self.violation(fn, f"'{v.name}' = {x} is not one of its items {v.items}")

    def f_GetReal(self):
        self._get("Real")

    def f_GetInteger(self):
        self._get("Integer")

    def f_GetBoolean(self):
        self._get("Boolean")

    def f_GetString(self):
        self._get("String")

    def _set(self, access: str):
        ptr, inst = self.component()
        picked, null_vr, null_val, n = self.operands(access, setting=True)
        vrs = [v.vr if isinstance(v, Variable) else v for v in picked]
        values = [self.value(access, v if isinstance(v, Variable) else None) for v in picked]
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_char_p}[access]
        vr_arr = None if null_vr else (c_uint * len(vrs))(*vrs)
        val_arr = None if null_val else (ctype * len(values))(*values)
        shown = [self.label(ptr), None if null_vr else vrs, n, None if null_val else values]
        self.call(f"fmi2Set{access}", shown, ptr, vr_arr, n, val_arr, inst=inst)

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
        ptr, inst = self.component()
        r = rng.random()
        if inst is not None and r < 0.85:
            reuse = self.states and r < 0.2
            self.get_state(inst, c_void_p(rng.choice(self.states).ptr) if reuse else None)
        elif r < 0.93:
            self.call("fmi2GetFMUstate", [self.label(ptr), "NULL"], ptr, None, inst=inst)
        else:
            slot = c_void_p(ctypes.addressof(self.foreign))
            st = self.call(
                "fmi2GetFMUstate", [self.label(ptr), "&foreign"], ptr, ctypes.byref(slot), inst=inst
            )
            if st == OK and slot.value and slot.value != ctypes.addressof(self.foreign):
                label = f"s{len(self.labels) + 1}"
                self.labels[slot.value] = label
                self.states.append(FmuState(slot.value, label, inst.mode if inst else "?", NAN))

    def pick_state(self) -> tuple[int | None, FmuState | None]:
        r = self.rng.random()
        if self.states and r < 0.85:
            s = self.rng.choice(self.states)
            return s.ptr, s
        return (None, None) if r < 0.93 else (ctypes.addressof(self.foreign), None)

    def f_SetFMUstate(self):
        ptr, inst = self.component()
        sptr, state = self.pick_state()
        if inst is not None and state is not None:
            self.set_state(inst, state)
        else:
            self.call("fmi2SetFMUstate", [self.label(ptr), self.label(sptr)], ptr, sptr, inst=inst)

    def f_FreeFMUstate(self):
        ptr, inst = self.component()
        sptr, state = self.pick_state()
        if inst is not None and state is not None:
            self.free_state(inst, state)
        elif self.rng.random() < 0.5:
            self.call("fmi2FreeFMUstate", [self.label(ptr), "NULL"], ptr, None, inst=inst)
        else:
            slot = c_void_p(sptr)
            self.call(
                "fmi2FreeFMUstate",
                [self.label(ptr), f"&{self.label(sptr)}"],
                ptr,
                ctypes.byref(slot),
                inst=inst,
            )

    def f_SerializedFMUstateSize(self):
        ptr, inst = self.component()
        sptr, _ = self.pick_state()
        size = None if self.rng.random() < 0.1 else (c_size_t * 1)()
        self.call(
            "fmi2SerializedFMUstateSize",
            [self.label(ptr), self.label(sptr), "NULL" if size is None else "&size"],
            ptr,
            sptr,
            size,
            inst=inst,
        )

    def f_SerializeFMUstate(self):
        rng = self.rng
        ptr, inst = self.component()
        sptr, state = self.pick_state()
        if inst is not None and state is not None and rng.random() < 0.85:
            short = rng.choice((0, 0, 0, 0, 1, 8))
            data = self.serialize(inst, state, short=short)
            if data is not None and rng.random() < 0.5:
                back = self.deserialize(
                    inst,
                    data,
                    len(data),
                    state.mode,
                    state.t,
                    shown=f"bytes[{len(data)}] (just serialized)",
                )
                if back is None:
                    self.violation("fmi2DeSerializeFMUstate", "rejected a state just serialized")
        else:
            n = rng.choice((0, 16, 1 << 20))
            buf = None if rng.random() < 0.5 else (ctypes.c_ubyte * max(n, 1))()
            self.call(
                "fmi2SerializeFMUstate",
                [self.label(ptr), self.label(sptr), "NULL" if buf is None else f"byte[{n}]", n],
                ptr,
                sptr,
                buf,
                n,
                inst=inst,
            )

    def f_DeSerializeFMUstate(self):
        rng = self.rng
        ptr, inst = self.component()
        r = rng.random()
        if inst is None or r < 0.1:
            slot = None if rng.random() < 0.3 else c_void_p(None)
            data = rng.randbytes(64)
            self.call(
                "fmi2DeSerializeFMUstate",
                [self.label(ptr), "bytes[64]", 64, "NULL" if slot is None else "&s"],
                ptr,
                data,
                64,
                None if slot is None else ctypes.byref(slot),
                inst=inst,
            )
            if slot is not None and slot.value:
                self.labels[slot.value] = f"s{len(self.labels) + 1}"
                self.states.append(FmuState(slot.value, self.labels[slot.value], "?", NAN))
            return
        if self.blobs and r < 0.75:
            blob = rng.choice(self.blobs)
            if rng.random() < 0.5:
                data, desc = mutate_state(rng, blob.data)
                self.deserialize(inst, data, len(data), shown=f"mutated({'; '.join(desc)})")
            else:
                n = rng.choice((len(blob.data), len(blob.data) - 1, 0, len(blob.data) // 2))
                self.deserialize(
                    inst,
                    blob.data,
                    n,
                    blob.mode if n == len(blob.data) else "?",
                    blob.t,
                    shown=f"bytes[{len(blob.data)}]",
                )
        elif r < 0.85:
            self.deserialize(inst, None, rng.choice((1, 2**40)), shown="NULL")
        else:
            data = rng.randbytes(rng.choice((0, 7, 20, 100, 2000)))
            data = data if rng.random() < 0.5 else b"RDFMUST\0" + data
            self.deserialize(inst, data, len(data), shown=f"garbage[{len(data)}]")

    def f_GetDirectionalDerivative(self):
        ptr, inst = self.component()
        reals = self.model.by_access["Real"]
        u = [self.rng.choice(reals).vr for _ in range(2)]
        z = [self.rng.choice(reals).vr for _ in range(2)]
        dv = (c_double * 2)(1.0, NAN)
        dz = (c_double * (2 + GUARD))(*[SENTINEL_REAL] * (2 + GUARD))
        self.call(
            "fmi2GetDirectionalDerivative",
            [self.label(ptr), z, 2, u, 2, [1.0, NAN], "double[2]"],
            ptr,
            (c_uint * 2)(*z),
            2,
            (c_uint * 2)(*u),
            2,
            dv,
            dz,
            inst=inst,
        )
        self.check_guard("fmi2GetDirectionalDerivative", dz, 2, SENTINEL_REAL)

    def _derivatives(self, fn: str):
        ptr, inst = self.component()
        inputs = [v.vr for v in self.model.by_access["Real"] if v.causality == "input"]
        vrs = [self.rng.choice(inputs + self.model.unknown_vrs) for _ in range(2)]
        order = (c_int * 2)(*[self.rng.choice((1, 0, -1, 2**31 - 1)) for _ in range(2)])
        values = (c_double * (2 + GUARD))(*[SENTINEL_REAL] * (2 + GUARD))
        self.call(
            fn,
            [self.label(ptr), vrs, 2, list(order), "double[2]"],
            ptr,
            (c_uint * 2)(*vrs),
            2,
            order,
            values,
            inst=inst,
        )
        if fn == "fmi2GetRealOutputDerivatives":
            self.check_guard(fn, values, 2, SENTINEL_REAL)

    def f_SetRealInputDerivatives(self):
        self._derivatives("fmi2SetRealInputDerivatives")

    def f_GetRealOutputDerivatives(self):
        self._derivatives("fmi2GetRealOutputDerivatives")

    def f_DoStep(self):
        rng = self.rng
        ptr, inst = self.component()
        t0 = inst.t if inst is not None else 0.0
        r = rng.random()
        if r < 0.85:
            t = t0
        else:
            t = rng.choice((t0 + 1e-3, t0 - 1e-3, t0 * (1 + 4e-16), t0 + 1e-9, NAN, INF, -1.0))
        r = rng.random()
        if r < 0.8:
            h = 10 ** rng.uniform(-5, -3)
        elif r < 0.85:
            h = rng.choice((1e-4, 1e-3, 1e-2))
        else:
            h = rng.choice(STEPS_HOSTILE)
        no_prior = rng.choice((0, 1))
        if inst is None:
            self.call("fmi2DoStep", [self.label(ptr), t, h, no_prior], ptr, t, h, no_prior)
        else:
            self.do_step(inst, t, h, no_prior)

    def f_CancelStep(self):
        ptr, inst = self.component()
        self.call("fmi2CancelStep", [self.label(ptr)], ptr, inst=inst)

    def _status(self, access: str):
        ptr, inst = self.component()
        kind = self.rng.choice((0, 1, 2, 3, 3, -1, 99))
        fn = "fmi2GetStatus" if access == "" else f"fmi2Get{access}Status"
        ctype, sentinel = {
            "": (c_int, SENTINEL_INT),
            "Real": (c_double, SENTINEL_REAL),
            "Integer": (c_int, SENTINEL_INT),
            "Boolean": (c_int, SENTINEL_INT),
            "String": (c_char_p, SENTINEL_STR),
        }[access]
        out = None if self.rng.random() < 0.1 else (ctype * (1 + GUARD))(*[sentinel] * (1 + GUARD))
        st = self.call(
            fn,
            [self.label(ptr), kind, "NULL" if out is None else "&value"],
            ptr,
            kind,
            out,
            inst=inst,
        )
        if out is None:
            return
        self.check_guard(fn, out, 1, sentinel)
        if st == OK and access == "Real" and not math.isfinite(out[0]):
            self.violation(fn, f"returned fmi2OK with {out[0]}")
        if st == OK and access == "" and not 0 <= out[0] <= 5:
            self.violation(fn, f"returned fmi2OK with status value {out[0]}")
        if st == OK and access == "Boolean" and out[0] not in (0, 1):
            self.violation(fn, f"returned fmi2OK with Boolean {out[0]}")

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
    layout documented in src/fmi/fmu_state.rs; what cannot be read is left out (a mutation
    then falls back on raw offsets)."""
    f64s: list[tuple[int, str]] = []
    lengths: list[tuple[int, str]] = []
    pos = HEADER_LEN

    def u32(name):
        nonlocal pos
        lengths.append((pos, name))
        (v,) = struct.unpack_from("<I", blob, pos)
        pos += 4
        return v

    def f64(name):
        nonlocal pos
        if pos + 8 > len(blob):
            raise struct.error("truncated")
        f64s.append((pos, name))
        pos += 8

    def array(name):
        for k in range(u32(name + ".len")):
            f64(f"{name}[{k}]")

    try:
        pos += u32("guid.len")
        pos += 1  # mode
        f64("startTime")
        for name in ("stopTime", "tolerance"):
            pos += 1
            f64(name)
        f64("lastSuccessfulTime")
        pos += 1 + 4  # terminated, last step status
        array("inputs")
        for k in range(u32("parameters.len")):
            tag = blob[pos]
            pos += 1
            if tag == 0:
                f64(f"parameter[{k}]")
            elif tag in (1, 2):
                pos += 4 if tag == 1 else 1
            else:
                pos += u32(f"parameter[{k}].len")
        pos += 1
        array("calculated")
        pos += 1
        array("sim")
    except (struct.error, IndexError):
        pass
    return f64s, lengths


def mutate_state(rng: random.Random, blob: bytes) -> tuple[bytes, list[str]]:
    """1 to 3 random mutations of a serialized state; returns the bytes and what was done."""
    data = bytearray(blob)
    f64s, lengths = state_layout(blob)
    sim = [f for f in f64s if f[1].startswith("sim[")]
    header = [f for f in f64s if not f[1].startswith("sim[")]
    time_value = struct.unpack_from("<d", blob, sim[0][0])[0] if sim else None
    timelike = [f for f in sim if struct.unpack_from("<d", blob, f[0])[0] in (time_value, 0.0)]
    desc = []
    for _ in range(rng.choice((1, 1, 2, 3))):
        op = rng.choices(
            ("f64", "bitflip", "byte", "length", "truncate", "extend"),
            (50, 15, 10, 10, 7, 8),
        )[0]
        if op == "f64" and f64s and len(data) >= len(blob):
            pool = rng.choices((sim or f64s, timelike or f64s, header or f64s), (50, 25, 25))[0]
            off, name = rng.choice(pool)
            old = struct.unpack_from("<d", data, off)[0]
            new = rng.choice(F64_BOMBS + (old * 1e6, old + 1.0, old - 1e-3))
            struct.pack_into("<d", data, off, new)
            desc.append(f"f64 {name} @{off}: {old!r} -> {new!r}")
        elif op == "length" and lengths and len(data) >= len(blob):
            off, name = rng.choice(lengths)
            old = struct.unpack_from("<I", data, off)[0]
            new = rng.choice(LENGTH_BOMBS + (old + 1, max(old - 1, 0)))
            struct.pack_into("<I", data, off, new)
            desc.append(f"u32 {name} @{off}: {old} -> {new}")
        elif op == "truncate" and len(data) > 1:
            n = rng.randrange(len(data))
            del data[n:]
            desc.append(f"truncated to {n} bytes")
        elif op == "extend":
            extra = rng.randbytes(rng.choice((1, 8, 64)))
            data += extra
            if len(data) >= HEADER_LEN and rng.random() < 0.5:
                struct.pack_into("<Q", data, 12, len(data) - HEADER_LEN)
                desc.append(f"extended by {len(extra)} bytes, header length patched")
            else:
                desc.append(f"extended by {len(extra)} bytes")
        elif data:
            off = rng.randrange(len(data))
            old = data[off]
            data[off] = old ^ (1 << rng.randrange(8)) if op == "bitflip" else rng.randrange(256)
            desc.append(f"byte @{off}: {old:#04x} -> {data[off]:#04x}")
    return bytes(data), desc


class StateMutator(Child):
    """A valid state (after a few steps, before or after the drop), mutated, restored and
    stepped from."""

    def run(self):
        rng = self.rng
        method = rng.choice((1, 1, 2, 3))
        before_drop = rng.random() < 0.5
        inst = self.instantiate()
        if inst is None:
            return
        self.set_values(inst, "Integer", [(self.model.by_name["solver.method"].vr, method)])
        if before_drop:
            self.set_values(inst, "Real", [(self.model.by_name["drop.time"].vr, 0.05)])
        if not self.initialize(inst):
            return
        for _ in range(rng.randint(1, 4) if before_drop else rng.randint(8, 25)):
            self.do_step(inst, inst.t, 1e-3)
        state = self.get_state(inst)
        blob = self.serialize(inst, state) if state is not None else None
        if blob is None:
            return
        mutated, desc = mutate_state(rng, blob)
        (self.work / f"state_{self.spec['index']}.orig.bin").write_bytes(blob)
        (self.work / f"state_{self.spec['index']}.bin").write_bytes(mutated)
        self.emit(
            ev="case",
            what=f"solver.method={method}, {'before' if before_drop else 'after'} the drop, "
            f"t={inst.t:.3g}; " + "; ".join(desc),
            files=[f"state_{self.spec['index']}.bin", f"state_{self.spec['index']}.orig.bin"],
        )
        target = inst if rng.random() < 0.6 else self.instantiate()
        if target is None:
            return
        restored = self.deserialize(target, mutated, len(mutated), shown="mutated state")
        if restored is not None and self.set_state(target, restored) == OK:
            self.step_a_few(target, 3)
        for s in list(self.states):
            self.free_state(target, s)
        for i in list(self.instances):
            self.free_instance(i)


# --------------------------------------------------------------------------------------------
# Mode "mutate-rotor"
# --------------------------------------------------------------------------------------------

SIZE_KEYS = ("max_element_length", "length", "start", "end", "position", "outer_diameter")
NUMBER_BOMBS = (0, -1.0, 1e-300, 1e300, -1e300, 1e-5, 1e9, 10**30, "NaN", "Infinity", NAN, INF)


def json_paths(doc, path=()):
    """Every (path, value) in a JSON document."""
    yield path, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(doc, list):
        for k, v in enumerate(doc):
            yield from json_paths(v, path + (k,))


def json_set(doc, path, value):
    if not path:
        return value
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def mutate_rotor(rng: random.Random, text: str) -> tuple[bytes, list[str]]:
    """1 to 3 JSON-aware mutations of a rotor file, or raw byte mutations; returns the bytes
    and what was done."""
    doc = json.loads(text)
    desc = []
    raw_ops = rng.random() < 0.25
    for _ in range(0 if raw_ops else rng.choice((1, 1, 2, 3))):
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
            desc.append(f"{'.'.join(map(str, p))}: {v!r} -> {new!r}")
        elif op == "delete" and len(paths) > 1:
            p, _ = rng.choice(paths[1:])
            parent = doc
            for k in p[:-1]:
                parent = parent[k]
            del parent[p[-1]]
            desc.append(f"deleted {'.'.join(map(str, p))}")
        elif op == "unknown" and dicts:
            p, d = rng.choice(dicts)
            d["fuzz_unknown_key"] = rng.choice((1, "x", [1, 2], {"a": None}))
            desc.append(f"unknown key in {'.'.join(map(str, p)) or 'the root'}")
        elif op in ("duplicate", "huge") and lists:
            p, v = rng.choice(lists)
            times = rng.choice((10, 100, 1000)) if op == "duplicate" else 100000
            doc = json_set(doc, p, v * times if op == "duplicate" else [v[0]] * times)
            new_len = len(v) * times if op == "duplicate" else times
            desc.append(f"{'.'.join(map(str, p))}: {len(v)} -> {new_len} entries")
        elif op == "type":
            p, v = rng.choice(paths)
            new = rng.choice(([], {}, "text", 1, None, True, [None]))
            doc = json_set(doc, p, new)
            desc.append(f"{'.'.join(map(str, p)) or 'the root'}: {type(v).__name__} -> {new!r}")
        elif op == "nest":
            p, _ = rng.choice(paths)
            doc = json_set(doc, p, "@NEST@")
            desc.append(f"{'.'.join(map(str, p)) or 'the root'}: nested 100000 deep")
    data = json.dumps(doc, indent=1).encode()
    data = data.replace(b'"@NEST@"', b"[" * 100000 + b"]" * 100000)
    if raw_ops:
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
        data = bytes(data)
    return data, desc


class RotorMutator(Child):
    """A mutated rotor file as rotor.file: initialization, calculated parameters, steps."""

    def run(self):
        rng = self.rng
        source = rng.choice(self.model.rotor_files)
        data, desc = mutate_rotor(rng, (self.model.resources / source).read_text())
        path = self.work / f"rotor_{self.spec['index']}.json"
        path.write_bytes(data)
        self.emit(
            ev="case", what=f"{source} ({len(data)} bytes): " + "; ".join(desc), files=[path.name]
        )
        inst = self.instantiate()
        if inst is None:
            return
        self.set_values(inst, "String", [(self.model.by_name["rotor.file"].vr, str(path).encode())])
        self.call(
            "fmi2SetupExperiment",
            [inst.label, 0, 0.0, 0.0, 0, 0.0],
            inst.ptr,
            0,
            0.0,
            0.0,
            0,
            0.0,
            inst=inst,
        )
        if self.simple("fmi2EnterInitializationMode", inst) == OK:
            inst.mode = "init"
            calc = [v.vr for v in self.model.variables if v.causality == "calculatedParameter"]
            self.get_reals(inst, inst.ptr, calc, len(calc))
            if self.simple("fmi2ExitInitializationMode", inst) == OK:
                inst.mode = "step"
                self.step_a_few(inst, 3)
        self.free_instance(inst)


# --------------------------------------------------------------------------------------------
# Parent side: children, timeouts, aggregation, report
# --------------------------------------------------------------------------------------------


@dataclass
class ChildResult:
    index: int
    outcome: str = "ok"  # ok, crash, hang
    detail: str = ""
    calls: list[dict] = field(default_factory=list)
    violations: list[dict] = field(default_factory=list)
    case: dict | None = None
    stderr: str = ""
    wall: float = 0.0

    @property
    def pending(self) -> dict | None:
        """The call that did not return (hang or crash)."""
        return self.calls[-1] if self.calls and "status" not in self.calls[-1] else None


def child_main(spec: dict):
    limit = spec["memory_limit"] << 20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    cls = {"calls": CallFuzzer, "mutate-state": StateMutator, "mutate-rotor": RotorMutator}
    child = cls[spec["mode"]](spec)
    if spec["mode"] == "calls":
        child.run(spec["calls"])
    else:
        child.run()
    child.emit(ev="done")


def run_child(spec: dict, timeout: float) -> ChildResult:
    """Runs one child; kills it when one call (or its start) takes longer than `timeout`."""
    res = ChildResult(spec["index"])
    err_path = Path(spec["work"]) / f"child_{spec['index']}.stderr"
    t0 = time.monotonic()
    with open(err_path, "wb") as err:
        proc = subprocess.Popen(
            [sys.executable, str(Path(__file__).resolve()), "--child", json.dumps(spec)],
            stdout=subprocess.PIPE,
            stderr=err,
            stdin=subprocess.DEVNULL,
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
            pending = res.pending
            what = f"{pending['fn']}({pending['args']})" if pending else "start-up"
            res.detail = f"{what} did not return within {timeout:g} s"
            break
        if not sel.select(remaining):
            continue
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            break
        last = time.monotonic()
        buf += chunk
        *lines, buf = buf.split(b"\n")
        for line in lines:
            try:
                rec = json.loads(line)
            except ValueError:
                continue  # not ours (something else wrote to stdout)
            ev = rec.pop("ev")
            if ev == "call":
                res.calls.append(rec)
            elif ev == "ret":
                res.calls[-1].update(status=rec["status"], dt=rec["dt"], log=rec["log"])
            elif ev == "violation":
                res.violations.append(rec)
            elif ev == "case":
                res.case = rec
            elif ev == "done":
                done = True
    sel.close()
    proc.stdout.close()
    rc = proc.wait()
    res.wall = time.monotonic() - t0
    res.stderr = err_path.read_text(errors="replace")[-2000:]
    if res.outcome != "hang" and not done:
        res.outcome = "crash"
        how = f"signal {signal.Signals(-rc).name}" if rc < 0 else f"exit code {rc}"
        pending = res.pending
        where = f"in {pending['fn']}({pending['args']})" if pending else "outside an FMI call"
        res.detail = f"{how} {where}"
    return res


def call_text(c: dict) -> str:
    s = f"#{c['i']} {c['fn']}({c['args']})"
    if "status" in c:
        s += f" -> {c['status']}"
        if c.get("log"):
            s += f"   log: {c['log'][:160]}"
    else:
        s += " -> (no return)"
    return s


def findings_of(res: ChildResult, mode: str, seed: int, argv_base: list[str]) -> list[dict]:
    reproduce = " ".join(argv_base + ["--replay", str(res.index)])
    common = {"mode": mode, "seed": seed, "child": res.index, "reproduce": reproduce}
    if res.case:
        common["case"] = res.case["what"]
    out = []
    if res.outcome != "ok":
        p = res.pending
        out.append(
            {
                **common,
                "kind": res.outcome,
                "function": p["fn"] if p else None,
                "call": f"{p['fn']}({p['args']})" if p else None,
                "detail": res.detail,
                "last_calls": [call_text(c) for c in res.calls[-12:]],
                "stderr": res.stderr.strip()[-600:],
            }
        )
    by_call = {c["i"]: c for c in res.calls}
    for v in res.violations:
        c = by_call.get(v["i"])
        out.append(
            {
                **common,
                "kind": "violation",
                "function": v["fn"],
                "call": call_text(c) if c else None,
                "detail": v["what"],
                "last_calls": [call_text(x) for x in res.calls if v["i"] - 8 <= x["i"] <= v["i"]],
            }
        )
    return out


def signature(f: dict) -> tuple:
    """Findings with the same signature are one problem (numbers stripped from the detail)."""
    detail = re.sub(r"[-+0-9.e]+|'[^']*'|\[[^\]]*\]", "#", f["detail"].split(" did not return")[0])
    first_err = f.get("stderr", "").splitlines()[:1]
    return f["kind"], f["function"], detail if f["kind"] == "violation" else "", tuple(first_err)


def run(args: argparse.Namespace) -> dict:
    fmu = Path(args.fmu).resolve()
    tmp = Path(tempfile.mkdtemp(prefix="rotordrop-fuzz-work-"))
    try:
        unpack_fmu(fmu, tmp / "fmu")
        work = tmp / "work"
        work.mkdir()
        if args.mode == "calls":
            k = args.calls_per_instance
            budgets = [min(k, args.calls - i * k) for i in range(math.ceil(args.calls / k))]
        else:
            budgets = [0] * args.cases
        indices = [args.replay] if args.replay is not None else range(len(budgets))
        specs = [
            {
                "mode": args.mode,
                "seed": args.seed,
                "index": i,
                "calls": budgets[i] if args.replay is None else args.calls_per_instance,
                "fmu_dir": str(tmp / "fmu"),
                "work": str(work),
                "memory_limit": args.memory_limit,
                "self_test": args.self_test if i == 0 else None,
            }
            for i in indices
        ]
        t0 = time.monotonic()
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(lambda s: run_child(s, args.timeout), specs))
        wall = time.monotonic() - t0
        argv_base = [
            "scripts/fuzz_fmu.py",
            "--fmu",
            str(fmu),
            "--mode",
            args.mode,
            "--seed",
            str(args.seed),
            "--calls-per-instance",
            str(args.calls_per_instance),
            "--timeout",
            str(args.timeout),
        ]
        findings = [f for r in results for f in findings_of(r, args.mode, args.seed, argv_base)]
        artifacts = None
        failed_cases = [r for r in results if r.case and (r.outcome != "ok" or r.violations)]
        if failed_cases:
            artifacts = Path(args.artifacts or tempfile.mkdtemp(prefix="rotordrop-fuzz-"))
            artifacts.mkdir(parents=True, exist_ok=True)
            for r in failed_cases:
                for name in r.case.get("files", []):
                    shutil.copy(work / name, artifacts / name)
            for f in findings:
                f["files"] = [
                    str(artifacts / n)
                    for r in failed_cases
                    if r.index == f["child"]
                    for n in r.case.get("files", [])
                ]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    counts: dict[str, Counter] = {}
    slowest: dict[str, dict] = {}
    for r in results:
        for c in r.calls:
            counts.setdefault(c["fn"], Counter())[c.get("status", "(no return)")] += 1
            if c.get("dt", 0) > slowest.get(c["fn"], {}).get("dt", -1):
                slowest[c["fn"]] = {
                    "dt": c.get("dt", 0),
                    "call": f"{c['fn']}({c['args']})",
                    "child": r.index,
                }
    n_calls = sum(len(r.calls) for r in results)
    report = {
        "fmu": str(fmu),
        "mode": args.mode,
        "seed": args.seed,
        "children": len(results),
        "calls": n_calls,
        "wall_seconds": round(wall, 2),
        "calls_per_second": round(n_calls / wall, 1) if wall else None,
        "jobs": args.jobs,
        "timeout": args.timeout,
        "crashes": sum(r.outcome == "crash" for r in results),
        "hangs": sum(r.outcome == "hang" for r in results),
        "violations": sum(len(r.violations) for r in results),
        "status_counts": {fn: dict(c) for fn, c in sorted(counts.items())},
        "slowest": dict(sorted(slowest.items())),
        "findings": findings,
        "artifacts": str(artifacts) if artifacts else None,
    }
    if args.replay is not None:
        report["call_log"] = [call_text(c) for r in results for c in r.calls]
    return report


def print_report(rep: dict):
    print(
        f"fuzz_fmu {rep['mode']}: seed {rep['seed']}, {rep['children']} children, "
        f"{rep['calls']} calls in {rep['wall_seconds']} s ({rep['calls_per_second']} calls/s, "
        f"{rep['jobs']} jobs); {rep['crashes']} crashes, {rep['hangs']} hangs, "
        f"{rep['violations']} invariant violations"
    )
    print("\nstatus counts per function (slowest call):")
    for fn, c in rep["status_counts"].items():
        counts = ", ".join(f"{k} {v}" for k, v in sorted(c.items()))
        print(f"  {fn:32s} {counts}   [{rep['slowest'][fn]['dt'] * 1e3:.1f} ms]")
    for line in rep.get("call_log", []):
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
        for other in fs[1:9]:
            print(f"    also child {other['child']}: {other['call'] or other['detail']}")
        if f.get("case"):
            print(f"    case: {f['case']}")
        for path in f.get("files", []):
            print(f"    input: {path}")
        if f.get("stderr"):
            print("    stderr: " + f["stderr"].replace("\n", "\n            "))
        print("    last calls:")
        for line in f["last_calls"]:
            print("      " + line)
        print(f"    reproduce: {f['reproduce']}")
    if rep["artifacts"]:
        print(f"\ninputs of the failed cases kept in {rep['artifacts']}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU (default: %(default)s)")
    ap.add_argument("--mode", choices=MODES, default="calls", help="default: %(default)s")
    ap.add_argument("--calls", type=int, default=3000, help="calls in all (mode calls)")
    ap.add_argument("--calls-per-instance", type=int, default=200, help="calls per child")
    ap.add_argument("--cases", type=int, default=60, help="mutated inputs (mutate modes)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds one FMI call may take")
    ap.add_argument(
        "--jobs", type=int, default=min(2, os.cpu_count() or 1), help="children at a time"
    )
    ap.add_argument("--memory-limit", type=int, default=4096, help="children's RLIMIT_AS in MiB")
    ap.add_argument("--replay", type=int, metavar="K", help="run only child K, print its call log")
    ap.add_argument("--artifacts", help="folder for the inputs of failed mutation cases")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    ap.add_argument("--self-test", choices=("crash", "hang", "violation"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child_main(json.loads(args.child))
        return 0
    if not Path(args.fmu).is_file():
        print(
            f"fuzz_fmu: {args.fmu} does not exist: build it with ./scripts/build_fmu.sh",
            file=sys.stderr,
        )
        return 2
    if min(args.calls, args.calls_per_instance, args.cases, args.jobs) < 1 or args.timeout <= 0:
        ap.error("--calls, --calls-per-instance, --cases, --jobs and --timeout must be positive")
    rep = run(args)
    if args.json:
        print(json.dumps(rep, indent=1))
    else:
        print_report(rep)
    return 1 if rep["crashes"] or rep["hangs"] or rep["violations"] else 0


if __name__ == "__main__":
    sys.exit(main())

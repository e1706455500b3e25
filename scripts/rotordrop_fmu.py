"""Shared helpers of the paper-study scripts (scripts/fig*.py, sweep.py, validation_report.py).

Runs RotorDrop.fmu through fmpy with parameters given by name (enumerations by item name, as in
scripts/paper_drop.py, whose parse_value is reused), and holds the post-processing used by several
figures: the spectrum, orbit metrics and the whirl indicator.

The FMU is extracted once per process (``runner(path)`` caches it), so a sweep worker that runs
many cases unzips it only once.
"""
import csv
import math
import os
import shutil
import sys
import tempfile
import threading

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

import fmpy  # noqa: E402
from fmpy.model_description import read_model_description  # noqa: E402

from paper_drop import parse_value  # noqa: E402  (the lead's NAME=VALUE conversion)

REPO = os.path.dirname(HERE)
RPM = 30.0 / math.pi  # rad/s -> rpm

# Outputs most figures need (recording all ~50 outputs costs time and memory in long runs).
ORBIT_OUTPUTS = [
    "rb2.rotor.x", "rb2.rotor.y", "rb2.housing.x", "rb2.housing.y",
    "rb2.innerRing.x", "rb2.innerRing.y", "rb2.contact.force", "rb2.contact.Fx", "rb2.contact.Fy",
    "rb2.contact.penetration", "rotor.speed",
]
CALCULATED = ["rotor.mass", "rotor.Ip", "rotor.Id", "rotor.freeFree.f1", "rotor.freeFree.f2",
              "rotor.freeFree.f3", "rotor.freeFree.f4", "modes.highestFrequency"]


def default_fmu():
    """The FMU the scripts use when --fmu is not given: $ROTORDROP_FMU or target/fmu/RotorDrop.fmu."""
    return os.environ.get("ROTORDROP_FMU") or os.path.join(REPO, "target", "fmu", "RotorDrop.fmu")


class FmuError(RuntimeError):
    """A simulation the FMU refused or aborted; the message holds the FMU's own log lines."""


class Runner:
    """One extracted FMU; run() simulates it with named parameters and returns numpy arrays."""

    def __init__(self, fmu_path):
        self.fmu_path = os.path.abspath(fmu_path)
        if not os.path.isfile(self.fmu_path):
            raise FileNotFoundError(f"FMU not found: {self.fmu_path} (build it with scripts/build_fmu.sh)")
        self.md = read_model_description(self.fmu_path)
        self.dir = fmpy.extract(self.fmu_path, unzipdir=tempfile.mkdtemp(prefix="rotordrop_fmu_"))
        self.by_name = {v.name: v for v in self.md.modelVariables}

    def __del__(self):
        d = getattr(self, "dir", None)
        if d and os.path.isdir(d):
            shutil.rmtree(d, ignore_errors=True)

    def start_values(self, params):
        out = {}
        for name, value in (params or {}).items():
            v = self.by_name.get(name)
            if v is None or v.causality != "parameter":
                raise KeyError(f"unknown parameter {name!r}")
            out[name] = parse_value(v, value) if isinstance(value, str) and v.type != "String" else value
            if v.type == "Enumeration" and isinstance(out[name], str):
                out[name] = parse_value(v, out[name])
        return out

    def run(self, params=None, stop_time=None, output_interval=None, outputs=None):
        """Simulates; returns {name: np.ndarray} with 'time'. Raises FmuError with the FMU's log."""
        stop = float(self.md.defaultExperiment.stopTime) if stop_time is None else float(stop_time)
        dt = float(self.md.defaultExperiment.stepSize) if output_interval is None else float(output_interval)
        outputs = ORBIT_OUTPUTS if outputs is None else list(outputs)
        log = []

        def logger(env, inst, status, cat, msg):
            log.append(msg.decode("utf-8", "replace") if isinstance(msg, bytes) else str(msg))

        try:
            res = fmpy.simulate_fmu(self.dir, model_description=self.md, stop_time=stop, output_interval=dt,
                                    start_values=self.start_values(params), output=outputs, logger=logger,
                                    validate=False)
        except Exception as e:  # fmpy raises plain Exceptions naming the failed fmi2 call
            detail = "; ".join(log[-3:])
            raise FmuError(f"{e}{': ' + detail if detail else ''}") from None
        data = {n: np.asarray(res[n], dtype=float) for n in res.dtype.names}
        for n, a in data.items():
            if not np.all(np.isfinite(a)):
                raise FmuError(f"non-finite output {n}")
        return data

    def calculated(self, params=None):
        """Calculated parameters (rotor mass, Ip, Id, free-free frequencies) for these parameters."""
        r = self.run(params, stop_time=1e-4, output_interval=1e-4, outputs=CALCULATED)
        return {n: float(r[n][0]) for n in CALCULATED}

    def max_modes(self):
        """The mesh's full flexible-mode count, read from the FMU's error for a too-large request."""
        try:
            self.run({"modes.flexible": 100000}, stop_time=1e-4, output_interval=1e-4, outputs=["rb2.rotor.x"])
        except FmuError as e:
            import re

            m = re.search(r"exceeds the (\d+) flexible modes", str(e))
            if m:
                return int(m.group(1))
            raise
        raise RuntimeError("the FMU accepted 100000 modes")


_RUNNERS = {}
_LOCK = threading.Lock()


def runner(fmu_path=None):
    """The cached Runner of this process for fmu_path (extracted once)."""
    path = os.path.abspath(fmu_path or default_fmu())
    with _LOCK:
        if path not in _RUNNERS:
            _RUNNERS[path] = Runner(path)
        return _RUNNERS[path]


# ---------------------------------------------------------------- post-processing

def spectrum(signal, dt, fmax=None, window=True):
    """One-sided amplitude spectrum of a uniformly sampled signal (mean removed, Hann window with
    amplitude correction): returns (freq [Hz], amplitude in the signal's unit)."""
    x = np.asarray(signal, dtype=float)
    x = x - x.mean()
    n = len(x)
    w = np.hanning(n) if window else np.ones(n)
    amp = np.abs(np.fft.rfft(x * w)) * 2.0 / w.sum()
    f = np.fft.rfftfreq(n, dt)
    if fmax is not None:
        keep = f <= fmax
        f, amp = f[keep], amp[keep]
    return f, amp


def spectral_peaks(f, amp, count=5, fmin=2.0, min_separation=3.0):
    """The `count` largest local maxima of amp above fmin, at least min_separation Hz apart."""
    idx = [i for i in range(1, len(amp) - 1) if amp[i] >= amp[i - 1] and amp[i] >= amp[i + 1] and f[i] >= fmin]
    idx.sort(key=lambda i: -amp[i])
    chosen = []
    for i in idx:
        if all(abs(f[i] - f[j]) >= min_separation for j in chosen):
            chosen.append(i)
        if len(chosen) == count:
            break
    return [(float(f[i]), float(amp[i])) for i in chosen]


def orbit_metrics(r, gap=300e-6, t_window=0.4):
    """Peak RB2 displacement, when it happens, and the whirl indicator.

    Whirl indicator (our definition; the paper gives none), the same as the Rust
    `rotordrop::sim::bench::whirl_indicator` used by the dynamics tests: over the last `t_window`
    fraction of the run (0.06-0.1 s of the paper's drop), the journal is in contact with the inner
    ring (penetration > 0) at least 90 % of the time AND the contact direction (journal relative
    to the inner ring) precesses backward (against the rotor's spin) by at least one full
    revolution. A whirl in sustained contact has to pass the top of the ring: at least
    sqrt(g/r)/2pi = 25 Hz with the journal centre on r = c_r + delta = 410 um, one revolution in
    0.04 s. Also reported: the precession in revolutions and the in-contact fraction.
    """
    t = r["time"]
    x, y = r["rb2.rotor.x"], r["rb2.rotor.y"]
    d = np.hypot(x, y)
    i = int(np.argmax(d))
    late = t >= t[0] + (1.0 - t_window) * (t[-1] - t[0])
    ex = x - r.get("rb2.innerRing.x", 0.0 * x)
    ey = y - r.get("rb2.innerRing.y", 0.0 * y)
    ang = np.unwrap(np.arctan2(ey[late], ex[late]))
    spin = np.sign(np.mean(r["rotor.speed"][late])) if "rotor.speed" in r else 1.0
    spin = spin if spin != 0 else 1.0
    revs = float(spin * (ang[-1] - ang[0]) / (2 * math.pi)) if len(ang) > 1 else 0.0
    contact = float(np.mean(r["rb2.contact.penetration"][late] > 0)) if "rb2.contact.penetration" in r else float("nan")
    whirl = bool(contact >= 0.9 and revs <= -1.0)
    return {
        "peak_disp_um": 1e6 * float(d[i]),
        "peak_time_s": float(t[i]),
        "late_max_disp_um": 1e6 * float(np.max(d[late])),
        "beyond_gap_fraction": float(np.mean(d[late] > gap)),
        "precession_rev": revs,
        "contact_fraction": contact,
        "whirl": whirl,
        "peak_force_N": float(np.max(r["rb2.contact.force"])) if "rb2.contact.force" in r else float("nan"),
    }


def run_case(fmu_path, case, stop_time=0.1, output_interval=1e-4):
    """One sweep case: parameters by name -> metrics; never raises (the error goes in the row)."""
    row = dict(case)
    try:
        r = runner(fmu_path).run(case, stop_time=stop_time, output_interval=output_interval)
        row.update(orbit_metrics(r, gap=float(case.get("contact.airGap", 300e-6))))
        row["error"] = ""
    except Exception as e:  # a failed case is a row with its error
        row["error"] = f"{type(e).__name__}: {e}"
    return row


# ---------------------------------------------------------------- output

def write_csv(path, columns):
    """Writes {name: array} (equal lengths) to CSV with 9 significant digits... plus header."""
    names = list(columns)
    arr = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    np.savetxt(path, arr, delimiter=",", header=",".join(names), comments="", fmt="%.9e")
    return path


def write_rows(path, rows):
    """Writes a list of dicts to CSV (union of keys, in first-seen order)."""
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow(r)
    return path


def read_rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def gap_circle(ax, gap_um=300.0, **kw):
    th = np.linspace(0, 2 * math.pi, 361)
    ax.plot(gap_um * np.cos(th), gap_um * np.sin(th), "k--", lw=0.8, label=kw.pop("label", "air gap"), **kw)


def add_common_args(ap, name):
    ap.add_argument("--fmu", default=default_fmu(), help="RotorDrop.fmu (default: $ROTORDROP_FMU or target/fmu)")
    ap.add_argument("--out", default=os.path.join("out", name), help=f"output folder (default out/{name})")
    ap.add_argument("--quick", action="store_true", help="reduced run (shorter, fewer cases) for the tests")

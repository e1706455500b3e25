"""The FMUs' shared library seen from C (issue 12, items 4, 5, 6 and 7), for each FMU the build
writes (RotorDrop.fmu and AmbController.fmu: one library serving two models).

- `tests/c/memcheck_harness.c` drives the FMI 2.0 API (instantiate, steps, FMU state get / set /
  serialize / deserialize / free, wrong calls, reset, two instances, terminate, free, dlclose)
  under valgrind memcheck: 0 errors and 0 bytes definitely lost.
- The same harness with `stale=1` also calls the API with a freed FMU state and a freed instance:
  refused, without reading freed memory.
- `tests/c/reload_harness.c` loads and unloads the library 1 000 times: resident memory is flat,
  and the library really leaves the process at each dlclose.
- `nm -D`: the library exports the FMI 2.0 co-simulation functions and the FMI 3.0 functions
  and nothing else.

The harnesses are compiled with the system C compiler (`cc`) against the FMI 2 headers that ship
in fmi-sys's crate source (found through `cargo metadata`), into a pytest temporary folder
(tests/python/c_build.py, shared with test_cosim_master.py).
valgrind is installed by scripts/ensure_deps.sh as root; when it is missing the memcheck tests
skip, except under CI (environment variable CI set, and not to 0/false/no), where a missing
valgrind is a failure.
"""
import os
import pathlib
import re
import shutil
import subprocess
import time
import xml.etree.ElementTree as ET
import zipfile

import pytest

import c_build

CFLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-O1", "-g"]

# The 25 common and 9 co-simulation functions of FMI 2.0 (standard §2.1, §4.2).
FMI2_CS_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
}
assert len(FMI2_CS_FUNCTIONS) == 34

# Memcheck run: runs of 100 communication steps of 1 ms (the drop at t = 0 and 0.1 s of contact):
# the first run, three half runs for the state checks, A after fmi2Reset and B beside it; about
# 650 steps: 6 s under valgrind on the 2-core CI machine (0.03 s natively).
MEMCHECK_STEPS = 100
MEMCHECK_H = 1e-3
VALGRIND = [
    "--tool=memcheck",
    "--error-exitcode=99",
    "--leak-check=full",
    "--errors-for-leak-kinds=definite",
    # The library is dlclose'd before the leak check: keep its symbols for the stack traces.
    "--keep-debuginfo=yes",
    "--num-callers=20",
]

# Reload: 1 000 cycles of 3 steps of 0.1 ms (about 2 s). Resident memory may grow by less than
# 1 MiB from cycle 100 to cycle 1 000. The first 100 cycles absorb one-time growth (the harness's
# stdio buffers, ld.so's bookkeeping, malloc arenas reaching their working size); after that a
# library that cleans up after itself leaves RSS flat to within a few pages, since each dlclose
# unmaps the library's own pages. 1 MiB over 900 loads is 1.2 kB per load: any leak of one more
# table than the GUID string shows. (The FMU of issue 12's commit grows by about 73 kB per load
# here, 66 MB over the 900 cycles; valgrind counts 82 kB of one-time statics lost per load.)
RELOAD_CYCLES = 1000
RELOAD_STEPS = 3
RELOAD_MAX_GROWTH = 1 << 20


# ---------------------------------------------------------------- fixtures

@pytest.fixture(scope="module")
def fmu_dir(any_fmu, tmp_path_factory) -> pathlib.Path:
    """Each FMU unzipped (RotorDrop's and AmbController's: the same library, another model)."""
    d = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(any_fmu) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="module")
def so(fmu_dir) -> pathlib.Path:
    root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
    ident = root.find("CoSimulation").get("modelIdentifier")
    p = fmu_dir / "binaries" / "linux64" / f"{ident}.so"
    assert p.is_file(), f"{p} is not in the FMU"
    return p


@pytest.fixture(scope="module")
def model(fmu_dir) -> dict:
    """GUID, resource URI and value references by kind, from modelDescription.xml."""
    root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
    kinds = {"real": [], "integer": [], "boolean": [], "string": []}
    real_outputs = []
    every = []
    for sv in root.iter("ScalarVariable"):
        vr = int(sv.get("valueReference"))
        every.append(vr)
        tag = next(c.tag for c in sv if c.tag in ("Real", "Integer", "Enumeration", "Boolean", "String"))
        if tag == "Real":
            if sv.get("causality") in ("output", "calculatedParameter"):
                kinds["real"].append(vr)
            if sv.get("causality") == "output":
                real_outputs.append(vr)
        else:
            kinds["integer" if tag == "Enumeration" else tag.lower()].append(vr)
    return {
        "guid": root.get("guid"),
        "uri": (fmu_dir / "resources").as_uri(),
        "vrs": kinds,
        "real_output": real_outputs[0],
        "unknown": max(every) + 1000,
    }


@pytest.fixture(scope="session")
def compile_c(tmp_path_factory):
    """build(name): tests/c/NAME.c compiled (tests/python/c_build.py)."""
    return c_build.compiler(tmp_path_factory.mktemp("cbin"), CFLAGS)


def under_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def valgrind_or_skip() -> str:
    v = shutil.which("valgrind")
    if v:
        return v
    if under_ci():
        pytest.fail("valgrind is missing under CI (scripts/ensure_deps.sh installs it as root)")
    pytest.skip("valgrind is not installed (scripts/ensure_deps.sh installs it as root); outside CI this skips")


# ---------------------------------------------------------------- valgrind report

def valgrind_figures(log: str) -> dict:
    errors = re.findall(r"ERROR SUMMARY: ([\d,]+) errors", log)
    definite = re.findall(r"definitely lost: ([\d,]+) bytes in ([\d,]+) blocks", log)
    no_leaks = "All heap blocks were freed -- no leaks are possible" in log
    return {
        "errors": int(errors[-1].replace(",", "")) if errors else None,
        "definitely_lost": 0 if no_leaks and not definite else
        (int(definite[-1][0].replace(",", "")) if definite else None),
        "still_reachable": sum(int(x.replace(",", "")) for x in re.findall(r"still reachable: ([\d,]+) bytes", log)),
    }


def valgrind_findings(log: str, frames: int = 8) -> str:
    """Each error of the log (invalid access, uninitialised value, definite leak...), with its
    first stack frames, addresses dropped."""
    lines = [re.sub(r"^==\d+== ?", "", l) for l in log.splitlines() if re.match(r"^==\d+==", l)]
    blocks, cur = [], []
    for l in lines + [""]:
        if l.strip():
            cur.append(l)
        elif cur:
            blocks.append(cur)
            cur = []
    keep = []
    for b in blocks:
        head = b[0]
        if re.search(r"Invalid|uninitialised|Uninitialised|Mismatched|overlap|definitely lost in loss"
                     r"|Syscall param|Jump to|Process terminating|Argument", head):
            body = [re.sub(r" \(in /[^)]*\)$", "", re.sub(r"0x[0-9A-F]+: ", "", l.strip()))
                    for l in b[1:1 + frames]]
            keep.append(head + "\n    " + "\n    ".join(body))
    return "\n".join(keep)


def harness_args(so, model, steps, extra=()):
    args = [str(so), model["uri"], model["guid"]]
    for kind, vrs in model["vrs"].items():
        if vrs:
            args.append(f"{kind}={','.join(map(str, vrs))}")
    return args + [f"unknown={model['unknown']}", f"steps={steps}", f"h={MEMCHECK_H}", *extra]


def run_memcheck(compile_c, so, model, steps=MEMCHECK_STEPS, extra=()):
    valgrind = valgrind_or_skip()
    exe = compile_c("memcheck_harness")
    args = harness_args(so, model, steps, extra)
    t0 = time.monotonic()
    r = subprocess.run([valgrind, *VALGRIND, str(exe), *args], capture_output=True, text=True, timeout=600)
    elapsed = time.monotonic() - t0
    fig = valgrind_figures(r.stderr)
    print(f"memcheck {' '.join(extra) or ''}: exit {r.returncode}, {elapsed:.1f} s, {fig}; "
          f"{r.stdout.strip().splitlines()[-1] if r.stdout.strip() else '(no output)'}")
    return r, fig, elapsed


def memcheck_problems(r, fig) -> list:
    problems = []
    harness_failures = [l for l in r.stdout.splitlines() if l.startswith("FAIL")]
    if fig["errors"] is None:
        problems.append("no valgrind ERROR SUMMARY (did the harness crash?)")
    elif fig["errors"]:
        problems.append(f"valgrind: {fig['errors']} errors")
    if fig["definitely_lost"] is None:
        problems.append("no valgrind leak summary")
    elif fig["definitely_lost"]:
        problems.append(f"valgrind: {fig['definitely_lost']} bytes definitely lost")
    if harness_failures:
        problems.append(f"{len(harness_failures)} harness checks failed")
    if r.returncode != 0 and not problems:
        problems.append(f"exit status {r.returncode}")
    return problems


def memcheck_report(r) -> str:
    return "--- harness\n" + r.stdout + "\n--- valgrind findings\n" + valgrind_findings(r.stderr)


def assert_clean(r, fig):
    problems = memcheck_problems(r, fig)
    assert not problems, "; ".join(problems) + "\n" + memcheck_report(r)


# ---------------------------------------------------------------- tests

def test_memcheck_fmi_calls_have_no_errors_and_no_definite_leaks(compile_c, so, model):
    """Instantiate, steps, FMU states, wrong calls, reset, two instances, free, dlclose under
    valgrind memcheck: every status as expected, 0 errors, 0 bytes definitely lost (after
    dlclose, a one-time static allocated on the heap and not freed at unload is definitely lost:
    that is the per-load leak of issue 12 item 4)."""
    r, fig, _ = run_memcheck(compile_c, so, model)
    assert_clean(r, fig)


def test_memcheck_freed_states_and_instances_are_refused_without_reading_them(compile_c, so, model):
    """Issue 12 item 5: fmi2SetFMUstate / fmi2FreeFMUstate with a freed state, fmi2DoStep and a
    second fmi2FreeInstance with a freed instance return fmi2Error (or nothing) without reading
    the freed memory; a stale free of an address a new instance reuses leaves the new one alive.
    Natively first (the allocator reuses the address there), then under valgrind."""
    exe = compile_c("memcheck_harness")
    native = subprocess.run([str(exe), *harness_args(so, model, 10, ("stale=1",))],
                            capture_output=True, text=True, timeout=120)
    print(f"native, stale pointers: exit {native.returncode}; {native.stdout.strip()}")
    problems, report = [], ""
    if native.returncode != 0:
        problems.append(f"native run: exit {native.returncode}")
        report += f"--- native run\n{native.stdout}{native.stderr[-2000:]}\n"
    if not shutil.which("valgrind") and not under_ci():
        assert not problems, "; ".join(problems) + "\n" + report
    r, fig, _ = run_memcheck(compile_c, so, model, steps=10, extra=("stale=1",))
    valgrind_problems = memcheck_problems(r, fig)
    if valgrind_problems:
        problems += valgrind_problems
        report += memcheck_report(r)
    assert not problems, "; ".join(problems) + "\n" + report


def test_reload_1000_times_keeps_resident_memory_flat(compile_c, so, model):
    """Issue 12 item 4: 1 000 dlopen / instantiate / steps / free / dlclose cycles; RSS grows by
    less than RELOAD_MAX_GROWTH from cycle 100 to the end, and the library really leaves the
    process at each dlclose (otherwise reloading measures nothing and this test says so)."""
    exe = compile_c("reload_harness")
    t0 = time.monotonic()
    r = subprocess.run([str(exe), str(so), model["uri"], str(RELOAD_CYCLES), model["guid"],
                        str(RELOAD_STEPS), str(model["real_output"])],
                       capture_output=True, text=True, timeout=300)
    elapsed = time.monotonic() - t0
    print(r.stdout)
    assert r.returncode == 0, f"reload harness: exit {r.returncode}\n{r.stdout}{r.stderr[-3000:]}"
    line = next(l for l in r.stdout.splitlines() if l.startswith("summary "))
    s = {k: int(v) for k, v in (kv.split("=") for kv in line.split()[1:])}
    print(f"reload: {elapsed:.1f} s")
    assert s["loaded_after_dlclose"] == 0 and s["mapped_after_dlclose"] == 0, (
        f"{so.name} stayed in the process after dlclose in {s['loaded_after_dlclose']} of "
        f"{s['cycles']} cycles (dlopen RTLD_NOLOAD found it), mapped in {s['mapped_after_dlclose']} "
        "(/proc/self/maps): glibc does not unload it (NODELETE, e.g. from `-z nodelete` or "
        "thread-local destructors registered through __cxa_thread_atexit_impl), so each dlopen "
        "reuses the loaded copy and this reload test measures nothing; check "
        "`readelf -d` (FLAGS_1 NODELETE) and thread_local values with Drop in the library"
    )
    growth = s["growth_100_to_end"]
    per_load = growth / (s["cycles"] - 100)
    assert growth < RELOAD_MAX_GROWTH, (
        f"resident memory grew by {growth} bytes from cycle 100 to {s['cycles']} "
        f"({per_load:.0f} bytes per load; RSS {s['rss_first']} after cycle 1, {s['rss_100']} after 100, "
        f"{s['rss_end']} at the end): one-time statics allocated on the heap are not freed when the "
        f"library unloads\n{r.stdout}"
    )


def test_library_exports_only_the_fmi_functions(so):
    """Issue 12 item 6: every defined dynamic symbol is one of the 34 FMI 2.0 co-simulation
    functions or one of the functions fmi3Functions.h declares (fmi-sys's `callback_log`, Rust
    symbols, ... must not leak out), and all of them are functions in the text section."""
    expected = FMI2_CS_FUNCTIONS | c_build.fmi3_function_names()
    assert len(c_build.fmi3_function_names()) == 75
    nm = shutil.which("nm")
    assert nm, "nm is missing; scripts/ensure_deps.sh installs binutils"
    r = subprocess.run([nm, "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    syms = {}
    for line in r.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2:
            kind, name = parts[-2], parts[-1]
            # 'A': absolute symbols, which a version script adds for its version nodes
            # (e.g. `ROTORDROP_1.0`); they are no code or data.
            if kind != "A":
                syms[name.split("@")[0]] = kind
    stray = sorted(f"{n} ({k})" for n, k in syms.items() if n not in expected)
    missing = sorted(expected - syms.keys())
    not_text = sorted(f"{n} ({syms[n]})" for n in expected & syms.keys() if syms[n] != "T")
    assert not stray and not missing and not not_text, (
        f"exported besides the FMI 2.0 and 3.0 functions: {stray}; missing: {missing}; not in "
        f"the text section: {not_text}"
    )


def test_memcheck_the_fmi3_api_has_no_errors_and_no_definite_leaks(compile_c, fmu, tmp_path):
    """The FMI 3.0 API of RotorDrop3.fmu (tests/c/fmi3_harness.c: configuration mode, a wrong
    structural parameter refused at initialization, reset, two instances, steps, the node array
    with a too small nValues refused, FMU states serialized, mutated and across instances, event
    mode refused, free, dlclose) under valgrind: every status as expected, 0 errors, 0 bytes
    definitely lost."""
    from fmpy import read_model_description
    fmu3 = pathlib.Path(fmu).with_name("RotorDrop3.fmu")
    d = tmp_path / "fmu3"
    with zipfile.ZipFile(fmu3) as z:
        z.extractall(d)
    md = read_model_description(str(fmu3))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    so = d / "binaries" / "x86_64-linux" / f"{md.coSimulation.modelIdentifier}.so"
    args = [str(so), md.instantiationToken, f"{d / 'resources'}/", str(vr["rotor.nodeCount"]),
            str(vr["rotor.nodes.y"]), str(vr["rb2.rotor.y"])]
    exe = compile_c("fmi3_harness")
    native = subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=120)
    print(native.stdout.strip().splitlines()[-1] if native.stdout.strip() else native.stderr)
    assert native.returncode == 0, native.stdout + native.stderr
    valgrind = valgrind_or_skip()
    r = subprocess.run([valgrind, *VALGRIND, str(exe), *args], capture_output=True, text=True, timeout=600)
    fig = valgrind_figures(r.stderr)
    print(f"memcheck fmi3: exit {r.returncode}, {fig}")
    assert_clean(r, fig)

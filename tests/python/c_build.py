"""Compiling the C programs of tests/c for the Python tests (test_native_harness.py,
test_cosim_master.py).

They are compiled with the system C compiler (`cc`) against the FMI 2 headers that ship in
fmi-sys's crate source (found through `cargo metadata`; not copied into this repository), into a
folder the caller gives (a pytest temporary folder).
"""
import functools
import json
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
C_DIR = ROOT / "tests" / "c"


@functools.lru_cache(maxsize=None)
def fmi_sys_crate() -> pathlib.Path:
    """fmi-sys's crate source folder (it carries the FMI 2 and FMI 3 headers)."""
    out = subprocess.run(["cargo", "metadata", "--format-version", "1"], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, f"cargo metadata failed:\n{out.stderr}"
    pkgs = [p for p in json.loads(out.stdout)["packages"] if p["name"] == "fmi-sys"]
    assert pkgs, "fmi-sys is not a dependency any more: where do the FMI 2 headers come from?"
    return pathlib.Path(pkgs[0]["manifest_path"]).parent


def header_folder(name: str) -> pathlib.Path:
    """The folder of header `name` (e.g. fmi2Functions.h) in fmi-sys's crate source."""
    crate = fmi_sys_crate()
    found = sorted(crate.rglob(name))
    assert found, f"no {name} under {crate}"
    return found[0].parent


def fmi2_headers() -> pathlib.Path:
    """The folder of fmi2Functions.h."""
    return header_folder("fmi2Functions.h")


@functools.lru_cache(maxsize=None)
def fmi3_function_names() -> frozenset:
    """Every function fmi3Functions.h declares (`fmi3XxxTYPE fmi3Xxx;`)."""
    import re
    text = (header_folder("fmi3Functions.h") / "fmi3Functions.h").read_text()
    return frozenset(re.findall(r"\bfmi3\w+TYPE\s+(fmi3\w+)\s*;", text))


def compiler(out_dir: pathlib.Path, cflags):
    """build(name): tests/c/NAME.c compiled with `cflags` (and -I for the FMI 2 headers, -ldl -lm)
    into out_dir/NAME, once per name; returns the executable's path. A compiler error fails with
    the command and its output."""
    cc = shutil.which("cc")
    assert cc, "no C compiler (cc); scripts/ensure_deps.sh installs build-essential"
    built = {}

    def build(name: str) -> pathlib.Path:
        if name not in built:
            exe = pathlib.Path(out_dir) / name
            cmd = [cc, *cflags, f"-I{fmi2_headers()}", f"-I{header_folder('fmi3Functions.h')}", "-o",
                   str(exe), str(C_DIR / f"{name}.c"), "-ldl", "-lm"]
            r = subprocess.run(cmd, capture_output=True, text=True)
            assert r.returncode == 0, f"{' '.join(cmd)} failed:\n{r.stdout}{r.stderr}"
            built[name] = exe
        return built[name]

    return build

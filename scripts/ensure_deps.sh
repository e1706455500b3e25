# Sourced (not run) by scripts/build_fmu.sh, scripts/test.sh, scripts/setup_venv.sh and .ci/run:
# makes sure the machine has what the build and the Python side need, so that the README's two
# commands work on a bare machine. Each step says on one line what it installs.
#
# - libclang, for fmi-sys's bindgen: as root with apt-get (libclang-dev); without root (or with
#   ROTORDROP_NO_APT=1) from the `libclang` wheel of PyPI in the project's .venv, with
#   LIBCLANG_PATH pointed at it. A libclang the caller already gives in LIBCLANG_PATH is kept.
# - python3 -m venv (python3-venv): as root with apt-get; without root, virtualenv from PyPI in
#   the user's site-packages.
# - a C compiler and nm (build-essential, binutils): as root with apt-get; without root they must
#   be there.
# - valgrind, for the memcheck test of the C harness (tests/python/test_native_harness.py): as
#   root with apt-get, with the compiler; without root (or with ROTORDROP_NO_APT=1) only a notice,
#   since the memcheck tests then skip, except under CI (CI set), where they fail.
#
# Functions only; nothing runs at source time but the definitions.

# Version of the libclang wheel used without root (the bindings' libclang.so is what matters).
ROTORDROP_LIBCLANG_WHEEL="libclang==18.1.1"

rotordrop_can_apt() {
    [[ -z "${ROTORDROP_NO_APT:-}" && "$(id -u)" == 0 ]] && command -v apt-get >/dev/null 2>&1
}

rotordrop_apt_install() {
    echo "ensure_deps: installing $* with apt-get"
    if [[ -z "${ROTORDROP_APT_UPDATED:-}" ]]; then
        DEBIAN_FRONTEND=noninteractive apt-get update -qq || return 1
        export ROTORDROP_APT_UPDATED=1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

# Whether clang-sys will find a libclang: LIBCLANG_PATH, or libclang.so / libclang-N.so(.M)
# where the system keeps them (libclang-cpp, which a fresh machine may have, is not libclang).
rotordrop_have_libclang() {
    local f
    if [[ -n "${LIBCLANG_PATH:-}" ]]; then
        for f in "$LIBCLANG_PATH"/libclang.so* "$LIBCLANG_PATH"/libclang-*.so*; do
            [[ -e "$f" && "$f" != *libclang-cpp* ]] && return 0
        done
    fi
    for f in /usr/lib/llvm-*/lib/libclang.so /usr/lib/*/libclang.so /usr/lib/*/libclang-[0-9]*.so \
        /usr/lib/libclang.so /usr/lib64/libclang.so /usr/local/lib/libclang.so; do
        [[ -e "$f" ]] && return 0
    done
    return 1
}

# The native folder of the libclang wheel in .venv, if installed there.
rotordrop_wheel_libclang_dir() {
    local d
    for d in .venv/lib/python3*/site-packages/clang/native; do
        if [[ -e "$d/libclang.so" ]]; then
            (cd "$d" && pwd)
            return 0
        fi
    done
    return 1
}

rotordrop_ensure_python_venv() {
    command -v python3 >/dev/null 2>&1 || {
        if rotordrop_can_apt; then rotordrop_apt_install python3 || return 1
        else echo "ensure_deps: python3 is missing (install Python >= 3.11)" >&2; return 1; fi
    }
    if python3 -m venv --help >/dev/null 2>&1 && python3 -c 'import ensurepip' >/dev/null 2>&1; then
        return 0
    fi
    if rotordrop_can_apt; then
        rotordrop_apt_install python3-venv
    else
        # No root: virtualenv from PyPI in the user's site-packages; setup_venv.sh uses it.
        python3 -m virtualenv --version >/dev/null 2>&1 && return 0
        echo "ensure_deps: python3-venv is missing and this is not root: installing virtualenv from PyPI (pip --user)"
        python3 -m pip install --quiet --user virtualenv
    fi
}

rotordrop_ensure_build_deps() {
    local need=()
    command -v cc >/dev/null 2>&1 || need+=(build-essential)
    command -v nm >/dev/null 2>&1 || need+=(binutils)
    if ! command -v valgrind >/dev/null 2>&1; then
        if rotordrop_can_apt; then need+=(valgrind)
        else echo "ensure_deps: valgrind is missing (installed only as root with apt-get): the memcheck tests will be skipped outside CI" >&2; fi
    fi
    if [[ ${#need[@]} -gt 0 ]]; then
        if rotordrop_can_apt; then rotordrop_apt_install "${need[@]}" || return 1
        else echo "ensure_deps: ${need[*]} missing (a C compiler and nm are needed); install them" >&2; return 1; fi
    fi
    rotordrop_have_libclang && return 0
    local dir
    if dir="$(rotordrop_wheel_libclang_dir)"; then
        rotordrop_use_wheel_libclang "$dir"
        return 0
    fi
    if rotordrop_can_apt; then
        rotordrop_apt_install libclang-dev || return 1
        rotordrop_have_libclang && return 0
        echo "ensure_deps: libclang-dev installed but no libclang.so found" >&2
        return 1
    fi
    echo "ensure_deps: libclang (for bindgen) is missing and apt-get is not available to this user: installing the $ROTORDROP_LIBCLANG_WHEEL wheel into .venv"
    rotordrop_ensure_python_venv || return 1
    ./scripts/setup_venv.sh || return 1
    .venv/bin/python -m pip install --quiet --disable-pip-version-check "$ROTORDROP_LIBCLANG_WHEEL" || return 1
    dir="$(rotordrop_wheel_libclang_dir)" || {
        echo "ensure_deps: the libclang wheel has no clang/native/libclang.so" >&2
        return 1
    }
    rotordrop_use_wheel_libclang "$dir"
    echo "ensure_deps: LIBCLANG_PATH=$LIBCLANG_PATH"
}

# The wheel's libclang has no clang resource headers (stddef.h, ...): bindgen gets the C
# compiler's own builtin include folder instead.
rotordrop_use_wheel_libclang() {
    export LIBCLANG_PATH="$1"
    local inc
    inc="$(cc -print-file-name=include 2>/dev/null)"
    if [[ -n "$inc" && -e "$inc/stddef.h" ]]; then
        export BINDGEN_EXTRA_CLANG_ARGS="${BINDGEN_EXTRA_CLANG_ARGS:+$BINDGEN_EXTRA_CLANG_ARGS }-I$inc"
    fi
}

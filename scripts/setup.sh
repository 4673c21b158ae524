#!/usr/bin/env bash
# One-time set-up on a fresh machine: libclang for bindgen, qemu-user for the baseline-CPU test,
# a Python venv with fmpy, pytest and matplotlib, the design-study package, and zig with cargo-zigbuild (from the Python package index)
# for the portable FMU build against glibc 2.17. Idempotent: a second run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
# bindgen loads libclang at build time.
# (libclang-cpp alone, which other LLVM packages bring, is not enough: bindgen needs libclang.so.)
if ! ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/llvm-*/lib/libclang-[0-9]*.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* >/dev/null 2>&1; then
  need_apt+=(libclang-dev)
fi
# fmu-tests/test_portability.py loads and steps the FMU on an emulated baseline x86_64 CPU.
if ! command -v qemu-x86_64 >/dev/null 2>&1; then
  need_apt+=(qemu-user)
fi
if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
  need_apt+=(python3-venv)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "setup: installing ${need_apt[*]} with apt-get"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}"
fi

if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  python3 -m venv .venv
fi
if ! .venv/bin/python -c 'import fmpy, pytest, matplotlib' >/dev/null 2>&1; then
  echo "setup: installing Python test requirements into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -r fmu-tests/requirements.txt
fi

# The FMU's cdylib is linked by zig against glibc 2.17 (src/bin/package-fmu.rs).
ZIGLANG_VERSION=0.15.2
CARGO_ZIGBUILD_VERSION=0.24.1
if [ "$(.venv/bin/python -m ziglang version 2>/dev/null)" != "$ZIGLANG_VERSION" ] \
  || [ "$(.venv/bin/cargo-zigbuild --version 2>/dev/null)" != "cargo-zigbuild $CARGO_ZIGBUILD_VERSION" ]; then
  echo "setup: installing zig $ZIGLANG_VERSION and cargo-zigbuild $CARGO_ZIGBUILD_VERSION into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check \
    "ziglang==$ZIGLANG_VERSION" "cargo-zigbuild==$CARGO_ZIGBUILD_VERSION"
fi

# The design-study package (python/turborotor_studies) and its requirements.
if ! .venv/bin/python -c 'import turborotor_studies, dask, distributed, pyarrow, pandas, scipy, SALib, matplotlib' >/dev/null 2>&1; then
  echo "setup: installing python/turborotor_studies into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -e python/turborotor_studies
fi

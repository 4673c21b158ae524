#!/usr/bin/env bash
# One-time set-up on a fresh machine: libclang for bindgen, a Python venv with fmpy and pytest.
# Idempotent: a second run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
# bindgen loads libclang at build time.
if ! ls /usr/lib/llvm-*/lib/libclang*.so* >/dev/null 2>&1 && ! ls /usr/lib/x86_64-linux-gnu/libclang*.so* >/dev/null 2>&1; then
  need_apt+=(libclang-dev)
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
if ! .venv/bin/python -c 'import fmpy, pytest' >/dev/null 2>&1; then
  echo "setup: installing Python test requirements into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -r fmu-tests/requirements.txt
fi
# >>> turborotor-studies: the design-study package (python/turborotor_studies) and its requirements
if ! .venv/bin/python -c 'import turborotor_studies, dask, distributed, pyarrow, pandas, scipy, SALib, matplotlib' >/dev/null 2>&1; then
  echo "setup: installing python/turborotor_studies into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -e python/turborotor_studies
fi
# <<< turborotor-studies

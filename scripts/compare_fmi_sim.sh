#!/usr/bin/env bash
# Runs the packaged FMU in a second independent importer, fmi-sim (the Rust FMI simulator from the
# crate registry), and compares its CSV with fmpy's on the same grid (fmu-tests/test_fmi_sim.py).
# Not part of scripts/test.sh: `cargo install fmi-sim` compiles Apache Arrow, which takes longer
# than the whole test suite. Installs fmi-sim once into target/tools (a second run only checks).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

FMI_SIM_VERSION=0.7.0
FMI_SIM=target/tools/bin/fmi-sim
if [ "$("$FMI_SIM" --version 2>/dev/null)" != "fmi-sim $FMI_SIM_VERSION" ]; then
  echo "compare_fmi_sim: cargo install fmi-sim $FMI_SIM_VERSION into target/tools"
  cargo install --locked --quiet fmi-sim --version "$FMI_SIM_VERSION" --root target/tools
fi

cargo run --release --quiet --features packager --bin package-fmu
TURBOROTOR_FMI_SIM="$PWD/$FMI_SIM" .venv/bin/python -m pytest -q -rs fmu-tests/test_fmi_sim.py

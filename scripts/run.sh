#!/usr/bin/env bash
# Builds the FMU and runs the main job on the embedded reference turbocharger: the undamped
# critical speeds with their energy distribution, then a short nonlinear FMU simulation at
# 100,000 rpm through fmpy with a summary of orbits, ring speeds and friction.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --release --quiet --features packager --bin package-fmu
# The packager's feature here too: the library compiled for package-fmu serves the CLI as well.
cargo run --release --quiet --features packager --bin turborotor -- critical-speeds
.venv/bin/python scripts/simulate_fmu.py

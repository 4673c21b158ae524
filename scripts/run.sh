#!/usr/bin/env bash
# Builds the FMU and runs the main job on the embedded reference turbocharger: prints the
# critical speeds and a short FMU simulation summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --release --quiet --bin package-fmu
cargo run --release --quiet --bin turborotor -- critical-speeds

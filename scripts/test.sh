#!/usr/bin/env bash
# Runs every test: Rust unit and integration tests (release mode: the numerical tests are heavy),
# then packages the FMU and runs the fmpy tests in fmu-tests/ against it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== packaging target/fmu/TurboRotor.fmu"
cargo run --release --quiet --bin package-fmu

echo "== cargo test --release"
cargo test --release

if ls fmu-tests/test_*.py >/dev/null 2>&1; then
  echo "== pytest fmu-tests"
  .venv/bin/python -m pytest -q fmu-tests
fi

echo "== pytest python/turborotor_studies" && .venv/bin/python -m pytest -q python/turborotor_studies/tests

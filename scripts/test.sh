#!/usr/bin/env bash
# Runs every test: Rust unit and integration tests (release mode: the numerical tests are heavy),
# then packages the FMU (the portable zig build, src/bin/package-fmu.rs) and runs the fmpy tests in
# fmu-tests/ against it. Each phase prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."

phase() {
  local start=$SECONDS
  "$@"
  echo "== ($((SECONDS - start)) s: $*)"
}

phase bash scripts/setup.sh

echo "== packaging target/fmu/TurboRotor.fmu"
phase cargo run --release --quiet --features packager --bin package-fmu

# With the packager's feature, so that the library compiled for package-fmu serves the tests too.
echo "== cargo test --release --features packager"
phase cargo test --release --features packager

if ls fmu-tests/test_*.py >/dev/null 2>&1; then
  echo "== pytest fmu-tests"
  phase .venv/bin/python -m pytest -q fmu-tests
fi

echo "== pytest python/turborotor_studies" && .venv/bin/python -m pytest -q python/turborotor_studies/tests

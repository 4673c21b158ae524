#!/usr/bin/env bash
# Regenerates the PNG figures in this folder from the CLI's plots of the built-in reference
# turbocharger with default options. Run from the repository root:
#   bash docs/figures/regenerate.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --bin turborotor --example svg_to_png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cli=target/release/turborotor
"$cli" campbell --plot "$tmp/campbell.svg" >/dev/null
"$cli" runup --plot "$tmp/runup-waterfall.svg" >/dev/null
"$cli" transient --plot "$tmp/transient-orbits-spectrum.svg" >/dev/null
"$cli" eigen --plot "$tmp/mode-shapes.svg" >/dev/null
pairs=()
for svg in "$tmp"/*.svg; do
  pairs+=("$svg" "docs/figures/$(basename "${svg%.svg}").png")
done
target/release/examples/svg_to_png "${pairs[@]}"
# The turbo-lag co-simulation figure (fmpy master, the packaged FMU in free-shaft mode).
cargo run --release --quiet --features packager --bin package-fmu
.venv/bin/python examples/turbo_lag.py --out "$tmp/turbo-lag" >/dev/null
cp "$tmp/turbo-lag/turbo-lag.png" docs/figures/turbo-lag.png

"""Shared fixtures: the built FMU and CLI (as scripts/test.sh leaves them), small study files."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest

from turborotor_studies.engine import RunOptions, Study, Tools, run_study
from turborotor_studies.store import read_results

REPO = Path(__file__).resolve().parents[3]

# A short study: 0.02 s transients keep the suite within CI's time on a loaded 2-core machine.
SMALL_STUDY = """
[study]
name = "small"
method = "lhs"
samples = 16
seed = 7

[transient]
speeds = ["80000 rpm", "120000 rpm"]
duration = "0.02 s"
step = "1 ms"
outputs = ["probe[1].orbit_diameter", "whirl.frequency_ratio", "total_friction_power",
           "turbine_bearing.outer_eccentricity"]

[stability]
speeds = "60000 rpm:120000 rpm:3"
modes = 4

[[parameter]]
name = "turbine_bearing.inner_clearance"
distribution = "normal"
mean = "1.0 mil"
std = "0.08 mil"
low = "0.8 mil"
high = "1.2 mil"

[[parameter]]
name = "compressor_bearing.outer_clearance"
distribution = "uniform"
low = "1.8 mil"
high = "2.2 mil"

[[parameter]]
name = "unbalance_scale"
distribution = "triangular"
low = 0.5
mode = 1.0
high = 2.0

[[limit]]
output = "probe[1].orbit_diameter"
max = "1.5 mil"

[[limit]]
output = "stability.min_log_dec"
min = -1.5
"""


@pytest.fixture(scope="session")
def tools() -> Tools:
    fmu = os.environ.get("TURBOROTOR_FMU", str(REPO / "target" / "fmu" / "TurboRotor.fmu"))
    binary = os.environ.get("TURBOROTOR_BIN", str(REPO / "target" / "release" / "turborotor"))
    for path, how in ((fmu, "cargo run --release --bin package-fmu"), (binary, "cargo build --release --bin turborotor")):
        if not Path(path).exists():
            pytest.fail(f"{path} is missing: run `{how}` first")
    return Tools.locate(fmu, binary)


@pytest.fixture(scope="session")
def catalog(tools: Tools):
    return tools.catalog()


def write(tmp_path: Path, text: str, name: str = "study.toml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


@pytest.fixture
def small_spec(tmp_path: Path) -> Path:
    return write(tmp_path, SMALL_STUDY)


@pytest.fixture(scope="session")
def serial(tmp_path_factory, tools) -> tuple[Study, list[dict], Path]:
    """The small study run in this process, one FMU instance reused for every run."""
    base = tmp_path_factory.mktemp("serial")
    study = Study.load(write(base, SMALL_STUDY), tools)
    written = run_study(study, base / "out", RunOptions(workers=0, progress=False))
    assert written == len(study.tasks) == 16 * 3
    return study, read_results(base / "out").to_pylist(), base / "out"

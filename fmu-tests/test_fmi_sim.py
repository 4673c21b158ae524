"""A second, independent importer: fmi-sim (the Rust FMI simulator from the crate registry) runs
the packaged FMU in co-simulation, and its CSV must equal fmpy's on the same grid.

Both importers instantiate, call fmi2SetupExperiment with the default experiment's tolerance and
the same start and stop time, set the same start value, and step with the same communication points:
the grid is h = 2**-11 s, exact in binary, so `start + k h` (both importers' way of computing the
next point) is exact and every fmi2DoStep gets bit-identical arguments. The FMU is deterministic,
so the outputs must be equal to the last bit: the tolerance is zero, and any difference means an
importer passed other values or the CSV lost digits (fmi-sim writes shortest round-trip decimals).

fmi-sim is not installed by scripts/setup.sh (`cargo install fmi-sim` compiles Apache Arrow, too
slow for CI): run `bash scripts/compare_fmi_sim.sh`, which installs it into target/tools and runs
this file. Without fmi-sim (or $TURBOROTOR_FMI_SIM) the test is skipped.
"""

from __future__ import annotations

import csv
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

REPO = pathlib.Path(__file__).resolve().parent.parent
STEP = 2.0**-11  # 0.48828125 ms
STEPS = 20
SPEED = 9000.0 * np.pi / 3.0  # rad/s: 90,000 rpm, off the default 100,000 rpm


def _fmi_sim() -> str | None:
    explicit = os.environ.get("TURBOROTOR_FMI_SIM")
    if explicit:
        return explicit
    local = REPO / "target" / "tools" / "bin" / "fmi-sim"
    return str(local) if local.is_file() else shutil.which("fmi-sim")


@pytest.fixture(scope="module")
def fmi_sim():
    program = _fmi_sim()
    if program is None:
        pytest.skip("fmi-sim is not installed: `bash scripts/compare_fmi_sim.sh` installs it and runs this test")
    return program


def _read_csv(path: pathlib.Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(x) for x in row] for row in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(header)}


def test_fmi_sim_equals_fmpy_on_the_same_grid(fmu_path, model_description, fmi_sim, tmp_path):
    stop = STEPS * STEP
    out = tmp_path / "fmi-sim.csv"
    command = [fmi_sim, "--model", str(fmu_path), "--output-file", str(out), "co-simulation",
               "-s", "0", "-f", repr(stop), "--output-interval", repr(STEP),
               "--init-values", f"shaft.speed={SPEED!r}"]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, (command, result.stdout[-2000:], result.stderr[-2000:])
    theirs = _read_csv(out)

    outputs = [v.name for v in model_description.modelVariables if v.causality == "output"]
    ours = simulate_fmu(str(fmu_path), fmi_type="CoSimulation", start_time=0.0, stop_time=stop,
                        output_interval=STEP, output=outputs, start_values={"shaft.speed": SPEED})

    assert np.array_equal(theirs["time"], ours["time"]), (theirs["time"], ours["time"])
    assert len(ours["time"]) == STEPS + 1
    compared = [name for name in outputs if name in theirs]
    assert len(compared) == len(outputs), sorted(set(outputs) - set(theirs))
    for name in compared:
        assert np.array_equal(theirs[name], ours[name]), (name, theirs[name] - ours[name])
    # The run did something: the rotor moved and the films carried load.
    assert np.ptp(ours["probe[1].x"]) > 0.0
    assert ours["total_friction_power"][-1] > 0.0

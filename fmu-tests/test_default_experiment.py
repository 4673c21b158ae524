"""The FMU's default experiment as `scripts/run.sh` prints it and the README shows it: the printed
figures against the run they come from, and that run against a converged run of the same
experiment (explicit Dormand-Prince 5(4) at rtol 1e-7, which rtol 1e-6 and 1e-9 reproduce)."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import REPO

NUMBER = re.compile(r"-?\d+(?:\.\d+)?")


def _figures(fmu_path, rtol=None):
    """p-p x and y of the five probes over the second half, then per bearing the final inner and
    outer eccentricity and friction power: the figures `scripts/simulate_fmu.py` prints."""
    md = read_model_description(str(fmu_path))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    start = {"solver.relative_tolerance": rtol} if rtol else {}
    res = simulate_fmu(str(fmu_path), output=outputs, start_values=start)
    t = res["time"]
    late = t >= t[0] + 0.5 * (t[-1] - t[0])
    pp = [np.ptp(res[f"probe[{k}].{c}"][late]) for k in range(1, 6) for c in "xy"]
    bearings = [
        res[f"{b}.{q}"][-1]
        for b in ("compressor_bearing", "turbine_bearing")
        for q in ("inner_eccentricity", "outer_eccentricity", "friction_power")
    ]
    return np.array(pp), np.array(bearings)


def _readme_block():
    text = (REPO / "README.md").read_text()
    start = text.index("TurboRotor.fmu (...): simulated")
    return text[start:text.index("```", start)].strip().splitlines()


def _same_numbers(shown, printed):
    """Every number of the README line within one unit of its last digit of the printed one."""
    a, b = NUMBER.findall(shown), NUMBER.findall(printed)
    if len(a) != len(b) or NUMBER.sub("#", shown) != NUMBER.sub("#", printed):
        return False
    for x, y in zip(a, b):
        unit = 10.0 ** -len(x.partition(".")[2])
        if abs(float(x) - float(y)) > unit * (1 + 1e-9):
            return False
    return True


def test_the_readme_shows_what_run_sh_prints(fmu_path):
    out = subprocess.run(
        [sys.executable, str(REPO / "scripts" / "simulate_fmu.py")],
        capture_output=True, text=True, check=True,
        env={**os.environ, "TURBOROTOR_FMU": str(fmu_path)},
    ).stdout.strip().splitlines()
    shown = _readme_block()
    assert len(out) == len(shown), out
    # The first line names the FMU's GUID, shown as "...".
    assert re.sub(r"\(\{?[0-9a-fA-F-]+\}?\)", "(...)", out[0]) == shown[0]
    for s, o in zip(shown[1:], out[1:]):
        assert _same_numbers(s, o), f"README: {s}\nprinted: {o}"


@pytest.fixture(scope="module")
def converged(fmu_path):
    return _figures(fmu_path, 1e-7)


def test_the_reference_run_is_converged(fmu_path, converged):
    for rtol in (1e-6, 1e-9):
        pp, bearings = _figures(fmu_path, rtol)
        np.testing.assert_allclose(pp, converged[0], rtol=1e-5)
        np.testing.assert_allclose(bearings, converged[1], rtol=1e-5)


def test_the_default_experiment_against_the_converged_run(fmu_path, converged):
    # 0.01 s from the centred rotor is the start-up transient: the figures are one instant (or
    # a half-run window) of it and move with the start-up orbit's phase. At the default
    # tolerance, 3e-3: p-p within 5 % (measured 0.03-4.4 %), the final eccentricities within
    # 10 % (1.2-9.5 %) and friction powers within 8 % (1.6 and 7.0 %).
    pp, bearings = _figures(fmu_path)
    np.testing.assert_allclose(pp, converged[0], rtol=0.05)
    eps = [0, 1, 3, 4]
    np.testing.assert_allclose(bearings[eps], converged[1][eps], rtol=0.10)
    np.testing.assert_allclose(bearings[[2, 5]], converged[1][[2, 5]], rtol=0.08)
    # solver.relative_tolerance = 1e-4 brings every figure within 1 % (measured 0.74 %) at the
    # same cost for this short run.
    pp, bearings = _figures(fmu_path, 1e-4)
    np.testing.assert_allclose(pp, converged[0], rtol=0.01)
    np.testing.assert_allclose(bearings, converged[1], rtol=0.01)

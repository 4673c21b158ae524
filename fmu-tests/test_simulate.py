"""fmpy's high-level simulate_fmu: default settings, output intervals, inputs over time
(checklist sections 4 and 9)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

OUTPUTS = ["probe[1].x", "probe[5].y", "compressor_bearing.outer_eccentricity",
           "turbine_bearing.force_y", "total_friction_power"]


def _finite(result):
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name


def test_default_experiment(fmu_path):
    result = simulate_fmu(str(fmu_path), output=OUTPUTS)
    assert result["time"][0] == 0.0
    assert result["time"][-1] == pytest.approx(0.01, abs=1e-12)
    assert len(result) == 101  # DefaultExperiment stepSize 1e-4 as output interval
    _finite(result)


@pytest.mark.parametrize("interval", [1e-4, 2.5e-4, 3e-4])
def test_output_intervals_reach_stop_time(fmu_path, interval):
    # 3e-4 does not divide 3e-3 * (1 + 1/3): the last step is shorter and must still be taken.
    stop = 0.004
    result = simulate_fmu(str(fmu_path), stop_time=stop, output_interval=interval, output=OUTPUTS)
    assert result["time"][-1] == pytest.approx(stop, abs=1e-12)
    steps = np.diff(result["time"])
    assert np.all(steps > 0)
    assert np.all(steps <= interval * (1 + 1e-9))
    _finite(result)


def test_input_signal_is_applied(fmu_path):
    signal = np.array(
        [(0.0, 9000.0), (0.001, 9000.0), (0.001, 12000.0), (0.003, 12000.0)],
        dtype=[("time", np.float64), ("shaft.speed", np.float64)],
    )
    result = simulate_fmu(str(fmu_path), stop_time=0.003, output_interval=2.5e-4, input=signal,
                          output=["shaft.speed"] + OUTPUTS)
    before = result["shaft.speed"][result["time"] < 0.001 - 1e-9]
    after = result["shaft.speed"][result["time"] > 0.001 + 1e-9]
    assert np.all(before == 9000.0)
    assert np.all(after == 12000.0)
    _finite(result)


def test_start_values_in_display_units(fmu_path):
    result = simulate_fmu(str(fmu_path), stop_time=0.001, output_interval=5e-4,
                          start_values={"shaft.speed": (60000.0, "rpm"), "unbalance_scale": 2.0},
                          output=["shaft.speed"])
    assert result["shaft.speed"][0] == pytest.approx(60000.0 / 9.549296585513721, rel=1e-12)


def test_repeated_runs_are_identical(fmu_path):
    a = simulate_fmu(str(fmu_path), stop_time=0.002, output_interval=2e-4, output=OUTPUTS)
    b = simulate_fmu(str(fmu_path), stop_time=0.002, output_interval=2e-4, output=OUTPUTS)
    for name in OUTPUTS:
        assert np.array_equal(a[name], b[name]), name

"""The turbo-lag coupling: the mean-value model's laws, its loss-free integrator against a closed
form, the time-to-speed measure, and a short coupled run through the FMU whose speed gain is the
integral of the torques it was given less the bearings' friction torques it reports."""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from turborotor_studies.turbo_lag import (
    Compressor,
    EngineLoadStep,
    ExhaustState,
    MeanValueTurbo,
    Turbine,
    spool_up,
    spool_up_without_losses,
    time_to_fraction,
    time_to_speed,
)

REPO = Path(__file__).resolve().parents[3]
FMU = Path(os.environ.get("TURBOROTOR_FMU", REPO / "target" / "fmu" / "TurboRotor.fmu"))


def test_turbine_efficiency_parabola_and_power():
    turbine = Turbine()
    gas = ExhaustState(0.1, 1050.0, 1.8)
    drop = turbine.isentropic_drop(gas)
    assert drop == pytest.approx(1150.0 * 1050.0 * (1.0 - 1.8 ** (-0.33 / 1.33)), rel=1e-12)
    c0 = math.sqrt(2.0 * drop)
    optimal = turbine.optimal_speed_ratio * c0 / turbine.tip_radius
    assert turbine.efficiency(optimal, gas) == pytest.approx(turbine.peak_efficiency, rel=1e-12)
    assert turbine.efficiency(2.0 * optimal, gas) == pytest.approx(0.0, abs=1e-12)
    assert turbine.efficiency(0.5 * optimal, gas) == pytest.approx(0.75 * turbine.peak_efficiency, rel=1e-12)
    w = 0.8 * optimal
    assert turbine.torque(w, gas) * w == pytest.approx(turbine.efficiency(w, gas) * 0.1 * drop, rel=1e-12)


def test_load_step_lags_with_the_manifold_time_constant():
    engine = EngineLoadStep(step_time=0.3, manifold_lag=0.1)
    assert engine.exhaust(0.3) == engine.part_load
    gas = engine.exhaust(0.4)
    a, b = engine.part_load.mass_flow, engine.full_load.mass_flow
    assert gas.mass_flow == pytest.approx(a + (1.0 - math.exp(-1.0)) * (b - a), rel=1e-12)


def test_balanced_speed_balances_the_torques():
    turbo = MeanValueTurbo()
    w = turbo.balanced_speed(turbo.engine.full_load, loss=0.02)
    tt, tc = turbo.torques(10.0, w)
    assert tt - tc == pytest.approx(0.02, abs=1e-9)


@dataclass(frozen=True)
class CompressorOnly:
    """No turbine: I domega/dt = -k omega^2, so omega = omega0 / (1 + k omega0 t / I)."""

    compressor: Compressor = Compressor(6.5e-9)

    def torques(self, t: float, speed: float) -> tuple[float, float]:
        return 0.0, self.compressor.torque(speed)


def test_loss_free_integration_matches_the_closed_form():
    ip, w0, k = 1.1378e-4, 12000.0, 6.5e-9
    t, w = spool_up_without_losses(CompressorOnly(), ip, w0, 1.0, step=1e-3)
    exact = w0 / (1.0 + k * w0 * t / ip)
    assert np.max(np.abs(w - exact) / exact) < 1e-9


def test_time_to_speed_of_a_first_order_rise():
    tau, t_step = 0.4, 0.3
    t = np.linspace(0.0, 6.0, 6001)
    w = 100.0 + 50.0 * np.where(t > t_step, 1.0 - np.exp(-(t - t_step) / tau), 0.0)
    # 140 is 80 % of the rise: tau ln 5.
    assert time_to_speed(t, w, 140.0, t_step) == pytest.approx(tau * math.log(5.0), abs=1e-5)
    final = w[-1]
    rise = (0.9 * final - 100.0) / 50.0
    assert time_to_fraction(t, w, 0.9, t_step) == pytest.approx(-tau * math.log(1.0 - rise), abs=1e-5)
    assert math.isnan(time_to_speed(t, w, 200.0, t_step))


def test_coupled_spool_up_gains_the_integral_of_its_net_torque():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `cargo run --release --features packager --bin package-fmu` first")
    turbo = MeanValueTurbo(engine=EngineLoadStep(step_time=0.0, manifold_lag=0.02))
    start = turbo.balanced_speed(turbo.engine.part_load)
    h = 1e-3
    trace = spool_up(FMU, turbo, start, 0.15, step=h)
    # Torques held over each step from its start; friction torques at the points (trapezoid).
    drive = h * np.sum(trace.turbine_torque[:-1] - trace.compressor_torque[:-1])
    friction = h * np.sum(0.5 * (trace.friction_torque[1:] + trace.friction_torque[:-1]))
    gained = trace.speed[-1] - trace.speed[0]
    assert gained > 500.0
    assert gained == pytest.approx((drive - friction) / trace.polar_moment, rel=2e-3)
    assert np.all(trace.friction_torque[1:] > 0.0)
    lossless = spool_up_without_losses(turbo, trace.polar_moment, start, 0.15)[1]
    assert trace.speed[-1] < lossless[-1]


ROW = re.compile(r"([\d,]+) rpm\s+([\d.]+) s\s+([\d.]+) s\s+([\d.]+) W$")


def table_rows(text: str) -> list[list[float]]:
    """The figures of the rows after the header line `run ... final speed ...`."""
    start = text.index("run                                   final speed")
    lines = text[start:].splitlines()[1:4]
    return [[float(x.replace(",", "")) for x in ROW.search(line.strip()).groups()] for line in lines]


def test_the_readme_table_is_what_the_example_prints(tmp_path):
    """examples/turbo_lag.py against the README's table: speeds to 0.05 %, times to 5 ms, friction
    to 1 % (the runs take about 10 s)."""
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing")
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, str(REPO / "examples" / "turbo_lag.py"), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=300, check=True,
    ).stdout
    printed = table_rows(out)
    published = table_rows((REPO / "README.md").read_text())
    for g, w in zip(printed, published, strict=True):
        assert g[0] == pytest.approx(w[0], rel=5e-4)
        assert g[1] == pytest.approx(w[1], abs=5e-3)
        assert g[2] == pytest.approx(w[2], abs=5e-3)
        assert g[3] == pytest.approx(w[3], rel=1e-2, abs=1.0)
    assert (tmp_path / "turbo-lag.png").stat().st_size > 10_000

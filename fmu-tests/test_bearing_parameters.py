"""Bearing and unbalance parameters: film clearances, ring spin from the torque balance, unbalance
phase shifts. Each is checked through an exact relation of the outputs or against the CLI on the
same model, and parameters the model cannot take are refused with a logged message."""

import json
import math
import subprocess

import numpy as np

from conftest import REPO, errors_logged

SPEED = 100_000 / 60 * 2 * math.pi
H = 5e-5
MIL = 25.4e-6
REFERENCE = REPO / "resources" / "reference-turbo.toml"
CLI = REPO / "target" / "release" / "turborotor"


def _cli_transient(model, *options):
    """`turborotor transient --json` on `model` at SPEED."""
    assert CLI.exists(), f"{CLI} is missing: build it with `cargo build --release`"
    out = subprocess.run(
        [str(CLI), "transient", "--model", str(model), "--speed", f"{SPEED}rad/s", *options,
         "--json"],
        check=True, capture_output=True, text=True, timeout=300,
    )
    return json.loads(out.stdout)


def _run(slave_factory, vrs, outputs, reals=None, booleans=None, strings=None, n=200, step=H):
    s = slave_factory()
    if strings:
        s.fmu.setString([vrs[k] for k in strings], list(strings.values()))
    if booleans:
        s.fmu.setBoolean([vrs[k] for k in booleans], list(booleans.values()))
    values = {vrs["shaft.speed"]: SPEED}
    values.update({vrs[k]: v for k, v in (reals or {}).items()})
    s.init(reals=values)
    return s.run([vrs[x] for x in outputs], 0.0, step, n), s


def test_clearance_parameters_set_the_radial_film_clearances(slave_factory, vrs):
    out = ["compressor_bearing.inner_min_film", "compressor_bearing.inner_eccentricity",
           "compressor_bearing.outer_min_film", "compressor_bearing.outer_eccentricity",
           "turbine_bearing.inner_min_film", "turbine_bearing.inner_eccentricity"]

    def clearances(rows):
        # h_min = C (1 - eps) for every film, at every step.
        return [rows[:, k] / (1.0 - rows[:, k + 1]) for k in (0, 2, 4)]

    rows, _ = _run(slave_factory, vrs, out)
    default = clearances(rows)
    assert np.allclose(default[0], 1.0 * MIL, rtol=1e-9)  # 2 mil diametral
    assert np.allclose(default[1], 2.0 * MIL, rtol=1e-9)  # 4 mil diametral
    rows, s = _run(slave_factory, vrs, out, reals={
        "compressor_bearing.inner_clearance": 1.5 * MIL,
        "compressor_bearing.outer_clearance": 3.0 * MIL,
    })
    changed = clearances(rows)
    assert np.allclose(changed[0], 1.5 * MIL, rtol=1e-9)
    assert np.allclose(changed[1], 3.0 * MIL, rtol=1e-9)
    # The turbine bearing keeps the model's clearance.
    assert np.allclose(changed[2], 1.0 * MIL, rtol=1e-9)
    assert s.fmu.getReal([vrs["compressor_bearing.inner_clearance"]])[0] == 1.5 * MIL


def test_torque_balance_parameter_lets_the_ring_spin_find_its_speed(slave_factory, vrs):
    # The rings spin up from rest to their steady torque balance; the steady ratios are those of
    # `turborotor transient --ring-speed torque-balance` on the same model, started from the static
    # equilibrium (ring spins from the torque balance there) and averaged over its analysis
    # window: another start, another path through the library, the same limit cycle.
    out = ["compressor_bearing.ring_speed_ratio_actual", "turbine_bearing.ring_speed_ratio_actual"]
    rows, _ = _run(slave_factory, vrs, out, n=100)
    assert np.all(rows[-1] == 0.2)
    flags = {"compressor_bearing.ring_torque_balance": True,
             "turbine_bearing.ring_torque_balance": True}
    step, duration = 1e-3, 2.0
    rows, s = _run(slave_factory, vrs, out, booleans=flags, strings={"model_file": str(REFERENCE)},
                   step=step, n=round(duration / step))
    assert s.fmu.getBoolean([vrs[k] for k in flags]) == [True, True]
    cli = _cli_transient(REFERENCE, "--ring-speed", "torque-balance", "--start", "equilibrium",
                         "--duration", f"{duration}s")
    assert [b["name"] for b in cli["bearings"]] == ["compressor_bearing", "turbine_bearing"]
    assert cli["start"] == "static-equilibrium"
    half = len(rows) // 2
    for k, bearing in enumerate(cli["bearings"]):
        # A state: it spins up from rest, then holds still over the second half of the run.
        assert rows[0, k] < 0.1 * rows[-1, k], rows[:, k]
        late = rows[half:, k]
        assert abs(late[: half // 2].mean() - late[half // 2:].mean()) < 1e-4 * late.mean()
        want = bearing["ring_speed_ratio_mean"]
        assert abs(late.mean() - want) < 0.01 * want, (bearing["name"], late.mean(), want)


def test_unbalance_phase_shift_of_pi_mirrors_the_orbit(slave_factory, vrs):
    # Without gravity the films and the Alford coupling are isotropic, so turning every unbalance
    # by pi turns the whole motion by pi: x, y -> -x, -y.
    out = ["probe[1].x", "probe[1].y", "probe[5].x", "probe[5].y"]
    base, _ = _run(slave_factory, vrs, out, reals={"gravity": 0.0})
    turned, _ = _run(slave_factory, vrs, out, reals={
        "gravity": 0.0,
        "unbalance[1].phase_shift": math.pi,
        "unbalance[2].phase_shift": math.pi,
    })
    scale = np.abs(base).max()
    assert scale > 1e-6
    assert np.abs(turned + base).max() < 1e-6 * scale
    # One wheel turned alone changes the orbit.
    one, _ = _run(slave_factory, vrs, out, reals={"gravity": 0.0, "unbalance[1].phase_shift": 1.0})
    assert np.abs(one - base).max() > 1e-3 * scale


def test_phase_shift_of_a_missing_unbalance_is_refused(slave_factory, vrs, tmp_path):
    # The reference turbo with its turbine-wheel unbalance removed: one unbalance left.
    text = (REPO / "resources" / "reference-turbo.toml").read_text()
    second = '[[unbalance]]\nz = "4.70 in"\nmagnitude = "0.005 oz*in"\nphase = "90 deg"\n'
    assert second in text
    model = tmp_path / "one-unbalance.toml"
    model.write_text(text.replace(second, ""))
    s = slave_factory()
    s.fmu.setString([vrs["model_file"]], [str(model)])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setReal([vrs["unbalance[2].phase_shift"], vrs["shaft.speed"]], [0.5, SPEED])
    status = s.raw("fmi2ExitInitializationMode", s.component)
    if status == 0:
        status = s.raw("fmi2DoStep", s.component, 0.0, H, 1)
    assert status == 3, status  # fmi2Error
    messages = [m["message"] for m in errors_logged()]
    assert any("unbalance[2].phase_shift" in m and "has 1 unbalance" in m for m in messages), messages
    # The first unbalance can still be turned.
    s2 = slave_factory()
    s2.fmu.setString([vrs["model_file"]], [str(model)])
    s2.init(reals={vrs["unbalance[1].phase_shift"]: 0.5, vrs["shaft.speed"]: SPEED})
    rows = s2.run([vrs["probe[1].x"]], 0.0, H, 10)
    assert np.all(np.isfinite(rows))

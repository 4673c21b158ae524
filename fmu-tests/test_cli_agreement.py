"""One path for the CLI and the FMU: `turborotor transient` and the FMU run the same model file,
as written, at the same speed and settings, and agree on the ring speeds, the friction and the
orbit within 0.5 %.

The FMU takes communication steps of 1 ms, the interval at which the CLI lands its integrator
between the samples it interpolates; its running outputs sample the probes every 10 us, as the
CLI does, over a trailing window from the probe's settle time on, the CLI's p-p interval."""

import json
import math
import subprocess

import numpy as np
import pytest

from conftest import REPO

CLI = REPO / "target" / "release" / "turborotor"
TOLERANCE = 0.005
SAMPLE = 1e-5

# model file, speed [rpm], duration [s], FMU communication step [s]
CASES = {
    "reference-turbo": (REPO / "resources" / "reference-turbo.toml", 100_000.0, 0.2, 1e-3),
    "rigid-rotor": (REPO / "examples" / "models" / "rigid-rotor-floating-bush.toml", 20_000.0, 0.6,
                    1e-3),
}


def _cli(model, rpm: float, duration: float) -> dict:
    assert CLI.exists(), f"{CLI} is missing: build it with `cargo build --release`"
    out = subprocess.run(
        [str(CLI), "transient", "--model", str(model), "--speed", f"{rpm}rpm",
         "--duration", f"{duration}s", "--sample", f"{SAMPLE}s", "--json"],
        check=True, capture_output=True, text=True, timeout=300,
    )
    return json.loads(out.stdout)


def _fmu(slave_factory, vrs, model, rpm: float, duration: float, step: float,
         window: float) -> dict:
    s = slave_factory()
    s.fmu.setString([vrs["model_file"]], [str(model)])
    s.init(stop=duration, reals={
        vrs["shaft.speed"]: rpm * math.pi / 30.0,
        vrs["outputs.pp_window"]: window,
        vrs["outputs.sample_interval"]: SAMPLE,
    })
    names = ["compressor_bearing.ring_speed_ratio_actual", "turbine_bearing.ring_speed_ratio_actual",
             "compressor_bearing.friction_power", "turbine_bearing.friction_power"]
    n = round(duration / step)
    rows = s.run([vrs[k] for k in names], 0.0, step, n)
    times = step * np.arange(1, n + 1)
    pp = s.fmu.getReal([vrs["probe[1].pp_x"], vrs["probe[1].pp_y"]])
    return {"times": times, "rows": rows, "pp": pp}


def _relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b))


@pytest.mark.parametrize("case", sorted(CASES))
def test_cli_transient_and_fmu_agree(slave_factory, vrs, case):
    model, rpm, duration, step = CASES[case]
    cli = _cli(model, rpm, duration)
    # Bearing means from the latest settle time of the probes on; a probe's p-p from its own.
    start = cli["analysed_from_s"]
    probe = cli["probes"][0]
    window = duration - probe["settle_time_s"]
    assert 0.2 * duration < duration - start <= window <= duration, (start, probe)
    fmu = _fmu(slave_factory, vrs, model, rpm, duration, step,
               math.ceil(window / SAMPLE) * SAMPLE)
    inside = fmu["times"] >= start
    assert inside.sum() >= 100
    # The FMU's bearings are in axial order; so are this model's bearings in the CLI's report.
    for k, bearing in enumerate(cli["bearings"]):
        ratio = fmu["rows"][inside, k].mean()
        friction = fmu["rows"][inside, 2 + k].mean()
        assert _relative(ratio, bearing["ring_speed_ratio_mean"]) < TOLERANCE, (bearing, ratio)
        assert _relative(friction, bearing["friction_power_mean_w"]) < TOLERANCE, (bearing, friction)
    for fmu_pp, cli_pp in zip(fmu["pp"], (probe["x_pp_m"], probe["y_pp_m"])):
        assert _relative(fmu_pp, cli_pp) < TOLERANCE, (case, fmu["pp"], probe)


def test_the_fmu_reports_the_model_files_settings_it_runs_with(slave_factory, vrs):
    # The rigid rotor's file has torque-balance rings and 50/70 um radial clearances: with every
    # parameter at its start value the FMU runs exactly that, and says so.
    model = CASES["rigid-rotor"][0]
    s = slave_factory()
    s.fmu.setString([vrs["model_file"]], [str(model)])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    flags = ["compressor_bearing.in_effect.ring_torque_balance",
             "turbine_bearing.in_effect.ring_torque_balance",
             "compressor_bearing.in_effect.seized", "turbine_bearing.in_effect.seized"]
    assert s.fmu.getBoolean([vrs[k] for k in flags]) == [True, True, False, False]
    reals = ["compressor_bearing.in_effect.inner_clearance", "turbine_bearing.in_effect.outer_clearance",
             "compressor_bearing.in_effect.ring_speed_ratio"]
    inner, outer, ratio = s.fmu.getReal([vrs[k] for k in reals])
    assert (inner, outer, ratio) == pytest.approx((50e-6, 70e-6, 0.0), rel=1e-12, abs=0.0)
    s.fmu.exitInitializationMode()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    r0 = s.fmu.getReal([vrs["compressor_bearing.ring_speed_ratio_actual"]])[0]
    s.fmu.doStep(currentCommunicationPoint=1e-3, communicationStepSize=1e-3)
    r1 = s.fmu.getReal([vrs["compressor_bearing.ring_speed_ratio_actual"]])[0]
    assert r1 != r0, "a torque-balance ring spins up: its ratio is a state and moves"

    # A prescribed ratio replaces the file's torque balance, and is reported.
    s = slave_factory()
    s.fmu.setString([vrs["model_file"]], [str(model)])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setReal([vrs["turbine_bearing.ring_speed_ratio"]], [0.25])
    assert s.fmu.getBoolean([vrs["turbine_bearing.in_effect.ring_torque_balance"]]) == [False]
    assert s.fmu.getReal([vrs["turbine_bearing.in_effect.ring_speed_ratio"]]) == [0.25]

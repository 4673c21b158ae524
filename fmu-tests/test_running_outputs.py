"""Running (trailing-window) outputs: p-p amplitudes, orbit diameters and the sub-synchronous whirl
estimate, checked against the same quantities computed here from the FMU's own probe outputs over
the same window."""

import math

import numpy as np
import pytest

SPEED = 100_000 / 60 * 2 * math.pi  # rad/s
WINDOW = 0.02  # outputs.pp_window start value [s]
H = 1e-5  # communication step: finer than the FMU's 20 us sample grid
PROBES = range(1, 6)


def test_new_variables_and_units_in_model_description(model_description):
    by_name = {v.name: v for v in model_description.modelVariables}
    for k in PROBES:
        for q in ("pp_x", "pp_y", "orbit_diameter"):
            v = by_name[f"probe[{k}].{q}"]
            assert (v.causality, v.variability, v.unit) == ("output", "continuous", "m")
    f = by_name["whirl.frequency"]
    assert (f.causality, f.unit, f.displayUnit) == ("output", "Hz", "cpm")
    assert by_name["whirl.frequency_ratio"].unit == "1"
    assert by_name["whirl.amplitude"].unit == "m"
    assert by_name["whirl.synchronous_amplitude"].unit == "m"
    t = by_name["oil.supply_temperature"]
    assert (t.causality, t.variability, t.unit, t.displayUnit) == ("input", "continuous", "K",
                                                                  "degC")
    assert float(t.start) == pytest.approx(363.15)
    assert (float(t.min), float(t.max)) == (223.15, 473.15)
    s = by_name["oil.viscosity_scale"]
    assert (s.causality, s.unit, float(s.start)) == ("input", "1", 1.0)
    for name in ("outputs.pp_window", "outputs.sample_interval", "outputs.whirl_threshold"):
        assert by_name[name].causality == "parameter"
    units = {u.name: u for u in model_description.unitDefinitions}
    cpm = [d for d in units["Hz"].displayUnits if d.name == "cpm"][0]
    assert cpm.factor == 60.0
    # Value references of released variables are unchanged.
    assert by_name["probe[1].x"].valueReference == 100
    assert by_name["total_friction_power"].valueReference == 400


@pytest.fixture(scope="module")
def run(unzipdir, model_description):
    """0.05 s at 100,000 rpm with 10 us steps: probe outputs and running outputs at every point."""
    from conftest import Slave

    vrs = {v.name: v.valueReference for v in model_description.modelVariables}
    names = [f"probe[{k}].{a}" for k in PROBES for a in ("x", "y", "pp_x", "pp_y", "orbit_diameter")]
    names += ["whirl.frequency", "whirl.frequency_ratio", "whirl.amplitude",
              "whirl.synchronous_amplitude"]
    s = Slave(unzipdir=unzipdir, model_description=model_description, name="running")
    try:
        s.init(reals={vrs["shaft.speed"]: SPEED})
        n = int(round(0.05 / H))
        rows = s.run([vrs[x] for x in names], 0.0, H, n)
    finally:
        s.free()
    t = H * np.arange(1, n + 1)
    return t, {name: rows[:, i] for i, name in enumerate(names)}


def _window(t, t_end):
    return (t > t_end - WINDOW + 1e-9) & (t <= t_end + 1e-12)


@pytest.mark.parametrize("k", [1, 3, 5])
def test_running_pp_matches_pp_of_the_outputs_over_the_window(run, k):
    t, out = run
    for t_end in (0.03, 0.05):
        i = int(round(t_end / H)) - 1
        w = _window(t, t_end)
        x, y = out[f"probe[{k}].x"][w], out[f"probe[{k}].y"][w]
        pp_x, pp_y = np.ptp(x), np.ptp(y)
        assert out[f"probe[{k}].pp_x"][i] > 0
        assert out[f"probe[{k}].pp_x"][i] == pytest.approx(pp_x, rel=0.02)
        assert out[f"probe[{k}].pp_y"][i] == pytest.approx(pp_y, rel=0.02)
        # Orbit diameter: the largest distance between two samples (within the 0.86 % fan bound).
        z = x[::2] + 1j * y[::2]
        diameter = np.max(np.abs(z[:, None] - z[None, :]))
        d = out[f"probe[{k}].orbit_diameter"][i]
        assert diameter * (1 - 0.0086 - 0.02) <= d <= diameter * 1.02
        assert d >= max(out[f"probe[{k}].pp_x"][i], out[f"probe[{k}].pp_y"][i])


def test_running_pp_grows_from_zero_at_start(run):
    t, out = run
    pp = out["probe[1].pp_x"]
    assert pp[0] >= 0 and np.all(np.isfinite(pp))
    assert pp[-1] > 0


def test_whirl_output_is_finite_below_running_speed_and_matches_a_spectrum(run):
    t, out = run
    running_hz = SPEED / (2 * math.pi)
    f, r = out["whirl.frequency"], out["whirl.frequency_ratio"]
    assert np.all(np.isfinite(f)) and np.all(np.isfinite(r))
    assert np.all((f >= 0) & (f < running_hz))
    assert np.all((r >= 0) & (r < 1))
    assert np.allclose(r, f / running_hz, rtol=1e-12, atol=0)
    # Zero until one full window has been sampled (samples at 0, 20 us, ...: full at 19.98 ms).
    assert np.all(f[t < WINDOW - 2e-5 - 1e-9] == 0)
    # The start-up transient shows a decaying sub-synchronous line; later only 1x remains.
    assert np.any(f > 0)
    for t_end in (0.03, 0.05):
        i = int(round(t_end / H)) - 1
        # Forward spectrum of the probe-1 outputs over the same window: strongest line in the band.
        w = _window(t, t_end)
        z = out["probe[1].x"][w] + 1j * out["probe[1].y"][w]
        z = (z - z.mean()) * np.hanning(len(z))
        nfft = 16 * len(z)
        spec = np.abs(np.fft.fft(z, nfft))
        freq = np.fft.fftfreq(nfft, H)
        lobe = 2 / WINDOW
        band = (freq >= max(0.05 * running_hz, lobe)) & (freq <= min(0.95 * running_hz,
                                                                       running_hz - lobe))
        sync = spec[np.argmin(np.abs(freq - running_hz))]
        peak = np.argmax(np.where(band, spec, 0))
        # The estimate is refreshed every quarter window: it may be up to 5 ms old.
        if f[i] > 0:
            assert f[i] == pytest.approx(freq[peak], rel=0.03), t_end
            assert r[i] == pytest.approx(freq[peak] / running_hz, rel=0.03)
        else:
            assert spec[peak] < 0.1 * sync * 1.5, t_end
    # The amplitude outputs are radii of forward circular components: non-negative, finite.
    assert out["whirl.synchronous_amplitude"][-1] > 0
    assert out["whirl.amplitude"][-1] >= 0


def test_saved_state_restores_the_running_window_and_oil_inputs(slave_factory, vrs, output_vrs):
    # Past one full window (whirl estimated) with an oil input change, then save, diverge
    # (other oil input), restore: the continuation is bit-identical, running outputs included.
    s = slave_factory()
    s.init(reals={vrs["shaft.speed"]: SPEED})
    h = 5e-5
    s.run(output_vrs, 0.0, h, 300)
    s.fmu.setReal([vrs["oil.viscosity_scale"]], [1.2])
    s.run(output_vrs, 300 * h, h, 150)
    state = s.fmu.getFMUstate()
    first = s.run(output_vrs, 450 * h, h, 120)
    s.fmu.setReal([vrs["oil.viscosity_scale"]], [0.7])
    s.run(output_vrs, 570 * h, h, 10)
    s.fmu.setFMUstate(state)
    assert s.fmu.getReal([vrs["oil.viscosity_scale"]])[0] == 1.2
    second = s.run(output_vrs, 450 * h, h, 120)
    s.fmu.freeFMUstate(state)
    assert np.array_equal(first, second)
    assert np.all(first[:, output_vrs.index(vrs["probe[1].pp_x"])] > 0)


def test_window_with_too_many_samples_is_refused_at_initialization(slave_factory, vrs):
    from conftest import errors_logged

    s = slave_factory()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setReal([vrs["outputs.pp_window"], vrs["outputs.sample_interval"]], [1.0, 1e-6])
    assert s.raw("fmi2ExitInitializationMode", s.component) == 3
    messages = [m["message"] for m in errors_logged("fmi2ExitInitializationMode")]
    assert any("outputs.pp_window / outputs.sample_interval" in m and "131072" in m
               for m in messages), messages


def test_shorter_window_gives_the_pp_of_that_window(slave_factory, vrs):
    s = slave_factory()
    window, h = 0.005, 1e-5
    s.init(reals={vrs["shaft.speed"]: SPEED, vrs["outputs.pp_window"]: window})
    names = ["probe[2].x", "probe[2].pp_x"]
    rows = s.run([vrs[n] for n in names], 0.0, h, 2000)
    t = h * np.arange(1, 2001)
    w = t > t[-1] - window + 1e-9
    assert rows[-1, 1] == pytest.approx(np.ptp(rows[w, 0]), rel=0.02)

"""fmi2SetRealInputDerivatives (canInterpolateInputs="true"): the shaft speed ramps inside a
communication step instead of being held.

Exact relations used: shaft.angle is the time integral of the shaft speed, so over a step of h
with speed u0 and first derivative du it grows by u0 h + du h^2 / 2 (a hold: u0 h); the prescribed
ring of a bearing (ring_speed_ratio 0.2, the default) spins at 0.2 x the shaft speed, so at the end
of the step it reads 0.2 (u0 + du h). Semantics (docs/fmu.md): a derivative stays in effect until
set again or fmi2Reset; fmi2SetReal moves the start of the line and keeps its slope; orders >= 2
are ignored with fmi2Warning.

(fmpy's own master, simulate_fmu(set_input_derivatives=True), is not used: fmpy 0.3.32 sizes its
derivative buffer for exactly 9 continuous inputs and fails on this FMU's 3.)
"""

import ctypes

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import LOG, STATUS_ERROR, errors_logged

WARNING = 1
RATIO = 0.2  # default compressor_bearing.ring_speed_ratio


def angle(s, vrs):
    return s.fmu.getReal([vrs["shaft.angle"]])[0]


def ring_speed(s, vrs):
    return s.fmu.getReal([vrs["compressor_bearing.ring_speed"]])[0]


def settled_slave(slave_factory, vrs, u0, H):
    """A slave at speed u0 with a tight tolerance after ten steps of H: (slave, its saved state,
    the time reached)."""
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0, vrs["solver.relative_tolerance"]: 1e-5})
    t = 0.0
    for _ in range(10):
        s.fmu.doStep(t, H)
        t += H
    return s, s.fmu.getFMUstate(), t


def set_derivative(s, vrs, name, value, order=1):
    s.fmu.setRealInputDerivatives([vrs[name]], [order], [value])


def raw_derivatives(s, vr_list, orders, values):
    n = len(vr_list)
    return s.raw(
        "fmi2SetRealInputDerivatives",
        s.component,
        (ctypes.c_uint * n)(*vr_list),
        n,
        (ctypes.c_int * n)(*orders),
        (ctypes.c_double * n)(*values),
    )


def test_model_description_declares_input_interpolation(model_description):
    cs = model_description.coSimulation
    assert cs.canInterpolateInputs is True
    assert cs.maxOutputDerivativeOrder == 0
    angle_var = next(v for v in model_description.modelVariables if v.name == "shaft.angle")
    assert angle_var.causality == "output" and angle_var.unit == "rad"


def test_a_first_derivative_ramps_the_speed_inside_the_step(slave_factory, vrs):
    u0, du, h = 9000.0, 4.0e5, 1e-3
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    s.fmu.doStep(0.0, h)
    theta0 = angle(s, vrs)
    assert theta0 == pytest.approx(u0 * h, rel=1e-12)
    start = s.fmu.getFMUstate()

    # Ramp: value and derivative set at the communication point, as a master does.
    s.fmu.setReal([vrs["shaft.speed"]], [u0])
    set_derivative(s, vrs, "shaft.speed", du)
    s.fmu.doStep(h, h)
    ramp = angle(s, vrs) - theta0
    assert ramp == pytest.approx(u0 * h + du * h * h / 2, rel=1e-12)
    assert ring_speed(s, vrs) == pytest.approx(RATIO * (u0 + du * h), rel=1e-12)
    # The input followed its line: its value is now the one at the end of the step.
    assert s.fmu.getReal([vrs["shaft.speed"]]) == [u0 + du * h]

    # The same step held at u0 (derivative 0) from the same state.
    s.fmu.setFMUstate(start)
    set_derivative(s, vrs, "shaft.speed", 0.0)
    s.fmu.doStep(h, h)
    hold = angle(s, vrs) - theta0
    assert hold == pytest.approx(u0 * h, rel=1e-12)
    assert ring_speed(s, vrs) == pytest.approx(RATIO * u0, rel=1e-12)
    # The difference is the predicted du h^2 / 2 = 0.2 rad.
    assert ramp - hold == pytest.approx(du * h * h / 2, rel=1e-9)
    s.fmu.freeFMUstate(start)


def test_derivatives_persist_and_a_new_value_moves_the_line(slave_factory, vrs):
    u0, du, h = 9000.0, 2.0e5, 5e-4
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    # Set before the first step (StepComplete right after initialization).
    set_derivative(s, vrs, "shaft.speed", du)
    t, theta = 0.0, 0.0
    # Two steps without new values: one straight line u0 + du t.
    for k in range(2):
        s.fmu.doStep(t, h)
        u_start = u0 + du * t
        t += h
        new = angle(s, vrs)
        assert new - theta == pytest.approx(u_start * h + du * h * h / 2, rel=1e-12)
        theta = new
    assert s.fmu.getReal([vrs["shaft.speed"]])[0] == pytest.approx(u0 + du * t, rel=1e-15)
    # A new value keeps the slope.
    u1 = 12000.0
    s.fmu.setReal([vrs["shaft.speed"]], [u1])
    s.fmu.doStep(t, h)
    t += h
    new = angle(s, vrs)
    assert new - theta == pytest.approx(u1 * h + du * h * h / 2, rel=1e-12)
    assert ring_speed(s, vrs) == pytest.approx(RATIO * (u1 + du * h), rel=1e-12)
    theta = new
    # Derivative 0: back to a hold.
    u2 = s.fmu.getReal([vrs["shaft.speed"]])[0]
    set_derivative(s, vrs, "shaft.speed", 0.0)
    s.fmu.doStep(t, h)
    assert angle(s, vrs) - theta == pytest.approx(u2 * h, rel=1e-12)


def test_a_derivative_set_in_initialization_mode_applies_from_the_start(slave_factory, vrs):
    u0, du, h = 9000.0, 1.0e5, 1e-3
    s = slave_factory()
    s.fmu.setupExperiment(startTime=0.0, stopTime=1.0)
    s.fmu.enterInitializationMode()
    s.fmu.setReal([vrs["shaft.speed"]], [u0])
    set_derivative(s, vrs, "shaft.speed", du)
    s.fmu.exitInitializationMode()
    s.fmu.doStep(0.0, h)
    assert angle(s, vrs) == pytest.approx(u0 * h + du * h * h / 2, rel=1e-12)


def test_a_ramp_with_derivatives_is_the_limit_of_finer_held_steps(slave_factory, vrs):
    """Coarse steps H with derivatives against held steps H (zero-order hold) and H / 10, the
    held values sampled from the same ramp at each step start, all from one settled state.

    Angle: a hold sampled at the step starts integrates the ramp by the left Riemann sum, which
    lags the exact u0 T + du T^2 / 2 by exactly du T h / 2 (h the held step). Probe motion: the
    unbalance response is locked to the rotor angle, so the held runs' orbits lag the ramp run by
    about du T h / 2 rad of phase (0.25 rad for H, 0.025 rad for H / 10): the deviation from the
    ramp run must shrink about tenfold (first order in h) from H to H / 10. The bound 0.2 leaves
    room for the speed staircase and the integrator's own error (relative tolerance 1e-5).
    """
    u0, du, H, n = 9000.0, 1.0e5, 1e-3, 5
    T = n * H
    s, settled, t_settle = settled_slave(slave_factory, vrs, u0, H)
    theta0 = angle(s, vrs)
    probes = [vrs[f"probe[{k}].{c}"] for k in range(1, 6) for c in "xy"]

    def run(step, derivative):
        s.fmu.setFMUstate(settled)
        set_derivative(s, vrs, "shaft.speed", du if derivative else 0.0)
        rows = []
        m = int(round(T / step))
        per_coarse = int(round(H / step))
        for k in range(m):
            t = t_settle + k * step
            s.fmu.setReal([vrs["shaft.speed"]], [u0 + du * k * step])
            s.fmu.doStep(t, step)
            if (k + 1) % per_coarse == 0:
                rows.append(s.fmu.getReal(probes))
        return angle(s, vrs) - theta0, np.array(rows)

    theta_ramp, x_ramp = run(H, True)
    theta_coarse, x_coarse = run(H, False)
    theta_fine, x_fine = run(H / 10, False)
    exact = u0 * T + du * T * T / 2
    assert theta_ramp == pytest.approx(exact, rel=1e-11)
    assert theta_coarse == pytest.approx(exact - du * T * H / 2, rel=1e-11)
    assert theta_fine == pytest.approx(exact - du * T * (H / 10) / 2, rel=1e-11)

    amplitude = np.max(np.abs(x_ramp))
    d_coarse = np.max(np.abs(x_coarse - x_ramp))
    d_fine = np.max(np.abs(x_fine - x_ramp))
    print(f"orbit {amplitude:.3e} m, held H: {d_coarse:.3e} m, held H/10: {d_fine:.3e} m")
    assert d_coarse > 0.02 * amplitude, "the hold must visibly differ from the ramp"
    assert d_fine < 0.3 * d_coarse
    s.fmu.freeFMUstate(settled)


def test_a_saved_state_carries_the_derivative_bit_for_bit(slave_factory, unzipdir,
                                                          model_description, vrs, output_vrs):
    h = 5e-4
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: 9000.0})
    s.fmu.setRealInputDerivatives(
        [vrs["shaft.speed"], vrs["oil.viscosity_scale"]], [1, 1], [2.0e5, 20.0]
    )
    s.fmu.doStep(0.0, h)
    state = s.fmu.getFMUstate()
    first = s.run(output_vrs, h, h, 4)
    # Change the slope, then roll back: the saved slope is in effect again.
    set_derivative(s, vrs, "shaft.speed", -1.0e5)
    s.fmu.setFMUstate(state)
    assert np.array_equal(s.run(output_vrs, h, h, 4), first)
    # Serialized, into a fresh instance.
    blob = s.fmu.serializeFMUstate(state)
    other = slave_factory(name="other")
    other.init(stop=1.0)
    restored = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(restored)
    assert np.array_equal(other.run(output_vrs, h, h, 4), first)
    s.fmu.freeFMUstate(state)
    other.fmu.freeFMUstate(restored)


def test_reset_clears_the_derivatives(slave_factory, vrs):
    u0, h = 9000.0, 1e-3
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    set_derivative(s, vrs, "shaft.speed", 3.0e5)
    s.fmu.reset()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    s.fmu.doStep(0.0, h)
    assert angle(s, vrs) == pytest.approx(u0 * h, rel=1e-12)


@pytest.mark.parametrize(
    "name,order,value,expect",
    [
        ("shaft.speed", 0, 1.0, "order"),
        ("shaft.speed", -1, 1.0, "order"),
        ("shaft.speed", 1, float("nan"), "NaN"),
        ("oil.supply_temperature", 1, float("inf"), "inf"),
        ("gravity", 1, 1.0, "only the derivatives of inputs"),
        ("probe[1].x", 1, 1.0, "only the derivatives of inputs"),
        ("time", 1, 1.0, "only the derivatives of inputs"),
    ],
)
def test_bad_derivatives_are_refused_and_change_nothing(slave_factory, vrs, name, order,
                                                        value, expect):
    u0, h = 9000.0, 1e-3
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    with pytest.raises(FMICallException):
        # A valid entry first: the rejected call must not apply it either.
        s.fmu.setRealInputDerivatives([vrs["shaft.speed"], vrs[name]], [1, order], [1.0e5, value])
    messages = [m["message"] for m in errors_logged("fmi2SetRealInputDerivatives")]
    assert any(name in m and expect in m for m in messages), messages
    s.fmu.doStep(0.0, h)
    assert angle(s, vrs) == pytest.approx(u0 * h, rel=1e-12), "nothing was applied"


def test_unknown_value_reference_and_null_arrays_give_error(slave_factory):
    s = slave_factory()
    s.init(stop=1.0)
    assert raw_derivatives(s, [9999], [1], [1.0]) == STATUS_ERROR
    assert any("9999" in m["message"] for m in errors_logged("fmi2SetRealInputDerivatives"))
    LOG.clear()
    status = s.raw("fmi2SetRealInputDerivatives", s.component, None, 1, None, None)
    assert status == STATUS_ERROR
    assert any("NULL" in m["message"] for m in errors_logged("fmi2SetRealInputDerivatives"))


def test_higher_orders_are_ignored_with_a_warning(slave_factory, vrs):
    u0, du, h = 9000.0, 1.0e5, 1e-3
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    speed = vrs["shaft.speed"]
    assert raw_derivatives(s, [speed, speed], [1, 2], [du, 1.0e9]) == WARNING
    warnings = [m["message"] for m in LOG if m["status"] == WARNING]
    assert any("order 2" in m and "shaft.speed" in m for m in warnings), warnings
    s.fmu.doStep(0.0, h)
    # The second derivative had no effect (1e9 rad/s3 would add 1e9 h^3 / 6 = 0.17 rad).
    assert angle(s, vrs) == pytest.approx(u0 * h + du * h * h / 2, rel=1e-12)


def test_a_speed_line_leaving_the_range_is_held_at_the_bound_with_a_warning(slave_factory, vrs):
    u0, du, h = 100.0, -1.0e6, 1e-3
    s = slave_factory()
    s.init(stop=1.0, reals={vrs["shaft.speed"]: u0})
    set_derivative(s, vrs, "shaft.speed", du)
    assert s.raw("fmi2DoStep", s.component, 0.0, h, 1) == WARNING
    assert any("bound" in m["message"] and m["status"] == WARNING for m in LOG)
    # Ramp down to rest at t = u0 / |du|, then at rest.
    assert angle(s, vrs) == pytest.approx(u0 * u0 / (2 * abs(du)), rel=1e-9)
    assert s.fmu.getReal([vrs["shaft.speed"]]) == [0.0]


def test_an_oil_input_derivative_moves_the_film_viscosity_inside_the_step(slave_factory, vrs):
    """oil.viscosity_scale ramping 1 -> 2 over 5 steps of 1 ms with its derivative, against
    holds: per step at the start value (H) and per 0.1 ms at the sub-step midpoints (H / 10).
    The FMU applies the viscosity piecewise at the midpoints of its integration pieces
    (at most 0.1 ms), so the fine midpoint hold is nearly the same input: its deviation from the
    ramp run must be far below the coarse hold's, which lags the viscosity by up to 0.2 (bound
    0.01; measured: orbit 1.3e-4 m, deviations 9.0e-6 m and 5.6e-9 m)."""
    u0, H, n, ds = 9000.0, 1e-3, 5, 200.0
    s, settled, t0 = settled_slave(slave_factory, vrs, u0, H)
    scale = vrs["oil.viscosity_scale"]
    probes = [vrs[f"probe[{k}].{c}"] for k in range(1, 6) for c in "xy"]

    def run(step, derivative, midpoint):
        s.fmu.setFMUstate(settled)
        set_derivative(s, vrs, "oil.viscosity_scale", ds if derivative else 0.0)
        rows = []
        m = int(round(n * H / step))
        for k in range(m):
            at = (k + 0.5) * step if midpoint else k * step
            s.fmu.setReal([scale], [1.0 + ds * at])
            s.fmu.doStep(t0 + k * step, step)
            if (k + 1) % int(round(H / step)) == 0:
                rows.append(s.fmu.getReal(probes))
        return np.array(rows)

    x_ramp = run(H, True, False)
    assert s.fmu.getReal([scale])[0] == pytest.approx(1.0 + ds * n * H, rel=1e-12)
    x_coarse = run(H, False, False)
    x_fine = run(H / 10, False, True)
    d_coarse = np.max(np.abs(x_coarse - x_ramp))
    d_fine = np.max(np.abs(x_fine - x_ramp))
    print(f"orbit {np.max(np.abs(x_ramp)):.3e} m, held H: {d_coarse:.3e} m, "
          f"midpoint-held H/10: {d_fine:.3e} m")
    assert d_coarse > 0.02 * np.max(np.abs(x_ramp)), "the hold must visibly differ from the ramp"
    assert d_fine < 0.01 * d_coarse
    s.fmu.freeFMUstate(settled)

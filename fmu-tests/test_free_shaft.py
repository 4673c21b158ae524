"""Free-shaft mode (parameter free_shaft): the shaft speed follows the spin torque balance
I_p dOmega/dt = turbine.torque - compressor.torque - bearings' friction torques - rub torques,
from shaft.start_speed on.

Exact relations used: shaft.net_torque is shaft.polar_moment x shaft.acceleration and equals the
drive torque less the reported friction torques at the end of every step; the speed gained over a
run is the time integral of the net torque over I_p (trapezoid over the communication points).
"""

import ctypes

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import LOG, errors_logged

H = 1e-3
START = 8000.0  # rad/s
TORQUES = ["compressor_bearing.friction_torque", "turbine_bearing.friction_torque", "shaft.rub_friction_torque"]


def free_slave(slave_factory, vrs, start=START, turbine=0.0, compressor=0.0, free=True):
    s = slave_factory()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setBoolean([vrs["free_shaft"]], [free])
    s.fmu.setReal(
        [vrs["shaft.start_speed"], vrs["turbine.torque"], vrs["compressor.torque"]],
        [start, turbine, compressor],
    )
    s.fmu.exitInitializationMode()
    return s


def read(s, vrs, *names):
    return s.fmu.getReal([vrs[n] for n in names])


def steps(s, t0, n, h=H):
    for k in range(n):
        s.fmu.doStep(t0 + k * h, h)
    return t0 + n * h


def test_free_shaft_is_off_by_default_and_the_torques_then_do_nothing(slave_factory, vrs, output_vrs):
    s = slave_factory()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getBoolean([vrs["free_shaft"]]) == [False]
    plain = free_slave(slave_factory, vrs, free=False)
    driven = free_slave(slave_factory, vrs, turbine=5.0, compressor=1.0, free=False)
    a = plain.run(output_vrs, 0.0, H, 20)
    b = driven.run(output_vrs, 0.0, H, 20)
    assert np.array_equal(a, b)
    speed = read(plain, vrs, "shaft.running_speed")[0]
    assert speed == read(plain, vrs, "shaft.speed")[0]


def test_in_free_shaft_mode_the_speed_input_is_ignored(slave_factory, vrs, output_vrs):
    a = free_slave(slave_factory, vrs, turbine=0.5)
    b = free_slave(slave_factory, vrs, turbine=0.5)
    b.fmu.setReal([vrs["shaft.speed"]], [5000.0])
    assert np.array_equal(a.run(output_vrs, 0.0, H, 10), b.run(output_vrs, 0.0, H, 10))
    assert read(a, vrs, "shaft.running_speed")[0] != 5000.0


def test_net_torque_is_the_balance_and_the_speed_its_integral(slave_factory, vrs):
    turbine, compressor = 0.6, 0.1
    s = free_slave(slave_factory, vrs, turbine=turbine, compressor=compressor)
    ip = read(s, vrs, "shaft.polar_moment")[0]
    assert 1e-4 < ip < 1.3e-4  # the reference turbo: 1.138e-4 kg m^2
    speed, net = [START], []
    t = 0.0
    for _ in range(200):
        t = steps(s, t, 1)
        w, a, tn, *losses = read(s, vrs, "shaft.running_speed", "shaft.acceleration", "shaft.net_torque", *TORQUES)
        assert tn == pytest.approx(ip * a, rel=1e-12)
        assert tn == pytest.approx(turbine - compressor - sum(losses), rel=1e-9, abs=1e-12)
        assert all(x > 0 for x in losses[:2])
        speed.append(w)
        net.append(tn)
    # From the end of the first step on (the net torque is reported at the ends of steps).
    gained = speed[-1] - speed[1]
    integral = H * (0.5 * net[0] + sum(net[1:-1]) + 0.5 * net[-1])
    assert gained > 800.0
    assert gained == pytest.approx(integral / ip, rel=5e-3)


def test_state_round_trip_continues_bit_for_bit(slave_factory, vrs, output_vrs):
    s = free_slave(slave_factory, vrs, turbine=0.5, compressor=0.05)
    t = steps(s, 0.0, 30)
    state = s.fmu.getFMUstate()
    serialized = s.fmu.serializeFMUstate(state)
    first = s.run(output_vrs, t, H, 20)
    s.fmu.setFMUstate(state)
    again = s.run(output_vrs, t, H, 20)
    assert np.array_equal(first, again)
    other = free_slave(slave_factory, vrs, start=3000.0)
    other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(serialized))
    assert other.fmu.getBoolean([vrs["free_shaft"]]) == [True]
    assert np.array_equal(first, other.run(output_vrs, t, H, 20))
    s.fmu.freeFMUstate(state)


def test_a_torque_derivative_ramps_the_torque_inside_the_step(slave_factory, vrs):
    """A slope on turbine.torque over one step drives the shaft as the held mean torque does
    (the drive integral is the same); the torque input reads the end of its line."""
    t0, slope = 0.02, 40.0
    ramped = free_slave(slave_factory, vrs, turbine=0.5)
    held = free_slave(slave_factory, vrs, turbine=0.5)
    for s in (ramped, held):
        steps(s, 0.0, 20)
    ramped.fmu.setRealInputDerivatives([vrs["turbine.torque"]], [1], [slope])
    held.fmu.setReal([vrs["turbine.torque"]], [0.5 + 0.5 * slope * H])
    ramped.fmu.doStep(t0, H)
    held.fmu.doStep(t0, H)
    w_ramped = read(ramped, vrs, "shaft.running_speed")[0]
    w_held = read(held, vrs, "shaft.running_speed")[0]
    assert w_ramped == pytest.approx(w_held, rel=1e-7)
    assert w_ramped > START
    assert read(ramped, vrs, "turbine.torque")[0] == pytest.approx(0.5 + slope * H, rel=1e-12)


@pytest.mark.parametrize("name", ["turbine.torque", "compressor.torque"])
@pytest.mark.parametrize("value", [float("nan"), float("inf"), 1e4])
def test_bad_torques_are_rejected_with_a_reason(slave_factory, vrs, name, value):
    s = free_slave(slave_factory, vrs)
    with pytest.raises(FMICallException):
        s.fmu.setReal([vrs[name]], [value])
    assert any(name in m["message"] for m in errors_logged("fmi2SetReal"))
    s.fmu.doStep(0.0, H)  # the instance is still usable


@pytest.mark.parametrize("value", [0.0, -100.0, 6e4])
def test_bad_start_speeds_are_rejected(slave_factory, vrs, value):
    s = slave_factory()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.setReal([vrs["shaft.start_speed"]], [value])
    assert any("shaft.start_speed" in m["message"] for m in errors_logged("fmi2SetReal"))


def test_a_speed_driven_out_of_range_ends_the_step_with_an_error(slave_factory, vrs):
    s = free_slave(slave_factory, vrs, start=300.0, compressor=5.0)
    with pytest.raises(FMICallException):
        steps(s, 0.0, 100)
    messages = errors_logged("fmi2DoStep")
    assert any("outside the valid range" in m["message"] for m in messages), messages
    speed = read(s, vrs, "shaft.running_speed")[0]
    assert np.isfinite(speed) and speed > 0.0
    assert all(np.isfinite(read(s, vrs, *TORQUES)))
    status = s.raw("fmi2DoStep", s.component, ctypes.c_double(1.0), ctypes.c_double(H), 1)
    assert status == 3
    assert "Error state" in LOG[-1]["message"]


def test_reset_returns_to_the_prescribed_speed(slave_factory, vrs):
    s = free_slave(slave_factory, vrs, turbine=0.5)
    steps(s, 0.0, 5)
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getBoolean([vrs["free_shaft"]]) == [False]
    assert read(s, vrs, "turbine.torque", "compressor.torque") == [0.0, 0.0]

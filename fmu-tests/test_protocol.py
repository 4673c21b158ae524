"""State machine, value references, argument checks, status functions, unsupported functions
(checklist sections 3, 4 and 8). Every bad call is the last meaningful call on its instance,
returns fmi2Error (3) and logs a message naming the function."""

import ctypes
import math

import pytest

from conftest import errors_logged

H = 1e-4
OK, DISCARD, ERROR = 0, 2, 3


def uints(*v):
    return (ctypes.c_uint * len(v))(*v)


def reals(*v):
    return (ctypes.c_double * len(v))(*v)


def get_real(s, vr):
    out = reals(0.0)
    assert s.raw("fmi2GetReal", s.component, uints(vr), 1, out) == OK
    return out[0]


def expect_error(s, function, *args):
    status = s.raw(function, s.component, *args)
    assert status == ERROR, f"{function} returned {status}"
    assert errors_logged(function), f"no error message logged for {function}"


# ---- wrong state ------------------------------------------------------------------------------

def _to_phase(s, phase):
    if phase in ("init", "step", "terminated"):
        s.fmu.setupExperiment(startTime=0.0, stopTime=0.01)
        s.fmu.enterInitializationMode()
    if phase in ("step", "terminated"):
        s.fmu.exitInitializationMode()
    if phase == "terminated":
        s.fmu.terminate()


WRONG_STATE = [
    ("instantiated", "fmi2DoStep", lambda s: (0.0, H, 1)),
    ("instantiated", "fmi2ExitInitializationMode", lambda s: ()),
    ("instantiated", "fmi2Terminate", lambda s: ()),
    ("instantiated", "fmi2GetReal", lambda s: (uints(0), 1, reals(0.0))),
    ("instantiated", "fmi2GetStatus", lambda s: (0, ctypes.byref(ctypes.c_int()))),
    ("init", "fmi2EnterInitializationMode", lambda s: ()),
    ("init", "fmi2SetupExperiment", lambda s: (0, 0.0, 0.0, 0, 0.0)),
    ("init", "fmi2DoStep", lambda s: (0.0, H, 1)),
    ("step", "fmi2SetupExperiment", lambda s: (0, 0.0, 0.0, 0, 0.0)),
    ("step", "fmi2EnterInitializationMode", lambda s: ()),
    ("step", "fmi2ExitInitializationMode", lambda s: ()),
    ("terminated", "fmi2DoStep", lambda s: (0.0, H, 1)),
    ("terminated", "fmi2Terminate", lambda s: ()),
    ("terminated", "fmi2SetReal", lambda s: (uints(1), 1, reals(9000.0))),
]


@pytest.mark.parametrize("phase,function,args", WRONG_STATE, ids=[f"{p}-{f}" for p, f, _ in WRONG_STATE])
def test_call_in_wrong_state_is_an_error(slave_factory, phase, function, args):
    s = slave_factory()
    _to_phase(s, phase)
    expect_error(s, function, *args(s))
    assert any("not allowed in state" in m["message"] for m in errors_logged(function))


@pytest.mark.parametrize("phase", ["instantiated", "init", "step", "terminated"])
def test_reset_is_allowed_in_every_state(slave_factory, phase, output_vrs):
    s = slave_factory()
    _to_phase(s, phase)
    assert s.raw("fmi2Reset", s.component) == OK
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 1)


def test_null_component_and_free_null(slave_factory):
    s = slave_factory()
    for function, args in [("fmi2DoStep", (0.0, H, 1)), ("fmi2Terminate", ()), ("fmi2GetReal", (uints(0), 1, reals(0.0))),
                           ("fmi2SetDebugLogging", (1, 0, None))]:
        assert s.fmu._functions[function](None, *args) == ERROR
    s.fmu._functions["fmi2FreeInstance"](None)  # no-op, no crash


# ---- value references and values ------------------------------------------------------------

UNKNOWN = [
    ("fmi2GetReal", lambda: (uints(999), 1, reals(0.0))),
    ("fmi2SetReal", lambda: (uints(999), 1, reals(1.0))),
    ("fmi2GetInteger", lambda: (uints(0), 1, (ctypes.c_int * 1)())),
    ("fmi2SetInteger", lambda: (uints(0), 1, (ctypes.c_int * 1)(1))),
    ("fmi2GetBoolean", lambda: (uints(99), 1, (ctypes.c_int * 1)())),
    ("fmi2SetBoolean", lambda: (uints(99), 1, (ctypes.c_int * 1)(1))),
    ("fmi2GetString", lambda: (uints(99), 1, (ctypes.c_char_p * 1)())),
    ("fmi2SetString", lambda: (uints(99), 1, (ctypes.c_char_p * 1)(b"x"))),
]


@pytest.mark.parametrize("function,args", UNKNOWN, ids=[f for f, _ in UNKNOWN])
def test_unknown_value_reference_is_an_error(slave_factory, function, args):
    s = slave_factory()
    s.init(stop=0.01)
    if function.startswith("fmi2Set"):
        s.raw("fmi2Reset", s.component)  # parameters of all types are settable when instantiated
    expect_error(s, function, *args())


@pytest.mark.parametrize("function", ["fmi2GetReal", "fmi2SetReal", "fmi2GetInteger", "fmi2SetInteger",
                                      "fmi2GetBoolean", "fmi2SetBoolean", "fmi2GetString", "fmi2SetString"])
def test_empty_access_with_null_arrays_is_ok(slave_factory, function):
    s = slave_factory()
    s.init(stop=0.01)
    assert s.raw(function, s.component, None, 0, None) == OK


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, -1.0, 1e6])
def test_bad_input_values_are_rejected_and_leave_the_value_unchanged(slave_factory, vrs, value):
    s = slave_factory()
    s.init(stop=0.01, reals={vrs["shaft.speed"]: 9000.0})
    expect_error(s, "fmi2SetReal", uints(vrs["shaft.speed"]), 1, reals(value))
    assert get_real(s, vrs["shaft.speed"]) == 9000.0
    assert any("shaft.speed" in m["message"] for m in errors_logged("fmi2SetReal"))


@pytest.mark.parametrize("name,value", [("compressor_bearing.ring_speed_ratio", -0.1),
                                        ("turbine_bearing.ring_speed_ratio", 1.5),
                                        ("gravity", math.nan), ("alford_scale", -1.0),
                                        ("solver.relative_tolerance", 0.0)])
def test_bad_parameter_values_are_rejected(slave_factory, vrs, name, value):
    s = slave_factory()
    expect_error(s, "fmi2SetReal", uints(vrs[name]), 1, reals(value))


def test_a_prescribed_ratio_with_torque_balance_is_refused_by_name(slave_factory, vrs):
    s = slave_factory()
    s.fmu.setBoolean([vrs["turbine_bearing.ring_torque_balance"]], [True])
    s.fmu.setReal([vrs["turbine_bearing.ring_speed_ratio"]], [0.3])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2ExitInitializationMode")
    assert any("turbine_bearing.ring_speed_ratio" in m["message"] and "ring_torque_balance" in m["message"]
               for m in errors_logged("fmi2ExitInitializationMode"))


def test_rejected_multi_value_set_changes_nothing(slave_factory, vrs):
    s = slave_factory()
    expect_error(s, "fmi2SetReal", uints(vrs["gravity"], vrs["alford_scale"]), 2, reals(1.0, math.nan))
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert get_real(s, vrs["gravity"]) == 9.80665


@pytest.mark.parametrize("setter,name,value", [("fmi2SetReal", "gravity", 1.0),
                                               ("fmi2SetReal", "unbalance_scale", 2.0),
                                               ("fmi2SetBoolean", "compressor_bearing.seized", 1),
                                               ("fmi2SetString", "model_file", b"other.toml")])
def test_fixed_parameter_after_initialization_is_rejected(slave_factory, vrs, setter, name, value):
    s = slave_factory()
    s.init(stop=0.01)
    array = {"fmi2SetReal": reals, "fmi2SetBoolean": lambda v: (ctypes.c_int * 1)(v),
             "fmi2SetString": lambda v: (ctypes.c_char_p * 1)(v)}[setter](value)
    expect_error(s, setter, uints(vrs[name]), 1, array)
    assert any("fixed parameter" in m["message"] for m in errors_logged(setter))
    if setter == "fmi2SetReal":
        assert get_real(s, vrs[name]) != value


def test_outputs_cannot_be_set(slave_factory, vrs):
    s = slave_factory()
    s.init(stop=0.01)
    expect_error(s, "fmi2SetReal", uints(vrs["probe[1].x"]), 1, reals(0.0))


def test_inputs_and_parameters_settable_before_initialization(slave_factory, vrs):
    s = slave_factory()
    s.fmu.setReal([vrs["shaft.speed"], vrs["gravity"]], [7000.0, 9.0])
    s.fmu.setBoolean([vrs["compressor_bearing.seized"]], [True])
    s.fmu.setString([vrs["model_file"]], ["reference-turbo.toml"])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getReal([vrs["shaft.speed"], vrs["gravity"]]) == [7000.0, 9.0]
    assert s.fmu.getBoolean([vrs["compressor_bearing.seized"]]) == [True]
    assert s.fmu.getString([vrs["model_file"]]) == [b"reference-turbo.toml"]
    s.fmu.exitInitializationMode()


def test_get_string_copies_and_set_string_copies(slave_factory, vrs):
    s = slave_factory()
    buf = ctypes.create_string_buffer(b"reference-turbo.toml")
    assert s.raw("fmi2SetString", s.component, uints(vrs["model_file"]), 1, (ctypes.c_char_p * 1)(ctypes.addressof(buf))) == OK
    ctypes.memset(buf, ord("x"), 10)  # the FMU must have copied the string
    s.init(stop=0.01)
    assert s.fmu.getString([vrs["model_file"]]) == [b"reference-turbo.toml"]


# ---- stepping -----------------------------------------------------------------------------------

@pytest.mark.parametrize("h", [0.0, -1e-4, math.nan, math.inf])
def test_bad_step_size_is_an_error(slave_factory, h):
    s = slave_factory()
    s.init(stop=0.01)
    expect_error(s, "fmi2DoStep", 0.0, h, 1)
    assert any("communicationStepSize" in m["message"] for m in errors_logged("fmi2DoStep"))


def test_communication_point_mismatch_is_an_error(slave_factory, output_vrs):
    s = slave_factory()
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 2)
    expect_error(s, "fmi2DoStep", 5 * H, H, 1)
    assert any("currentCommunicationPoint" in m["message"] for m in errors_logged("fmi2DoStep"))


def test_accumulated_points_variable_steps_and_stop_time(slave_factory, vrs):
    s = slave_factory()
    stop = 0.001
    s.init(stop=stop)
    t = 0.0
    for h in [1e-4] * 7 + [1.5e-4, 1.5e-4]:  # accumulated, variable, last partial step
        s.fmu.doStep(t, h)
        t += h
    # t is now 0.0009999999999999998 or similar: the final step lands on stopTime within epsilon.
    assert abs(t - stop) < 1e-15
    assert get_real(s, vrs["time"]) == t
    expect_error(s, "fmi2DoStep", t, 1e-4, 1)
    assert any("stopTime" in m["message"] for m in errors_logged("fmi2DoStep"))


def test_no_stop_time_defined(slave_factory, vrs, output_vrs):
    s = slave_factory()
    s.init(stop=None, start=0.5)
    s.run(output_vrs, 0.5, H, 3)
    assert get_real(s, vrs["time"]) == pytest.approx(0.5 + 3 * H, abs=1e-15)


# ---- status functions and unsupported capabilities ----------------------------------------------

def test_status_functions(slave_factory, output_vrs):
    s = slave_factory()
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 3)
    status = ctypes.c_int(-1)
    assert s.raw("fmi2GetStatus", s.component, 0, ctypes.byref(status)) == DISCARD
    real = ctypes.c_double(-1.0)
    assert s.raw("fmi2GetRealStatus", s.component, 2, ctypes.byref(real)) == OK
    assert real.value == pytest.approx(3 * H, abs=1e-15)
    boolean = ctypes.c_int(-1)
    assert s.raw("fmi2GetBooleanStatus", s.component, 3, ctypes.byref(boolean)) == OK
    assert boolean.value == 0
    integer = ctypes.c_int(-1)
    assert s.raw("fmi2GetIntegerStatus", s.component, 0, ctypes.byref(integer)) == DISCARD
    string = ctypes.c_char_p()
    assert s.raw("fmi2GetStringStatus", s.component, 1, ctypes.byref(string)) == DISCARD


UNSUPPORTED = [
    ("fmi2CancelStep", lambda: ()),
    ("fmi2GetDirectionalDerivative", lambda: (uints(100), 1, uints(1), 1, reals(1.0), reals(0.0))),
    ("fmi2GetRealOutputDerivatives", lambda: (uints(100), 1, (ctypes.c_int * 1)(1), reals(0.0))),
]


@pytest.mark.parametrize("function,args", UNSUPPORTED, ids=[f for f, _ in UNSUPPORTED])
def test_unsupported_functions_return_error(slave_factory, function, args):
    s = slave_factory()
    s.init(stop=0.01)
    expect_error(s, function, *args())
    assert any("not supported" in m["message"] for m in errors_logged(function))


def test_an_accumulating_master_reaches_its_stop_time(slave_factory, vrs):
    """An importer that accumulates t += h: 100 x doStep(t, 1e-4), then doStep(t, 0.01 - t), a
    step of about 5e-18 s, below the integrator's resolution: time advances exactly, status OK."""
    s = slave_factory()
    s.init(stop=0.01)
    t = 0.0
    for _ in range(100):
        assert s.raw("fmi2DoStep", s.component, t, 1e-4, 1) == OK
        t += 1e-4
    last = 0.01 - t
    assert 0.0 < last < 1e-16
    assert s.raw("fmi2DoStep", s.component, t, last, 1) == OK
    assert get_real(s, vrs["time"]) == t + last


def test_terminate_after_a_failed_step_names_the_failure(slave_factory):
    """FMI 2.0.4 allows only Reset, FreeInstance, SetFMUstate and Get after fmi2Error; the usual
    importer sequence terminate-then-free gets one logged refusal naming the failed step."""
    s = slave_factory()
    s.init()
    assert s.raw("fmi2DoStep", s.component, 0.0, 11.0, 1) == ERROR  # beyond the 10 s limit
    expect_error(s, "fmi2Terminate")
    assert any("Error state because fmi2DoStep failed" in m["message"]
               for m in errors_logged("fmi2Terminate"))
    assert s.raw("fmi2Reset", s.component) == OK

"""The FMI 3.0 Co-Simulation FMU, target/fmu/TurboRotor-fmi3.fmu (or $TURBOROTOR_FMU3): fmpy's
validation, results bit-identical to the FMI 2.0 FMU on the same grid, FMU-state round trips,
and the bad-input classes of the FMI 2.0 tests (out-of-range values, calls in the wrong state,
unknown value references, NULL pointers), each answered with fmi3Error and a logged reason."""

import ctypes
import os
import pathlib

from fmpy.validation import validate_fmu
import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3LogMessageCallback, fmi3FMUState

from conftest import FMU, REPO, packaged, value_references

FMU3 = pathlib.Path(os.environ.get("TURBOROTOR_FMU3", REPO / "target" / "fmu" / "TurboRotor-fmi3.fmu"))
ERROR = 3
INPUT_DERIVATIVE_CLAUSE = ", or extrapolated linearly with the first derivative given by fmi2SetRealInputDerivatives"
H = 2e-4

MESSAGES = []


def _log(environment, status, category, message):
    MESSAGES.append((status, message.decode("utf-8", "replace") if message else ""))


LOGGER = fmi3LogMessageCallback(_log)


def errors(function=None):
    return [m for s, m in MESSAGES if s == ERROR and (function is None or function in m)]


@pytest.fixture(autouse=True)
def clear_messages():
    MESSAGES.clear()
    yield


@pytest.fixture(scope="module")
def fmu3_path():
    return packaged(FMU3)


@pytest.fixture(scope="module")
def md3(fmu3_path):
    return read_model_description(str(fmu3_path))


@pytest.fixture(scope="module")
def unzip3(fmu3_path, tmp_path_factory):
    return extract(str(fmu3_path), unzipdir=str(tmp_path_factory.mktemp("fmu3") / "TurboRotor"))


@pytest.fixture(scope="module")
def vr3(md3):
    return value_references(md3)


@pytest.fixture
def slave(unzip3, md3):
    made = []

    def make(**kwargs):
        s = FMU3Slave(guid=md3.guid, unzipDirectory=unzip3,
                      modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="fmi3-test")
        s.instantiate(logMessage=_log, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.freeInstance()
        except Exception:
            pass
        s.freeLibrary()


def outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output"]


def test_fmpy_validates_the_fmi3_fmu(fmu3_path, md3):
    assert validate_fmu(str(fmu3_path)) == []
    assert md3.fmiVersion == "3.0"
    cs = md3.coSimulation
    assert cs.modelIdentifier == "TurboRotor"
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate  # fmpy's spelling of both standards' flags
    assert cs.canHandleVariableCommunicationStepSize
    assert not cs.hasEventMode and not cs.providesIntermediateUpdate
    assert not cs.canReturnEarlyAfterIntermediateUpdate and not cs.providesEvaluateDiscreteStates


def test_same_variables_units_and_starts_as_fmi2(md3, model_description):
    two = {v.name: v for v in model_description.modelVariables}
    three = {v.name: v for v in md3.modelVariables}
    assert list(two) == list(three)
    type_names = {"Real": "Float64", "Boolean": "Boolean", "String": "String"}
    for name, v2 in two.items():
        v3 = three[name]
        assert type_names[v2.type] == v3.type, name
        assert (v2.causality, v2.variability, v2.initial) == (v3.causality, v3.variability, v3.initial), name
        assert (v2.unit, v2.displayUnit, v2.declaredType.name if v2.declaredType else None) == (
            v3.unit, v3.displayUnit, v3.declaredType.name if v3.declaredType else None), name
        assert (v2.min, v2.max, v2.start) == (v3.min, v3.max, v3.start), name
        # FMI 3.0 Co-Simulation has no input derivatives: that clause is left out.
        assert v3.description == v2.description.replace(INPUT_DERIVATIVE_CLAUSE, ""), name
        if v2.type == "Real":
            assert v2.valueReference == v3.valueReference, name
    assert len({v.valueReference for v in md3.modelVariables}) == len(md3.modelVariables)
    assert len(md3.outputs) == len(model_description.outputs)
    assert len(md3.initialUnknowns) == len(model_description.initialUnknowns)


@pytest.mark.parametrize("stop, interval, start_values", [
    # The default experiment's 0.01 s at 100,000 rpm, and parameters of all three types.
    (0.01, 1e-4, {"unbalance_scale": 2.0, "compressor_bearing.ring_torque_balance": True,
                  "model_file": "reference-turbo.toml"}),
    (0.003, 2.5e-4, {"free_shaft": True, "shaft.start_speed": 9000.0, "turbine.torque": 0.05}),
], ids=["prescribed", "free-shaft"])
def test_fmi3_results_are_bit_identical_to_fmi2(fmu3_path, md3, stop, interval, start_values):
    names = outputs(md3)  # probes, running outputs, bearings, whirl, shaft
    grid = dict(stop_time=stop, output_interval=interval, output=names, start_values=start_values)
    two = simulate_fmu(str(FMU), **grid)
    three = simulate_fmu(str(fmu3_path), **grid)
    assert len(two) == len(three) == round(stop / interval) + 1
    assert np.array_equal(two["time"], three["time"])
    for name in names:
        assert np.array_equal(two[name], three[name]), name
        assert np.all(np.isfinite(three[name])), name


def _run(s, vrs, t0, n):
    rows = []
    for k in range(n):
        event, terminate, early, last = s.doStep(t0 + k * H, H)
        assert (event, terminate, early) == (False, False, False)
        assert last == t0 + (k + 1) * H
        rows.append(s.getFloat64(vrs))
    return np.array(rows)


def test_state_get_set_and_serialize_round_trips(slave, md3, vr3):
    vrs = [vr3[n] for n in outputs(md3)]
    s = slave()
    s.enterInitializationMode(startTime=0.0, stopTime=0.01)
    s.exitInitializationMode()
    _run(s, vrs, 0.0, 3)
    state = s.getFMUState()
    first = _run(s, vrs, 3 * H, 4)
    s.setFloat64([vr3["shaft.speed"]], [5000.0])  # perturb, then roll back
    s.setFMUState(state)
    assert np.array_equal(_run(s, vrs, 3 * H, 4), first)
    data = s.serializeFMUState(state)
    s.freeFMUState(state)
    # Into a fresh instance, through the serialized bytes.
    other = slave()
    restored = other.deserializeFMUState(data)
    other.setFMUState(restored)
    assert np.array_equal(_run(other, vrs, 3 * H, 4), first)
    other.freeFMUState(restored)
    # A corrupted state is refused with a reason.
    bad = bytearray(data)
    bad[-2] ^= 0xFF
    with pytest.raises(FMICallException):
        other.deserializeFMUState(bytes(bad))
    assert errors("fmi3DeserializeFMUState")


def test_out_of_range_values_are_refused_with_the_range(slave, vr3):
    s = slave()
    s.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["shaft.speed"]], [-1.0])
    (message,) = errors("fmi3SetFloat64")
    assert "shaft.speed" in message and "-1" in message and "50000" in message
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["oil.viscosity_scale"]], [float("nan")])
    assert any("oil.viscosity_scale" in m and "NaN" in m for m in errors("fmi3SetFloat64"))
    # A refused call changed nothing.
    assert s.getFloat64([vr3["shaft.speed"]]) == [pytest.approx(10471.975511965977, rel=0)]


def test_calls_in_the_wrong_state_are_refused(slave, vr3):
    s = slave()
    with pytest.raises(FMICallException):
        s.doStep(0.0, H)
    assert any("not allowed in state Instantiated" in m for m in errors("fmi3DoStep"))
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["alford_scale"]], [2.0])  # a fixed parameter in Step Mode
    assert errors("fmi3SetFloat64")
    with pytest.raises(FMICallException):
        s.enterInitializationMode(startTime=0.0)
    assert any("StepMode" in m for m in errors("fmi3EnterInitializationMode"))
    with pytest.raises(FMICallException):
        s.enterEventMode()
    with pytest.raises(FMICallException):
        s.enterStepMode()
    with pytest.raises(FMICallException):
        s.doStep(1.0, H)  # not the FMU's time
    assert any("currentCommunicationPoint" in m for m in errors("fmi3DoStep"))
    s.terminate()
    with pytest.raises(FMICallException):
        s.doStep(0.0, H)
    s.reset()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.doStep(0.0, H)


def test_unknown_value_references_are_refused(slave, vr3):
    s = slave()
    s.enterInitializationMode(startTime=0.0)
    for getter, vr in [(s.getFloat64, 99999), (s.getBoolean, vr3["shaft.speed"]),
                       (s.getString, 1), (s.getInt32, vr3["shaft.speed"])]:
        with pytest.raises(FMICallException):
            getter([vr])
    assert any("#r99999#" in m for m in errors("fmi3GetFloat64"))
    assert errors("fmi3GetBoolean") and errors("fmi3GetString")
    assert any("no Int32 variables" in m for m in errors("fmi3GetInt32"))
    assert s.getBoolean([vr3["free_shaft"]]) == [False]
    assert s.getString([vr3["model_file"]]) == [b""] or s.getString([vr3["model_file"]]) == [""]


def test_null_pointers_are_refused(slave, vr3):
    s = slave()
    f = s._functions
    s.enterInitializationMode(startTime=0.0)
    assert f["fmi3GetFloat64"](s.component, None, 1, None, 1) == ERROR
    assert any("'valueReferences' is NULL" in m for m in errors("fmi3GetFloat64"))
    vr = (ctypes.c_uint32 * 1)(vr3["shaft.speed"])
    assert f["fmi3GetFloat64"](s.component, vr, 1, None, 1) == ERROR
    assert any("'values' is NULL" in m for m in errors("fmi3GetFloat64"))
    assert f["fmi3GetFMUState"](s.component, None) == ERROR
    s.exitInitializationMode()
    flag, last = fmi3Boolean(), fmi3Float64()
    assert f["fmi3DoStep"](s.component, 0.0, H, True, None, ctypes.byref(flag), ctypes.byref(flag),
                           ctypes.byref(last)) == ERROR
    assert any("'eventHandlingNeeded' is NULL" in m for m in errors("fmi3DoStep"))
    assert f["fmi3DoStep"](None, 0.0, H, True, ctypes.byref(flag), ctypes.byref(flag),
                           ctypes.byref(flag), ctypes.byref(last)) == ERROR


def test_instantiation_refusals_are_logged(unzip3, md3):
    fmu = FMU3Slave(guid="not-the-token", unzipDirectory=unzip3,
                    modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="bad")
    with pytest.raises(Exception):
        fmu.instantiate(logMessage=_log)
    assert any("instantiationToken 'not-the-token'" in m for m in errors("fmi3InstantiateCoSimulation"))
    fmu.guid = md3.guid
    with pytest.raises(Exception):
        fmu.instantiate(logMessage=_log, eventModeUsed=True)
    assert any("hasEventMode" in m for m in errors("fmi3InstantiateCoSimulation"))
    instance = fmu.fmi3InstantiateModelExchange(b"me", md3.guid.encode(), None, False, False, None, LOGGER)
    assert not instance
    assert any("Model Exchange" in m for m in errors("fmi3InstantiateModelExchange"))
    fmu.freeLibrary()


def test_unsupported_functions_answer_with_a_reason(slave):
    s = slave()
    f = s._functions
    for name, args in [
        ("fmi3EnterConfigurationMode", ()),
        ("fmi3GetNumberOfContinuousStates", (None,)),
        ("fmi3SetTime", (0.0,)),
        ("fmi3EvaluateDiscreteStates", ()),
        ("fmi3GetDirectionalDerivative", (None, 0, None, 0, None, 0, None, 0)),
        ("fmi3GetNumberOfVariableDependencies", (0, None)),
    ]:
        assert f[name](s.component, *args) == ERROR, name
        assert any("not supported" in m for m in errors(name)), name

"""fmi2Get/Set/Free/Serialize/DeSerializeFMUstate (checklist section 7)."""

import ctypes
import pickle

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2FMUstate

from conftest import errors_logged, run_python

H = 2e-4


def test_get_set_state_continues_identically(slave_factory, output_vrs, vrs):
    s = slave_factory()
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 5)
    state = s.fmu.getFMUstate()
    first = s.run(output_vrs, 5 * H, H, 5)
    s.fmu.setReal([vrs["shaft.speed"]], [5000.0])  # perturb, then roll back
    s.fmu.setFMUstate(state)
    second = s.run(output_vrs, 5 * H, H, 5)
    assert np.array_equal(first, second)
    assert s.fmu.getReal([vrs["shaft.speed"]]) == [pytest.approx(10471.975511965977, rel=0)]
    s.fmu.freeFMUstate(state)


def test_get_state_overwrites_in_place_and_free_sets_null(slave_factory, output_vrs, vrs):
    s = slave_factory()
    s.init(stop=0.01)
    state = fmi2FMUstate()
    assert s.raw("fmi2GetFMUstate", s.component, ctypes.byref(state)) == 0
    handle = state.value
    s.run(output_vrs, 0.0, H, 3)
    assert s.raw("fmi2GetFMUstate", s.component, ctypes.byref(state)) == 0
    assert state.value == handle, "a non-NULL state is overwritten, not reallocated"
    after3 = s.run(output_vrs, 3 * H, H, 2)
    assert s.raw("fmi2SetFMUstate", s.component, state) == 0
    assert np.array_equal(s.run(output_vrs, 3 * H, H, 2), after3)
    assert s.raw("fmi2FreeFMUstate", s.component, ctypes.byref(state)) == 0
    assert not state.value
    # Freeing a NULL state is a no-op.
    assert s.raw("fmi2FreeFMUstate", s.component, ctypes.byref(state)) == 0


def test_state_restores_parameters_and_phase(slave_factory, vrs):
    s = slave_factory()
    s.fmu.setReal([vrs["alford_scale"]], [3.0])
    before = s.fmu.getFMUstate()  # instantiated, alford_scale = 3
    s.init(stop=0.01)
    s.fmu.setFMUstate(before)
    # Back in the instantiated state: initialization can be done again.
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getReal([vrs["alford_scale"]]) == [3.0]
    s.fmu.exitInitializationMode()


def test_serialized_state_continues_in_fresh_process(slave_factory, output_vrs, unzipdir, model_description, tmp_path):
    s = slave_factory()
    s.init(stop=0.01, reals={vrs_key: v for vrs_key, v in []})
    s.run(output_vrs, 0.0, H, 4)
    state = s.fmu.getFMUstate()
    data = s.fmu.serializeFMUstate(state)
    expected = s.run(output_vrs, 4 * H, H, 6)
    blob = tmp_path / "state.bin"
    blob.write_bytes(bytes(data))
    out = tmp_path / "continued.pkl"
    code = """
        import pickle, sys
        from fmpy import read_model_description
        from conftest import Slave
        unzipdir, blob, out, h = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
        md = read_model_description(unzipdir)
        outputs = [v.valueReference for v in md.modelVariables if v.causality == 'output']
        s = Slave(unzipdir, md, name='fresh')
        assert s.ok
        state = s.fmu.deSerializeFMUstate(open(blob, 'rb').read())
        s.fmu.setFMUstate(state)
        rows = s.run(outputs, 4 * h, h, 6)
        pickle.dump(rows.tolist(), open(out, 'wb'))
        s.fmu.freeFMUstate(state)
        s.free()
    """
    r = run_python(code, unzipdir, blob, out, H)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(np.array(pickle.load(open(out, "rb"))), expected)


@pytest.mark.parametrize("damage", ["truncated", "header", "flipped", "garbage", "empty"])
def test_corrupt_serialized_state_is_rejected(slave_factory, damage):
    s = slave_factory()
    s.init(stop=0.01)
    good = bytes(s.fmu.serializeFMUstate(s.fmu.getFMUstate()))
    bad = {
        "truncated": good[:-3],
        "header": good[:20],
        "flipped": good[:-5] + bytes([good[-5] ^ 0x20]) + good[-4:],
        "garbage": b"\x00" * len(good),
        "empty": b"",
    }[damage]
    with pytest.raises(FMICallException) as e:
        s.fmu.deSerializeFMUstate(bad)
    assert e.value.status == 3
    assert errors_logged("fmi2DeSerializeFMUstate")


def test_reset_restores_start_values(slave_factory, output_vrs, vrs):
    s = slave_factory()
    s.fmu.setReal([vrs["unbalance_scale"], vrs["shaft.speed"]], [4.0, 2000.0])
    s.fmu.setBoolean([vrs["turbine_bearing.seized"]], [True])
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 2)
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getReal([vrs["unbalance_scale"], vrs["shaft.speed"]]) == [1.0, 10471.975511965977]
    assert s.fmu.getBoolean([vrs["turbine_bearing.seized"]]) == [False]
    assert s.fmu.getReal([vrs["time"]]) == [0.0]

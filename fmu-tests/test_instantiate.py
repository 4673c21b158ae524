"""fmi2Instantiate, resources, model files, logging (checklist sections 5 and 6)."""

import ctypes
import pathlib
import shutil

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2ModelExchange

from conftest import LOG, NULL, errors_logged, run_python

H = 2e-4


# ---- instantiation failures ---------------------------------------------------------------------

def _failed(s, needle):
    assert not s.ok
    assert any(needle in m["message"] for m in errors_logged("fmi2Instantiate")), [m["message"] for m in LOG]


def test_wrong_guid(slave_factory):
    _failed(slave_factory(guid="00000000-0000-0000-0000-000000000000"), "GUID")


def test_model_exchange_is_refused(slave_factory):
    _failed(slave_factory(fmu_type=fmi2ModelExchange), "Co-Simulation")


def test_empty_instance_name(slave_factory):
    _failed(slave_factory(name=""), "instanceName")


def test_null_resource_location_needs_resources_for_the_default_model(slave_factory):
    _failed(slave_factory(resource_uri=NULL), "fmuResourceLocation was NULL")


@pytest.mark.parametrize("uri", ["http://example.com/resources", "file://otherhost/opt/resources",
                                 "relative/resources", "file:///nonexistent/dir"])
def test_unusable_resource_locations(slave_factory, uri):
    s = slave_factory(resource_uri=uri)
    assert not s.ok
    assert errors_logged("fmi2Instantiate")


# ---- resource URI forms and unusual paths -----------------------------------------------------------

@pytest.mark.parametrize("form", ["file:///{}", "file:/{}", "file://localhost/{}", "file:///{}/"])
def test_resource_uri_forms(slave_factory, unzipdir, output_vrs, form):
    resources = str(pathlib.Path(unzipdir, "resources").resolve()).lstrip("/")
    s = slave_factory(resource_uri=form.format(resources))
    assert s.ok, [m["message"] for m in LOG]
    s.init(stop=0.01)
    assert np.all(np.isfinite(s.run(output_vrs, 0.0, H, 1)))


def test_path_with_spaces_percent_and_non_ascii(unzipdir, model_description, tmp_path, output_vrs, fmu_path, slave_factory):
    odd = tmp_path / "dir with spaces" / "Müller %20 ñ 日本"
    shutil.copytree(unzipdir, odd)
    # fmpy percent-encodes the path (Path.as_uri) for fmi2Instantiate.
    s = slave_factory(unzipdir=str(odd))
    assert s.ok, [m["message"] for m in LOG]
    s.init(stop=0.01)
    assert np.all(np.isfinite(s.run(output_vrs, 0.0, H, 2)))
    result = simulate_fmu(str(odd), stop_time=0.001, output_interval=5e-4)  # an extracted FMU directory
    assert result["time"][-1] == pytest.approx(0.001)


# ---- model files --------------------------------------------------------------------------------

def _reference_text(unzipdir):
    return pathlib.Path(unzipdir, "resources", "reference-turbo.toml").read_text()


def _init_with_model_file(s, vrs, model_file):
    s.fmu.setString([vrs["model_file"]], [model_file])
    s.fmu.setupExperiment(startTime=0.0, stopTime=0.01)
    s.fmu.enterInitializationMode()
    return s.raw("fmi2ExitInitializationMode", s.component)


def test_model_file_relative_to_resources_and_absolute(slave_factory, unzipdir, vrs, tmp_path):
    copy = tmp_path / "fmu"
    shutil.copytree(unzipdir, copy)
    (copy / "resources" / "copy.toml").write_text(_reference_text(unzipdir))
    (tmp_path / "absolute.toml").write_text(_reference_text(unzipdir))
    for model_file in ["copy.toml", str(tmp_path / "absolute.toml")]:
        s = slave_factory(unzipdir=str(copy))
        assert _init_with_model_file(s, vrs, model_file) == 0, [m["message"] for m in LOG]


def test_model_without_two_floating_bush_bearings_or_five_probes_is_refused(slave_factory, unzipdir, vrs, tmp_path):
    text = _reference_text(unzipdir)
    last_probe = text.rindex("[[probe]]")
    end_of_probe = text.index("\n\n", last_probe)
    four_probes = text[:last_probe] + text[end_of_probe:]
    first_bearing = text.index("[[bearing]]")
    one_bearing = text[:first_bearing] + text[text.index("[[bearing]]", first_bearing + 1):]
    cases = {"probes.toml": (four_probes, "probes"), "bearings.toml": (one_bearing, "bearings")}
    for name, (content, needle) in cases.items():
        (tmp_path / name).write_text(content)
        s = slave_factory()
        assert _init_with_model_file(s, vrs, str(tmp_path / name)) == 3
        assert any(needle in m["message"] for m in errors_logged("fmi2ExitInitializationMode")), \
            [m["message"] for m in LOG]


def test_missing_model_file_names_the_path_and_percent_is_not_a_format(slave_factory, vrs):
    s = slave_factory()
    odd = "/nonexistent/no%20such%s%d%x.toml"
    assert _init_with_model_file(s, vrs, odd) == 3
    messages = [m["message"] for m in errors_logged("fmi2ExitInitializationMode")]
    assert any(odd in m for m in messages), messages


# ---- logging ------------------------------------------------------------------------------------

def test_logger_gets_instance_name_category_and_environment(slave_factory):
    s = slave_factory(name="rotor-7", environment=0x1234)
    assert s.ok
    s.raw("fmi2DoStep", s.component, 0.0, H, 1)  # wrong state: logged error
    errors = errors_logged("fmi2DoStep")
    assert errors and errors[0]["instance"] == "rotor-7"
    assert errors[0]["category"] == "logStatusError"
    assert errors[0]["env"] == 0x1234


def test_logging_off_reports_errors_only(slave_factory, output_vrs):
    s = slave_factory(logging_on=False)
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 1)
    assert LOG == []
    s.raw("fmi2DoStep", s.component, 0.0, -1.0, 1)
    assert errors_logged("fmi2DoStep")


def test_logging_on_reports_events(slave_factory):
    s = slave_factory(logging_on=True)
    s.init(stop=0.01)
    assert any(m["category"] == "logEvents" for m in LOG)
    assert not any(m["category"] == "logCalls" for m in LOG), "logCalls is off until requested"


def test_set_debug_logging(slave_factory, output_vrs):
    s = slave_factory(logging_on=False)
    cats = (ctypes.c_char_p * 1)(b"logCalls")
    assert s.raw("fmi2SetDebugLogging", s.component, 1, 1, cats) == 0
    s.init(stop=0.01)
    assert any(m["category"] == "logCalls" and "fmi2ExitInitializationMode" in m["message"] for m in LOG)
    assert not any(m["category"] == "logEvents" for m in LOG)
    assert s.raw("fmi2SetDebugLogging", s.component, 0, 0, None) == 0  # all off
    LOG.clear()
    s.run(output_vrs, 0.0, H, 1)
    assert LOG == []
    bad = (ctypes.c_char_p * 1)(b"noSuchCategory")
    assert s.raw("fmi2SetDebugLogging", s.component, 1, 1, bad) == 3
    assert errors_logged("fmi2SetDebugLogging")


def test_instantiate_copies_name_and_callbacks(unzipdir):
    # The caller's name buffer and callback struct are overwritten after fmi2Instantiate; the FMU
    # must keep logging with the original name through the original logger (in a subprocess:
    # an FMU keeping the pointers would crash).
    code = """
        import ctypes, pathlib, sys
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave
        import conftest
        unzipdir = sys.argv[1]
        md = read_model_description(unzipdir)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier='TurboRotor', instanceName='x')
        callbacks = conftest.make_callbacks()
        name = ctypes.create_string_buffer(b'original-name')
        comp = fmu.fmi2Instantiate(ctypes.cast(name, ctypes.c_char_p), 1, md.guid.encode(),
                                   pathlib.Path(unzipdir, 'resources').as_uri().encode(), ctypes.byref(callbacks), 0, 1)
        assert comp
        ctypes.memset(name, ord('X'), 13)
        ctypes.memset(ctypes.addressof(callbacks), 0, ctypes.sizeof(callbacks))
        status = fmu._functions['fmi2DoStep'](comp, 0.0, 1e-4, 1)
        assert status == 3
        names = {m['instance'] for m in conftest.LOG if m['status'] == 3}
        assert names == {'original-name'}, names
        fmu.fmi2FreeInstance(comp)
        print('ok')
    """
    r = run_python(code, unzipdir)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_missing_callbacks_return_null_without_crashing(unzipdir, model_description):
    from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions

    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir, modelIdentifier="TurboRotor",
                    instanceName="x")
    uri = pathlib.Path(unzipdir, "resources").as_uri().encode()
    assert fmu.fmi2Instantiate(b"x", 1, model_description.guid.encode(), uri, None, 0, 1) is None
    no_logger = fmi2CallbackFunctions()  # every pointer NULL
    assert fmu.fmi2Instantiate(b"x", 1, model_description.guid.encode(), uri, ctypes.byref(no_logger), 0, 1) is None
    fmu.freeLibrary()


def test_working_directory_is_not_changed(slave_factory, output_vrs):
    import os

    before = os.getcwd()
    s = slave_factory()
    s.init(stop=0.01)
    s.run(output_vrs, 0.0, H, 2)
    assert os.getcwd() == before

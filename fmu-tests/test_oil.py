"""Oil inputs: oil.supply_temperature (Walther law of the model's [oil]) and oil.viscosity_scale.
Each input gives the run of the model file with the films' temperatures or viscosities written
accordingly; hotter oil is thinner: less friction power, larger eccentricities. Bad values are
refused with a logged message naming the variable, the value and the range."""

import ctypes
import math
import re

import numpy as np
import pytest

from conftest import REPO, errors_logged

SPEED = 100_000 / 60 * 2 * math.pi
H = 5e-5
REFERENCE = REPO / "resources" / "reference-turbo.toml"
OIL_MODEL = REPO / "examples" / "models" / "reference-turbo-oil-temperature.toml"
OUT = ["total_friction_power", "compressor_bearing.outer_eccentricity",
       "turbine_bearing.outer_eccentricity", "compressor_bearing.inner_eccentricity",
       "turbine_bearing.inner_eccentricity"]


def _rows(slave_factory, vrs, reals, strings=None, n=500):
    """Every output of OUT at every communication point."""
    s = slave_factory()
    if strings:
        s.fmu.setString([vrs[k] for k in strings], list(strings.values()))
    s.init(reals={vrs["shaft.speed"]: SPEED, **{vrs[k]: v for k, v in reals.items()}})
    return s.run([vrs[x] for x in OUT], 0.0, H, n), s


def _run(slave_factory, vrs, reals, strings=None, n=500):
    s = slave_factory()
    if strings:
        s.fmu.setString([vrs[k] for k in strings], list(strings.values()))
    s.init(reals={vrs["shaft.speed"]: SPEED, **{vrs[k]: v for k, v in reals.items()}})
    rows = s.run([vrs[x] for x in OUT], 0.0, H, n)
    # Means over the last 5 ms (the ring speed ratio is prescribed: films settle quickly).
    return {name: rows[-100:, i].mean() for i, name in enumerate(OUT)}, s


def test_hotter_oil_lowers_friction_and_raises_eccentricity(slave_factory, vrs):
    cold, _ = _run(slave_factory, vrs, {"oil.supply_temperature": 273.15 + 60},
                   {"model_file": str(OIL_MODEL)})
    hot, _ = _run(slave_factory, vrs, {"oil.supply_temperature": 273.15 + 120},
                  {"model_file": str(OIL_MODEL)})
    assert hot["total_friction_power"] < 0.9 * cold["total_friction_power"], (hot, cold)
    for name in OUT[1:3]:
        assert hot[name] > cold[name], (name, hot[name], cold[name])


def test_supply_temperature_raises_every_film_temperature_by_its_change(slave_factory, vrs,
                                                                         tmp_path):
    # A supply 30 K above 90 degC runs every film given by a temperature 30 K hotter: the same
    # run as the model file with each film temperature written 30 K higher (its Walther viscosity
    # computed by the model parser), with the supply at its 90 degC start value.
    text = OIL_MODEL.read_text()
    films = re.findall(r'(inner|outer)_temperature = "(\d+) degC"', text)
    assert len(films) == 4, films
    hotter = re.sub(r'(inner|outer)_temperature = "(\d+) degC"',
                    lambda m: f'{m[1]}_temperature = "{int(m[2]) + 30} degC"', text)
    model = tmp_path / "films-30K-hotter.toml"
    model.write_text(hotter)
    supply, _ = _rows(slave_factory, vrs, {"oil.supply_temperature": 273.15 + 120},
                      {"model_file": str(OIL_MODEL)})
    written, _ = _rows(slave_factory, vrs, {}, {"model_file": str(model)})
    assert np.allclose(supply, written, rtol=1e-12, atol=0.0), np.abs(supply / written - 1).max()


def test_supply_temperature_can_change_during_the_run(slave_factory, vrs):
    s = slave_factory()
    s.fmu.setString([vrs["model_file"]], [str(OIL_MODEL)])
    s.init(reals={vrs["shaft.speed"]: SPEED})
    fp = vrs["total_friction_power"]
    s.run([fp], 0.0, H, 200)
    before = s.fmu.getReal([fp])[0]
    s.fmu.setReal([vrs["oil.supply_temperature"]], [273.15 + 150])
    assert s.fmu.getReal([vrs["oil.supply_temperature"]])[0] == 273.15 + 150
    rows = s.run([fp], 200 * H, H, 200)
    assert rows[-1, 0] < 0.9 * before
    assert np.all(np.isfinite(rows))


def test_viscosity_scale_without_an_oil_model(slave_factory, vrs, tmp_path):
    # The default model gives viscosities directly: the supply temperature has no effect, and
    # the scale acts as the model file with every film viscosity multiplied by it.
    base, _ = _run(slave_factory, vrs, {}, n=300)
    warm, _ = _run(slave_factory, vrs, {"oil.supply_temperature": 273.15 + 150}, n=300)
    assert warm == base
    text = REFERENCE.read_text()
    pattern = r'(inner|outer)_viscosity = "([0-9.]+) mPa\*s"'
    assert len(re.findall(pattern, text)) == 4
    halved = re.sub(pattern, lambda m: f'{m[1]}_viscosity = "{float(m[2]) / 2!r} mPa*s"', text)
    model = tmp_path / "viscosities-halved.toml"
    model.write_text(halved)
    scaled, _ = _rows(slave_factory, vrs, {"oil.viscosity_scale": 0.5}, n=300)
    written, _ = _rows(slave_factory, vrs, {}, {"model_file": str(model)}, n=300)
    assert np.array_equal(scaled, written), np.abs(scaled / written - 1).max()
    # and the halved films run thinner than the base.
    assert scaled[-1, 0] < 0.8 * base["total_friction_power"]


@pytest.mark.parametrize("name,value", [("oil.supply_temperature", math.nan),
                                        ("oil.supply_temperature", 273.15 - 51),
                                        ("oil.supply_temperature", 273.15 + 201),
                                        ("oil.supply_temperature", math.inf),
                                        ("oil.viscosity_scale", 0.0),
                                        ("oil.viscosity_scale", math.nan)])
def test_bad_oil_inputs_are_refused_with_a_message(slave_factory, vrs, name, value):
    s = slave_factory()
    s.init(reals={vrs["shaft.speed"]: SPEED})
    vr = (ctypes.c_uint * 1)(vrs[name])
    before = s.fmu.getReal([vrs[name]])[0]
    status = s.raw("fmi2SetReal", s.component, vr, 1, (ctypes.c_double * 1)(value))
    assert status == 3
    messages = [m["message"] for m in errors_logged("fmi2SetReal")]
    assert any(name in m and str(value).lower()[:3] in m.lower() for m in messages), messages
    if name == "oil.supply_temperature":
        assert any("[223.15, 473.15]" in m for m in messages), messages
    assert s.fmu.getReal([vrs[name]])[0] == before

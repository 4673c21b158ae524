"""Every class of bad study file is rejected before anything runs, naming field, value and form."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from conftest import REPO, SMALL_STUDY, write
from turborotor_studies.spec import Catalog, SpecError, load_spec, parse_spec
from turborotor_studies.units import MIL

EXAMPLES = REPO / "examples" / "studies"


def _parse(text: str, catalog: Catalog, base: Path = REPO):
    return parse_spec(text, catalog, base_dir=base, source="t.toml")


def test_the_small_study_reads_in_si(catalog: Catalog) -> None:
    spec = _parse(SMALL_STUDY, catalog)
    assert spec.method == "lhs" and spec.samples == 16 and spec.seed == 7
    assert spec.transient.speeds == pytest.approx((80000 * math.pi / 30, 120000 * math.pi / 30), rel=1e-15)
    assert spec.transient.duration == 0.02 and spec.transient.step == pytest.approx(1e-3)
    p = spec.parameters[0]
    assert (p.mean, p.std, p.low, p.high) == pytest.approx((MIL, 0.08 * MIL, 0.8 * MIL, 1.2 * MIL))
    assert spec.limits[0].max == pytest.approx(1.5 * MIL)
    assert spec.stability.count == 3 and spec.stability.modes == 4


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_the_examples_are_valid(path: Path, catalog: Catalog) -> None:
    spec = load_spec(path, catalog)
    assert spec.parameters


# (what to replace in SMALL_STUDY, with what, the field the message names, words it must contain)
BAD = {
    "toml syntax": ('seed = 7', 'seed = = 7', "TOML", "not valid TOML"),
    "unknown top-level key": ('[transient]', '[transients]', "top level.transients", "unknown key"),
    "unknown key in study": ('seed = 7', 'seed = 7\nsampels = 3', "study.sampels", "allowed keys"),
    "unknown key in parameter": ('distribution = "uniform"', 'distribution = "uniform"\nspread = 1', "parameter[2].spread", "unknown key"),
    "unknown method": ('method = "lhs"', 'method = "halton"', "study.method", "'halton' is not a method"),
    "unknown distribution": ('distribution = "uniform"', 'distribution = "beta"', "parameter[2].distribution", "'beta'"),
    "unknown parameter": ('name = "unbalance_scale"', 'name = "imbalance_scale"', "parameter[3].name", "'imbalance_scale' is not a study parameter"),
    "duplicate parameter": ('name = "compressor_bearing.outer_clearance"', 'name = "turbine_bearing.inner_clearance"', "parameter[2].name", "given twice"),
    "unknown output": ('"total_friction_power"', '"friction_total"', "transient.outputs[3]", "'friction_total' is not an output of the FMU"),
    "limit on an output not computed": ('output = "probe[1].orbit_diameter"', 'output = "probe[2].orbit_diameter"', "limit[1].output", "not an output of this study"),
    "unit mismatch": ('mean = "1.0 mil"', 'mean = "1.0 lbf"', "parameter[1].mean", "is a force"),
    "missing unit": ('mean = "1.0 mil"', 'mean = "1.0"', "parameter[1].mean", "has no unit"),
    "bare number for a length": ('mean = "1.0 mil"', 'mean = 1.0', "parameter[1].mean", "must be a string with a unit"),
    "unknown unit": ('duration = "0.02 s"', 'duration = "0.02 secs"', "transient.duration", "unknown unit 'secs'"),
    "speed unit mismatch": ('"80000 rpm"', '"80000 mil"', "transient.speeds", "is a length"),
    "limit unit mismatch": ('max = "1.5 mil"', 'max = "1.5 rpm"', "limit[1].max", "rotational speed"),
    "low above high": ('low = "1.8 mil"', 'low = "2.4 mil"', "parameter[2].high", "must be above low"),
    "mean outside truncation": ('mean = "1.0 mil"', 'mean = "1.3 mil"', "parameter[1].mean", "between low and high"),
    "negative std": ('std = "0.08 mil"', 'std = "-0.08 mil"', "parameter[1].std", "must be > 0"),
    "mode outside": ('mode = 1.0', 'mode = 3.0', "parameter[3].mode", "between low and high"),
    "value outside the FMU range": ('high = "2.2 mil"', 'high = "2 mm"', "parameter[2].high", "outside the allowed range"),
    "negative clearance": ('low = "1.8 mil"', 'low = "-1.8 mil"', "parameter[2].low", "outside the allowed range"),
    "speed out of range": ('"80000 rpm"', '"800000 rpm"', "transient.speeds[1]", "outside (0, 50000]"),
    "duration too short": ('duration = "0.02 s"', 'duration = "1 ms"', "transient.duration", "outside 0.002 s"),
    "step does not divide": ('step = "1 ms"', 'step = "0.7 ms"', "transient.step", "equal steps"),
    "wall budget out of range": ('step = "1 ms"', 'step = "1 ms"\nmax_wall = "0.5 s"', "transient.max_wall", "outside 1 s to 1e6 s"),
    "zero samples": ('samples = 16', 'samples = 0', "study.samples", "outside the allowed range 1"),
    "samples not a number": ('samples = 16', 'samples = "16"', "study.samples", "whole number"),
    "samples for a grid": ('method = "lhs"', 'method = "grid"', "study.samples", "not for method \"grid\""),
    "sobol not a power of 2": ('method = "lhs"\nsamples = 16', 'method = "sobol"\nsamples = 12', "study.samples", "not a power of 2"),
    "missing distribution field": ('mode = 1.0\n', '', "parameter[3].mode", "needs high, low, mode"),
    "field of another distribution": ('mode = 1.0', 'mode = 1.0\nmean = 1.0', "parameter[3].mean", "not used by distribution"),
    "stability sweep": ('speeds = "60000 rpm:120000 rpm:3"', 'speeds = "60000 rpm:120000 rpm"', "stability.speeds", "START:STOP:COUNT"),
    "stability sweep order": ('speeds = "60000 rpm:120000 rpm:3"', 'speeds = "120000 rpm:60000 rpm:3"', "stability.speeds", "START < STOP"),
    "limit without bound": ('max = "1.5 mil"', '', "limit[1]", "needs min, max or both"),
    "model not found": ('seed = 7', 'seed = 7\nmodel = "no-such-model.toml"', "study.model", "is not a file"),
}


@pytest.mark.parametrize("case", sorted(BAD), ids=str)
def test_bad_spec_is_rejected(case: str, catalog: Catalog) -> None:
    old, new, field, words = BAD[case]
    assert old in SMALL_STUDY, case
    with pytest.raises(SpecError) as e:
        _parse(SMALL_STUDY.replace(old, new, 1), catalog)
    message = str(e.value)
    assert e.value.field == field, message
    assert words in message, message
    assert message.startswith("t.toml: "), message


def _only(text: str, start: str, end: str | None = None) -> str:
    """SMALL_STUDY without the text from ``start`` up to ``end`` (or the end)."""
    i = text.index(start)
    j = text.index(end, i) if end else len(text)
    return text[:i] + text[j:]


def test_a_study_without_analyses_is_empty(catalog: Catalog) -> None:
    text = _only(_only(SMALL_STUDY, "[transient]", "[stability]"), "[stability]", "[[parameter]]")
    text = _only(text, "[[limit]]")
    with pytest.raises(SpecError, match="empty study: give a \\[transient\\] table"):
        _parse(text, catalog)


def test_a_study_without_varied_parameters_is_empty(catalog: Catalog) -> None:
    text = _only(SMALL_STUDY, "[[parameter]]", "[[limit]]")
    with pytest.raises(SpecError, match="empty study: no \\[\\[parameter\\]\\] varies"):
        _parse(text, catalog)
    fixed = text.replace("[[limit]]", '[[parameter]]\nname = "unbalance_scale"\ndistribution = "fixed"\nvalue = 1.0\n\n[[limit]]', 1)
    with pytest.raises(SpecError, match="no \\[\\[parameter\\]\\] varies"):
        _parse(fixed, catalog)


def test_a_parameter_the_stability_map_cannot_vary_is_rejected(catalog: Catalog) -> None:
    text = SMALL_STUDY.replace('name = "compressor_bearing.outer_clearance"', 'name = "compressor_bearing.ring_speed_ratio"')
    text = text.replace('low = "1.8 mil"\nhigh = "2.2 mil"', "low = 0.15\nhigh = 0.25")
    with pytest.raises(SpecError) as e:
        _parse(text, catalog)
    assert e.value.field == "parameter[2].name"
    assert "cannot be varied by the stability analysis" in str(e.value)
    # Without [stability] the same parameter is fine: the FMU takes it.
    spec = _parse(_only(text, "[stability]", "[[parameter]]").replace('output = "stability.min_log_dec"\nmin = -1.5', 'output = "total_friction_power"\nmax = "1 kW"'), catalog)
    assert spec.parameters[1].name == "compressor_bearing.ring_speed_ratio"


def test_an_option_missing_from_the_cli_is_named(catalog: Catalog) -> None:
    text = SMALL_STUDY.replace('name = "unbalance_scale"', 'name = "alford_scale"')
    bare = Catalog(catalog.fmu_outputs, frozenset({"--inner-clearance", "--outer-clearance"}))
    with pytest.raises(SpecError, match="stability-map has no --alford-scale"):
        _parse(text, bare)
    full = Catalog(catalog.fmu_outputs, bare.cli_options | {"--alford-scale"})
    assert _parse(text, full).parameters[2].name == "alford_scale"


def test_oil_temperature_needs_a_model_with_oil(catalog: Catalog, tmp_path: Path) -> None:
    text = _only(SMALL_STUDY, "[stability]", "[[parameter]]").replace('output = "stability.min_log_dec"\nmin = -1.5', 'output = "total_friction_power"\nmax = "1 kW"')
    text = text.replace('name = "unbalance_scale"\ndistribution = "triangular"\nlow = 0.5\nmode = 1.0\nhigh = 2.0',
                        'name = "oil.supply_temperature"\ndistribution = "uniform"\nlow = "60 degC"\nhigh = "120 degC"')
    with pytest.raises(SpecError, match="acts only through an \\[oil\\] table"):
        _parse(text, catalog)
    with_oil = text.replace("seed = 7", 'seed = 7\nmodel = "examples/models/reference-turbo-oil-temperature.toml"')
    spec = _parse(with_oil, catalog)
    assert spec.parameters[2].low == pytest.approx(333.15)


def test_an_unreadable_file_is_named(catalog: Catalog, tmp_path: Path) -> None:
    with pytest.raises(SpecError, match="missing.toml: file: cannot be read"):
        load_spec(tmp_path / "missing.toml", catalog)
    with pytest.raises(SpecError, match="study: missing"):
        load_spec(write(tmp_path, "[transient]\nspeeds = []\n"), catalog)

"""The parameter table against the FMU's model description and the CLI's options."""

from __future__ import annotations

import subprocess

import pytest

from turborotor_studies.fmu_runner import fmu_variables
from turborotor_studies.parameters import NO_EFFECT, PARAMETERS, cli_arguments
from turborotor_studies.stability_runner import StabilityJob, command, run_stability
from turborotor_studies.units import MIL, quantity_of_unit


def test_every_parameter_is_an_fmu_parameter_or_input_with_its_unit(tools) -> None:
    variables = fmu_variables(tools.fmu)
    for p in PARAMETERS.values():
        causality, unit = variables[p.fmu_variable]
        assert causality in ("parameter", "input"), p.name
        assert quantity_of_unit(unit) is p.quantity, p.name


def test_clearances_become_diametral_per_bush_options() -> None:
    args = cli_arguments({
        "turbine_bearing.inner_clearance": 1.1 * MIL,
        "compressor_bearing.inner_clearance": 0.9 * MIL,
        "unbalance_scale": 2.0,
    })
    assert args == ["--inner-clearance", f"compressor_bearing={1.8 * MIL!r}m,turbine_bearing={2.2 * MIL!r}m"]
    assert PARAMETERS["unbalance_scale"].cli == NO_EFFECT


def test_the_cli_takes_the_clearance_overrides_as_written(tools) -> None:
    """A clearance changed through the table moves the stability map, and equals the CLI's own form."""
    base = StabilityJob(tools.binary, None, 6283.185307179586, 12566.370614359172, 2, 4, ())
    wide = StabilityJob(tools.binary, None, base.start, base.stop, 2, 4,
                        (("turbine_bearing.inner_clearance", 1.5 * MIL), ("compressor_bearing.inner_clearance", 1.5 * MIL)))
    a, b = run_stability(base), run_stability(wide)
    assert a["stability.min_log_dec"] != b["stability.min_log_dec"]
    same = subprocess.run(
        [tools.binary, "stability-map", "--json", "--speeds", "60000rpm:120000rpm:2", "--modes", "4", "--inner-clearance", "3mil"],
        capture_output=True, text=True, check=True,
    )
    import json

    points = json.loads(same.stdout)["points"]
    assert min(p["min_log_dec"] for p in points) == pytest.approx(b["stability.min_log_dec"], rel=1e-9)
    assert command(wide)[:3] == [tools.binary, "stability-map", "--json"]


def test_a_cli_failure_is_an_error_with_the_cli_message(tools) -> None:
    bad = StabilityJob(tools.binary, "no-such-model.toml", 1000.0, 2000.0, 2, 4, ())
    with pytest.raises(RuntimeError, match="stability-map: .*model.toml"):
        run_stability(bad)

"""The one table of study parameters: what each name means to the FMU and to the CLI.

Every parameter a study may vary is listed once, with its quantity, its FMU variable (all in SI, as
the FMU declares them) and how the stability analysis (``turborotor stability-map``) takes it. A
CLI option is used only when ``stability-map --help`` lists it, so options that a later build of
the CLI adds (the common model overrides) start working without a change here; a parameter whose
option is missing is rejected with a clear error before anything runs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .units import Quantity

BUSHES = ("compressor_bearing", "turbine_bearing")


@dataclass(frozen=True)
class CliOverride:
    """How one parameter becomes a ``stability-map`` option.

    ``option`` is the long option; ``per_bush`` means the option takes ``NAME=VALUE,NAME=VALUE``
    and values of several parameters with the same option are joined; ``format`` turns the SI
    value into the option's text.
    """

    option: str
    format: Callable[[float], str]
    bush: str | None = None


@dataclass(frozen=True)
class Parameter:
    name: str
    quantity: Quantity
    fmu_variable: str
    # None: the stability map has no such option; NO_EFFECT: the linear analysis does not see it.
    cli: CliOverride | None | str
    meaning: str
    # The FMU's allowed range in SI (closed unless the bound is exclusive), for validation.
    low: float
    high: float
    low_open: bool = False
    high_open: bool = False
    needs_oil: bool = False


NO_EFFECT = "no-effect"


def _metres(value: float) -> str:
    # repr gives the shortest text that reads back as the same double in Rust.
    return f"{value!r}m"


def _diametral(value: float) -> str:
    return _metres(2.0 * value)


def _number(value: float) -> str:
    return repr(value)


def _kelvin(value: float) -> str:
    return f"{value!r}K"


def _clearance(bush: str, film: str) -> Parameter:
    return Parameter(
        name=f"{bush}.{film}_clearance",
        quantity=Quantity.LENGTH,
        fmu_variable=f"{bush}.{film}_clearance",
        # The CLI takes DIAMETRAL clearances per bush; the study (like the FMU) radial ones.
        cli=CliOverride(f"--{film}-clearance", _diametral, bush=bush),
        meaning=f"radial {film} film clearance of the {bush.replace('_', ' ')}",
        low=0.0,
        high=0.001,
        low_open=True,
    )


def _ring_speed_ratio(bush: str) -> Parameter:
    return Parameter(
        name=f"{bush}.ring_speed_ratio",
        quantity=Quantity.DIMENSIONLESS,
        fmu_variable=f"{bush}.ring_speed_ratio",
        # --ring-speed sets every bush at once; no per-bush form in the CLI.
        cli=None,
        meaning=f"prescribed ring speed / shaft speed of the {bush.replace('_', ' ')}",
        low=0.0,
        high=1.0,
        low_open=True,
        high_open=True,
    )


PARAMETERS: dict[str, Parameter] = {
    p.name: p
    for p in (
        *(_clearance(b, f) for b in BUSHES for f in ("inner", "outer")),
        *(_ring_speed_ratio(b) for b in BUSHES),
        Parameter(
            "alford_scale",
            Quantity.DIMENSIONLESS,
            "alford_scale",
            CliOverride("--alford-scale", _number),
            "factor on every Alford cross-coupling stiffness",
            0.0,
            1000.0,
        ),
        Parameter(
            "unbalance_scale",
            Quantity.DIMENSIONLESS,
            "unbalance_scale",
            # The stability map linearises about the static equilibrium: unbalance does not enter.
            NO_EFFECT,
            "factor on every unbalance magnitude",
            0.0,
            1000.0,
        ),
        Parameter(
            "oil.supply_temperature",
            Quantity.TEMPERATURE,
            "oil.supply_temperature",
            CliOverride("--oil-temperature", _kelvin),
            "oil supply temperature (acts through the model's [oil] law)",
            223.15,
            473.15,
            needs_oil=True,
        ),
        Parameter(
            "oil.viscosity_scale",
            Quantity.DIMENSIONLESS,
            "oil.viscosity_scale",
            CliOverride("--viscosity-scale", _number),
            "factor on every film viscosity",
            0.01,
            100.0,
        ),
        *(
            Parameter(
                f"unbalance[{k}].phase_shift",
                Quantity.ANGLE,
                f"unbalance[{k}].phase_shift",
                NO_EFFECT,
                f"phase added to the model's unbalance {k}",
                -6.283185307179586,
                6.283185307179586,
            )
            for k in (1, 2)
        ),
    )
}


def in_range(p: Parameter, value: float) -> bool:
    """Whether an SI value lies in the parameter's allowed range."""
    above = value > p.low if p.low_open else value >= p.low
    below = value < p.high if p.high_open else value <= p.high
    return above and below


def range_text(p: Parameter) -> str:
    """The allowed range in SI, as text: "(0, 0.001] m"."""
    unit = f" {p.quantity.si_unit}" if p.quantity.si_unit else ""
    return f"{'(' if p.low_open else '['}{p.low:g}, {p.high:g}{')' if p.high_open else ']'}{unit}"


def cli_arguments(values: dict[str, float]) -> list[str]:
    """The ``stability-map`` options that set these parameter values (SI)."""
    grouped: dict[str, list[str]] = {}
    plain: list[str] = []
    for name in sorted(values):
        cli = PARAMETERS[name].cli
        if cli == NO_EFFECT:
            continue
        if not isinstance(cli, CliOverride):
            raise KeyError(f"parameter '{name}' has no stability-map option")
        text = cli.format(values[name])
        if cli.bush is not None:
            grouped.setdefault(cli.option, []).append(f"{cli.bush}={text}")
        else:
            plain += [cli.option, text]
    for option, parts in sorted(grouped.items()):
        plain += [option, ",".join(parts)]
    return plain


def cli_option(p: Parameter) -> str | None:
    """The CLI option a parameter needs, or None when the stability map ignores it."""
    return p.cli.option if isinstance(p.cli, CliOverride) else None

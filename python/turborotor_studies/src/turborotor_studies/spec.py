"""The study file: TOML with every quantity as a string with its unit, validated before anything runs.

``load_spec`` reads and checks the whole file against the catalogue of what the FMU and the CLI
offer (``Catalog``) and raises one ``SpecError`` that names the field, the value as written and the
expected form. Values are kept in SI.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from .parameters import NO_EFFECT, PARAMETERS, Parameter, cli_option, in_range, range_text
from .units import Quantity, UnitError, example, parse_quantity

METHODS = ("monte-carlo", "lhs", "grid", "sobol")
DISTRIBUTIONS = ("uniform", "normal", "triangular", "fixed")
MAX_SPEED = 50000.0  # rad/s: the FMU's shaft.speed range
MAX_SAMPLES = 1_000_000
MAX_STABILITY_SPEEDS = 1001
MODES_MAX = 40

STABILITY_OUTPUTS: dict[str, Quantity] = {
    # Speed where the least log dec crosses zero (empty when stable over the whole sweep).
    "stability.onset_speed": Quantity.ANGULAR_SPEED,
    # Smallest log decrement over the sweep (negative: unstable somewhere in it).
    "stability.min_log_dec": Quantity.DIMENSIONLESS,
}

_TOP_KEYS = ("study", "transient", "stability", "parameter", "limit")
_STUDY_KEYS = ("name", "method", "samples", "seed", "model")
_TRANSIENT_KEYS = ("speeds", "duration", "outputs", "step", "max_wall")
DEFAULT_MAX_WALL = 600.0  # s of wall time per run
_STABILITY_KEYS = ("speeds", "modes")
_PARAMETER_KEYS = ("name", "distribution", "mean", "std", "low", "high", "mode", "value", "levels")
_LIMIT_KEYS = ("output", "min", "max")


class SpecError(ValueError):
    """A study file that cannot run: names the file, the field, the value and the expected form."""

    def __init__(self, source: str, field: str, message: str) -> None:
        super().__init__(f"{source}: {field}: {message}")
        self.source = source
        self.field = field


@dataclass(frozen=True)
class Catalog:
    """What a study can ask for: FMU outputs with their quantity, and the stability-map options."""

    fmu_outputs: dict[str, Quantity]
    cli_options: frozenset[str]


@dataclass(frozen=True)
class ParameterSpec:
    name: str
    distribution: str
    mean: float | None = None
    std: float | None = None
    low: float | None = None
    high: float | None = None
    mode: float | None = None
    value: float | None = None
    levels: int | None = None

    @property
    def info(self) -> Parameter:
        return PARAMETERS[self.name]


@dataclass(frozen=True)
class TransientSpec:
    speeds: tuple[float, ...]  # rad/s
    duration: float  # s
    step: float  # s
    outputs: tuple[str, ...]
    max_wall: float = DEFAULT_MAX_WALL  # s of wall time before a run is stopped and recorded as failed


@dataclass(frozen=True)
class StabilitySpec:
    start: float  # rad/s
    stop: float
    count: int
    modes: int


@dataclass(frozen=True)
class LimitSpec:
    output: str
    min: float | None
    max: float | None


@dataclass(frozen=True)
class StudySpec:
    name: str
    method: str
    samples: int | None
    seed: int
    model: Path | None
    transient: TransientSpec | None
    stability: StabilitySpec | None
    parameters: tuple[ParameterSpec, ...]
    limits: tuple[LimitSpec, ...]
    output_quantities: dict[str, Quantity] = field(default_factory=dict)
    source: str = "<study>"

    @property
    def varied(self) -> tuple[ParameterSpec, ...]:
        return tuple(p for p in self.parameters if p.distribution != "fixed")


class _Reader:
    """Field access with messages that name the path in the file."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, field: str, message: str) -> SpecError:
        return SpecError(self.source, field, message)

    def table(self, data: Any, path: str, allowed: tuple[str, ...]) -> dict[str, Any]:
        if not isinstance(data, dict):
            raise self.fail(path, f"{data!r} is not a table (write [{path}] with keys {_keys(allowed)})")
        for key in data:
            if key not in allowed:
                raise self.fail(f"{path}.{key}", f"unknown key (allowed keys: {_keys(allowed)})")
        return data

    def string(self, data: dict[str, Any], path: str, key: str, required: bool = True) -> str | None:
        if key not in data:
            if required:
                raise self.fail(f"{path}.{key}", "missing (required)")
            return None
        value = data[key]
        if not isinstance(value, str) or not value.strip():
            raise self.fail(f"{path}.{key}", f"{value!r} must be a non-empty string")
        return value

    def integer(self, data: dict[str, Any], path: str, key: str, low: int, high: int) -> int | None:
        if key not in data:
            return None
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(f"{path}.{key}", f"{value!r} must be a whole number from {low} to {high}")
        if not low <= value <= high:
            raise self.fail(f"{path}.{key}", f"{value} is outside the allowed range {low} to {high}")
        return value

    def quantity(self, data: dict[str, Any], path: str, key: str, q: Quantity) -> float | None:
        if key not in data:
            return None
        value = data[key]
        if q is Quantity.DIMENSIONLESS and isinstance(value, (int, float)) and not isinstance(value, bool):
            if not math.isfinite(value):
                raise self.fail(f"{path}.{key}", f"{value!r} is not a finite number")
            return float(value)
        if not isinstance(value, str):
            raise self.fail(f"{path}.{key}", f"{value!r} must be a string with a unit, e.g. \"{example(q)}\"")
        try:
            return parse_quantity(value, q)
        except UnitError as e:
            raise self.fail(f"{path}.{key}", str(e)) from None


def _keys(allowed: tuple[str, ...]) -> str:
    return ", ".join(f"`{k}`" for k in allowed)


def load_spec(path: str | Path, catalog: Catalog) -> StudySpec:
    """Read and validate a study file."""
    path = Path(path)
    source = path.name
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise SpecError(source, "file", f"cannot be read: {e.strerror}") from None
    return parse_spec(text, catalog, base_dir=path.resolve().parent, source=source)


def parse_spec(text: str, catalog: Catalog, base_dir: Path, source: str = "<study>") -> StudySpec:
    """Validate the text of a study file (paths in it are relative to ``base_dir``)."""
    r = _Reader(source)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(source, "TOML", f"not valid TOML: {e}") from None
    r.table(data, "top level", _TOP_KEYS)
    if "study" not in data:
        raise r.fail("study", "missing: the file needs a [study] table")
    study = r.table(data["study"], "study", _STUDY_KEYS)
    name = r.string(study, "study", "name")
    method = r.string(study, "study", "method")
    if method not in METHODS:
        raise r.fail("study.method", f"'{method}' is not a method: expected one of {', '.join(METHODS)}")
    samples = r.integer(study, "study", "samples", 1, MAX_SAMPLES)
    _check_samples(r, method, samples, "samples" in study)
    seed = r.integer(study, "study", "seed", 0, 2**63 - 1)
    model = _model_path(r, study, base_dir)
    transient = _transient(r, data.get("transient"), catalog) if "transient" in data else None
    stability = _stability(r, data.get("stability")) if "stability" in data else None
    if transient is None and stability is None:
        raise r.fail("study", "empty study: give a [transient] table, a [stability] table or both")
    parameters = _parameters(r, data.get("parameter", []), method, model, stability, catalog)
    outputs = _output_quantities(transient, stability, catalog)
    limits = _limits(r, data.get("limit", []), outputs)
    return StudySpec(
        name=name,
        method=method,
        samples=samples,
        seed=0 if seed is None else seed,
        model=model,
        transient=transient,
        stability=stability,
        parameters=parameters,
        limits=limits,
        output_quantities=outputs,
        source=source,
    )


def _check_samples(r: _Reader, method: str, samples: int | None, given: bool) -> None:
    if method == "grid" and given:
        raise r.fail("study.samples", "not for method \"grid\" (the grid's levels set the sample count)")
    if method != "grid" and samples is None:
        raise r.fail("study.samples", f"missing: method \"{method}\" needs a sample count such as 200")
    if method == "sobol" and samples is not None and samples & (samples - 1):
        raise r.fail("study.samples", f"{samples} is not a power of 2 (Sobol' sequences need 2^k base samples)")


def _model_path(r: _Reader, study: dict[str, Any], base_dir: Path) -> Path | None:
    text = r.string(study, "study", "model", required=False)
    if text is None:
        return None
    path = (base_dir / text).resolve()
    if not path.is_file():
        raise r.fail("study.model", f"'{text}' is not a file (looked for {path}, relative to the study file)")
    return path


def _speed_list(r: _Reader, data: dict[str, Any], path: str) -> tuple[float, ...]:
    value = data.get("speeds")
    if not isinstance(value, list) or not value:
        raise r.fail(f"{path}.speeds", f"{value!r} must be a non-empty list such as [\"60000 rpm\", \"100000 rpm\"]")
    speeds = []
    for k, item in enumerate(value):
        speed = r.quantity({"speeds": item}, path, "speeds", Quantity.ANGULAR_SPEED)
        assert speed is not None
        if not 0.0 < speed <= MAX_SPEED:
            raise r.fail(f"{path}.speeds[{k + 1}]", f"'{item}' = {speed:g} rad/s is outside (0, {MAX_SPEED:g}] rad/s")
        if speed in speeds:
            raise r.fail(f"{path}.speeds[{k + 1}]", f"'{item}' is given twice")
        speeds.append(speed)
    return tuple(speeds)


def _transient(r: _Reader, data: Any, catalog: Catalog) -> TransientSpec:
    t = r.table(data, "transient", _TRANSIENT_KEYS)
    speeds = _speed_list(r, t, "transient")
    duration = r.quantity(t, "transient", "duration", Quantity.TIME)
    if duration is None:
        raise r.fail("transient.duration", "missing (required), e.g. \"0.3 s\"")
    if not 0.002 <= duration <= 100.0:
        raise r.fail("transient.duration", f"'{t['duration']}' = {duration:g} s is outside 0.002 s to 100 s")
    step = r.quantity(t, "transient", "step", Quantity.TIME)
    step = duration / 100.0 if step is None else step
    steps = duration / step if step > 0 else math.inf
    if step <= 0 or abs(steps - round(steps)) > 1e-6 * steps or round(steps) < 4 or round(steps) > 10**7:
        raise r.fail("transient.step", f"{step:g} s must divide the duration into 4 to 1e7 equal steps")
    outputs = t.get("outputs")
    if not isinstance(outputs, list) or not outputs:
        raise r.fail("transient.outputs", f"{outputs!r} must be a non-empty list of FMU output names")
    for k, name in enumerate(outputs):
        if name not in catalog.fmu_outputs:
            raise r.fail(
                f"transient.outputs[{k + 1}]",
                f"{name!r} is not an output of the FMU (outputs: {', '.join(sorted(catalog.fmu_outputs))})",
            )
    if len(set(outputs)) != len(outputs):
        raise r.fail("transient.outputs", "an output is listed twice")
    max_wall = r.quantity(t, "transient", "max_wall", Quantity.TIME)
    max_wall = DEFAULT_MAX_WALL if max_wall is None else max_wall
    if not 1.0 <= max_wall <= 1e6:
        raise r.fail("transient.max_wall", f"'{t['max_wall']}' = {max_wall:g} s is outside 1 s to 1e6 s")
    return TransientSpec(speeds, duration, duration / round(steps), tuple(outputs), max_wall)


def _stability(r: _Reader, data: Any) -> StabilitySpec:
    s = r.table(data, "stability", _STABILITY_KEYS)
    text = s.get("speeds", "10000 rpm:150000 rpm:29")
    parts = text.split(":") if isinstance(text, str) else []
    if len(parts) != 3:
        raise r.fail("stability.speeds", f"{text!r}: expected START:STOP:COUNT such as \"10000 rpm:150000 rpm:29\"")
    start = r.quantity({"speeds": parts[0]}, "stability", "speeds", Quantity.ANGULAR_SPEED)
    stop = r.quantity({"speeds": parts[1]}, "stability", "speeds", Quantity.ANGULAR_SPEED)
    try:
        count = int(parts[2].strip())
    except ValueError:
        raise r.fail("stability.speeds", f"count '{parts[2]}' is not a whole number") from None
    assert start is not None and stop is not None
    if not 0.0 < start < stop:
        raise r.fail("stability.speeds", f"{text!r}: expected 0 < START < STOP")
    if not 2 <= count <= MAX_STABILITY_SPEEDS:
        raise r.fail("stability.speeds", f"count {count} is outside 2 to {MAX_STABILITY_SPEEDS}")
    modes = r.integer(s, "stability", "modes", 1, MODES_MAX)
    return StabilitySpec(start, stop, count, 8 if modes is None else modes)


def _parameters(
    r: _Reader,
    data: Any,
    method: str,
    model: Path | None,
    stability: StabilitySpec | None,
    catalog: Catalog,
) -> tuple[ParameterSpec, ...]:
    if not isinstance(data, list):
        raise r.fail("parameter", "must be an array of tables: write [[parameter]]")
    out: list[ParameterSpec] = []
    for k, item in enumerate(data):
        p = _parameter(r, item, f"parameter[{k + 1}]", method)
        if any(q.name == p.name for q in out):
            raise r.fail(f"parameter[{k + 1}].name", f"'{p.name}' is given twice")
        _check_analysis(r, p, f"parameter[{k + 1}].name", model, stability, catalog)
        out.append(p)
    if not any(p.distribution != "fixed" for p in out):
        raise r.fail("parameter", "empty study: no [[parameter]] varies (give at least one that is not \"fixed\")")
    return tuple(out)


def _parameter(r: _Reader, item: Any, path: str, method: str) -> ParameterSpec:
    t = r.table(item, path, _PARAMETER_KEYS)
    name = r.string(t, path, "name")
    if name not in PARAMETERS:
        raise r.fail(f"{path}.name", f"'{name}' is not a study parameter (parameters: {', '.join(PARAMETERS)})")
    info = PARAMETERS[name]
    dist = r.string(t, path, "distribution")
    if dist not in DISTRIBUTIONS:
        raise r.fail(f"{path}.distribution", f"'{dist}' is not a distribution: expected one of {', '.join(DISTRIBUTIONS)}")
    values = {k: r.quantity(t, path, k, info.quantity) for k in ("mean", "std", "low", "high", "mode", "value")}
    levels = r.integer(t, path, "levels", 1, 10000)
    _check_fields(r, path, dist, method, t, levels)
    spec = ParameterSpec(name=name, distribution=dist, levels=levels, **values)
    _check_ranges(r, path, spec, info, t)
    return spec


_FIELDS = {
    "uniform": ({"low", "high"}, set()),
    "normal": ({"mean", "std"}, {"low", "high"}),
    "triangular": ({"low", "mode", "high"}, set()),
    "fixed": ({"value"}, set()),
}


def _check_fields(r: _Reader, path: str, dist: str, method: str, t: dict[str, Any], levels: int | None) -> None:
    required, optional = _FIELDS[dist]
    for key in sorted(required):
        if key not in t:
            raise r.fail(f"{path}.{key}", f"missing: distribution \"{dist}\" needs {', '.join(sorted(required))}")
    for key in ("mean", "std", "low", "high", "mode", "value"):
        if key in t and key not in required | optional:
            raise r.fail(f"{path}.{key}", f"not used by distribution \"{dist}\" (it takes {', '.join(sorted(required | optional))})")
    if method == "grid" and dist not in ("uniform", "fixed"):
        raise r.fail(f"{path}.distribution", f"\"{dist}\" cannot span a grid: use \"uniform\" with levels, or \"fixed\"")
    if method == "grid" and dist == "uniform" and levels is None:
        raise r.fail(f"{path}.levels", "missing: a grid parameter needs levels (points from low to high, both included)")
    if levels is not None and (method != "grid" or dist != "uniform"):
        raise r.fail(f"{path}.levels", "only for \"uniform\" parameters of a \"grid\" study")


def _check_ranges(r: _Reader, path: str, p: ParameterSpec, info: Parameter, t: dict[str, Any]) -> None:
    if p.low is not None and p.high is not None and not p.low < p.high:
        raise r.fail(f"{path}.high", f"high = {t['high']!r} must be above low = {t['low']!r}")
    if p.std is not None and not p.std > 0:
        raise r.fail(f"{path}.std", f"{t['std']!r} must be > 0")
    if p.mean is not None and p.low is not None and p.high is not None and not p.low <= p.mean <= p.high:
        raise r.fail(f"{path}.mean", f"{t['mean']!r} must lie between low and high")
    if p.mode is not None and not p.low <= p.mode <= p.high:
        raise r.fail(f"{path}.mode", f"{t['mode']!r} must lie between low and high")
    for key in ("low", "high", "value", "mean"):
        v = getattr(p, key)
        if v is not None and not in_range(info, v):
            raise r.fail(f"{path}.{key}", f"{t[key]!r} = {v:g} is outside the allowed range {range_text(info)} of {info.name}")
    if p.distribution == "normal" and (p.low is None) != (p.high is None):
        raise r.fail(f"{path}.{'high' if p.low is not None else 'low'}", "truncation needs both low and high")


def _check_analysis(
    r: _Reader, p: ParameterSpec, path: str, model: Path | None, stability: StabilitySpec | None, catalog: Catalog
) -> None:
    info = p.info
    if info.needs_oil and not _model_has_oil(model):
        raise r.fail(
            path,
            f"'{p.name}' acts only through an [oil] table, and the "
            f"{'model ' + model.name if model else 'embedded reference model'} has none "
            "(give study.model a model with [oil], e.g. examples/models/reference-turbo-oil-temperature.toml)",
        )
    if stability is None or info.cli == NO_EFFECT:
        return
    option = cli_option(info)
    if option is None or option not in catalog.cli_options:
        have = ", ".join(sorted(catalog.cli_options)) or "none"
        raise r.fail(
            path,
            f"'{p.name}' cannot be varied by the stability analysis: stability-map has no "
            f"{'option for it' if option is None else option} (its options: {have}); "
            "vary it in a study without [stability]",
        )


def _model_has_oil(model: Path | None) -> bool:
    if model is None:
        return False
    if model.suffix == ".json":
        import json

        return "oil" in json.loads(model.read_text(encoding="utf-8"))
    return "oil" in tomllib.loads(model.read_text(encoding="utf-8"))


def _output_quantities(
    transient: TransientSpec | None, stability: StabilitySpec | None, catalog: Catalog
) -> dict[str, Quantity]:
    out: dict[str, Quantity] = {}
    if transient is not None:
        out.update({name: catalog.fmu_outputs[name] for name in transient.outputs})
    if stability is not None:
        out.update(STABILITY_OUTPUTS)
    return out


def _limits(r: _Reader, data: Any, outputs: dict[str, Quantity]) -> tuple[LimitSpec, ...]:
    if not isinstance(data, list):
        raise r.fail("limit", "must be an array of tables: write [[limit]]")
    out = []
    for k, item in enumerate(data):
        path = f"limit[{k + 1}]"
        t = r.table(item, path, _LIMIT_KEYS)
        name = r.string(t, path, "output")
        if name not in outputs:
            raise r.fail(f"{path}.output", f"'{name}' is not an output of this study (outputs: {', '.join(outputs)})")
        low = r.quantity(t, path, "min", outputs[name])
        high = r.quantity(t, path, "max", outputs[name])
        if low is None and high is None:
            raise r.fail(path, "needs min, max or both")
        if low is not None and high is not None and not low < high:
            raise r.fail(f"{path}.max", "must be above min")
        out.append(LimitSpec(name, low, high))
    return tuple(out)


"""The design: one row of parameter values (SI) per sample, fixed by the spec and its seed alone.

Points of the unit hypercube come from scipy.stats.qmc (Latin hypercube), numpy's Generator
(Monte Carlo), SALib's Saltelli/Sobol' scheme or a full grid; each coordinate is then mapped through
the inverse CDF of its (truncated) distribution, so the same uniform point always gives the same
parameter values.
"""

from __future__ import annotations

import itertools

import numpy as np
from scipy import stats
from scipy.stats import qmc

from .parameters import in_range, range_text
from .spec import ParameterSpec, SpecError, StudySpec

# Keeps the inverse CDF of an untruncated normal finite at a point on the cube's boundary.
_EDGE = 1e-12


def unit_points(spec: StudySpec) -> np.ndarray:
    """Points in [0, 1)^d, one row per sample, d = number of varied parameters."""
    d = len(spec.varied)
    if spec.method == "lhs":
        return qmc.LatinHypercube(d=d, seed=np.random.default_rng(spec.seed)).random(spec.samples)
    if spec.method == "monte-carlo":
        return np.random.default_rng(spec.seed).random((spec.samples, d))
    if spec.method == "sobol":
        return sobol_points(spec)
    return grid_points(spec)


def sobol_points(spec: StudySpec) -> np.ndarray:
    """Saltelli's extension of a scrambled Sobol' sequence, N (d + 2) rows, for SALib's analysis."""
    from SALib.sample import sobol as sobol_sample

    problem = salib_problem(spec)
    return sobol_sample.sample(problem, spec.samples, calc_second_order=False, scramble=True, seed=spec.seed)


def salib_problem(spec: StudySpec) -> dict:
    """The SALib problem over the unit cube (parameters are mapped afterwards)."""
    d = len(spec.varied)
    return {"num_vars": d, "names": [p.name for p in spec.varied], "bounds": [[0.0, 1.0]] * d}


def grid_points(spec: StudySpec) -> np.ndarray:
    """Every combination of the levels, first parameter slowest; levels as fractions of low..high."""
    axes = [np.linspace(0.0, 1.0, p.levels) if p.levels > 1 else np.array([0.5]) for p in spec.varied]
    return np.array(list(itertools.product(*axes)), dtype=float).reshape(-1, len(axes))


def inverse_cdf(p: ParameterSpec, u: np.ndarray) -> np.ndarray:
    """Parameter values (SI) at the uniform coordinates ``u`` of its distribution."""
    u = np.clip(u, _EDGE, 1.0 - _EDGE) if p.distribution == "normal" else u
    if p.distribution == "uniform":
        return p.low + u * (p.high - p.low)
    if p.distribution == "triangular":
        width = p.high - p.low
        return stats.triang.ppf(u, (p.mode - p.low) / width, loc=p.low, scale=width)
    if p.distribution == "normal":
        if p.low is None:
            return stats.norm.ppf(u, loc=p.mean, scale=p.std)
        a, b = (p.low - p.mean) / p.std, (p.high - p.mean) / p.std
        return stats.truncnorm.ppf(u, a, b, loc=p.mean, scale=p.std)
    raise ValueError(f"no inverse CDF for distribution {p.distribution!r}")


def design(spec: StudySpec) -> list[dict[str, float]]:
    """Parameter values (SI) of every sample, fixed ones included, in sample order."""
    cube = unit_points(spec)
    columns = {p.name: inverse_cdf(p, cube[:, k]) for k, p in enumerate(spec.varied)}
    samples = []
    for i in range(cube.shape[0]):
        row = {}
        for p in spec.parameters:
            row[p.name] = float(p.value) if p.distribution == "fixed" else float(columns[p.name][i])
        samples.append(row)
    check_design(spec, samples)
    return samples


def check_design(spec: StudySpec, samples: list[dict[str, float]]) -> None:
    """Every sampled value inside its parameter's range (an untruncated normal may leave it)."""
    for i, row in enumerate(samples):
        for k, p in enumerate(spec.parameters):
            v = row[p.name]
            if not np.isfinite(v) or not in_range(p.info, v):
                raise SpecError(
                    spec.source,
                    f"parameter[{k + 1}]",
                    f"sample {i} draws {p.name} = {v:g}, outside its allowed range {range_text(p.info)}: "
                    "truncate the distribution with low and high",
                )

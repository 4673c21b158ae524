"""Designs: stratification, truncation, determinism, sizes."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from conftest import REPO, SMALL_STUDY
from turborotor_studies.sampling import design, inverse_cdf, unit_points
from turborotor_studies.spec import ParameterSpec, SpecError, parse_spec


def _spec(text, catalog):
    return parse_spec(text, catalog, base_dir=REPO, source="t.toml")


def test_latin_hypercube_has_one_point_per_stratum(catalog) -> None:
    spec = _spec(SMALL_STUDY, catalog)
    cube = unit_points(spec)
    assert cube.shape == (16, 3)
    for k in range(3):
        assert sorted(np.floor(cube[:, k] * 16).astype(int)) == list(range(16))


def test_designs_depend_on_the_seed_only(catalog) -> None:
    a = design(_spec(SMALL_STUDY, catalog))
    assert a == design(_spec(SMALL_STUDY, catalog))
    assert a != design(_spec(SMALL_STUDY.replace("seed = 7", "seed = 8"), catalog))


def test_truncated_normal_stays_in_its_band_and_matches_its_cdf() -> None:
    p = ParameterSpec("turbine_bearing.inner_clearance", "normal", mean=1.0, std=0.1, low=0.9, high=1.2)
    u = np.linspace(0.0, 1.0, 2001)
    x = inverse_cdf(p, u)
    assert x.min() >= 0.9 - 1e-12 and x.max() <= 1.2 + 1e-12
    # The truncated CDF at the mapped value is the uniform coordinate.
    inside = (stats.norm.cdf(x, 1.0, 0.1) - stats.norm.cdf(0.9, 1.0, 0.1)) / (
        stats.norm.cdf(1.2, 1.0, 0.1) - stats.norm.cdf(0.9, 1.0, 0.1)
    )
    assert np.allclose(inside[1:-1], u[1:-1], atol=1e-9)


def test_triangular_and_uniform_inverse_cdfs() -> None:
    tri = ParameterSpec("unbalance_scale", "triangular", low=0.5, mode=1.0, high=2.0)
    # F(mode) = (mode - low) / (high - low)
    assert inverse_cdf(tri, np.array([1.0 / 3.0]))[0] == pytest.approx(1.0)
    uni = ParameterSpec("alford_scale", "uniform", low=0.0, high=1.5)
    assert inverse_cdf(uni, np.array([0.0, 0.5, 1.0])) == pytest.approx([0.0, 0.75, 1.5])


def test_monte_carlo_mean_is_near_the_distribution_mean(catalog) -> None:
    text = SMALL_STUDY.replace('method = "lhs"', 'method = "monte-carlo"').replace("samples = 16", "samples = 4000")
    rows = design(_spec(text, catalog))
    x = np.array([r["compressor_bearing.outer_clearance"] for r in rows])
    mid = 2.0 * 25.4e-6
    # Uniform on 1.8..2.2 mil: standard error of the mean 0.4 mil / sqrt(12 * 4000).
    assert abs(x.mean() - mid) < 4 * 0.4 * 25.4e-6 / np.sqrt(12 * 4000)


def test_grid_spans_every_combination(catalog) -> None:
    text = SMALL_STUDY.replace('method = "lhs"\nsamples = 16', 'method = "grid"')
    text = text.replace('distribution = "normal"\nmean = "1.0 mil"\nstd = "0.08 mil"', 'distribution = "uniform"\nlevels = 3')
    text = text.replace('low = "1.8 mil"\nhigh = "2.2 mil"', 'low = "1.8 mil"\nhigh = "2.2 mil"\nlevels = 2')
    text = text.replace('distribution = "triangular"\nlow = 0.5\nmode = 1.0\nhigh = 2.0', 'distribution = "fixed"\nvalue = 1.5')
    rows = design(_spec(text, catalog))
    assert len(rows) == 6
    assert sorted({r["turbine_bearing.inner_clearance"] for r in rows}) == pytest.approx([0.8 * 25.4e-6, 25.4e-6, 1.2 * 25.4e-6])
    assert {r["unbalance_scale"] for r in rows} == {1.5}


def test_sobol_design_has_saltelli_size(catalog) -> None:
    text = SMALL_STUDY.replace('method = "lhs"', 'method = "sobol"')
    assert len(design(_spec(text, catalog))) == 16 * (3 + 2)


def test_untruncated_normal_leaving_the_range_is_rejected(catalog) -> None:
    text = SMALL_STUDY.replace('std = "0.08 mil"\nlow = "0.8 mil"\nhigh = "1.2 mil"', 'std = "0.5 mil"')
    with pytest.raises(SpecError, match="outside its allowed range .* truncate the distribution"):
        design(_spec(text.replace("samples = 16", "samples = 64"), catalog))

"""The report: written, every figure referenced exists, is non-empty and parses as an image; the
statistics against closed forms."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import matplotlib.image
import numpy as np
import pandas as pd
import pytest

from turborotor_studies.cli import main
from turborotor_studies.report import crossing_probability, crossings, write_report


@pytest.fixture
def finished(serial, tmp_path) -> Path:
    """A copy of the serial study's directory."""
    shutil.copytree(serial[2], tmp_path / "out")
    return tmp_path / "out"


def test_report_is_written_with_parseable_figures(finished: Path, capsys) -> None:
    assert main(["report", str(finished)]) == 0
    page = (finished / "report.html").read_text(encoding="utf-8")
    images = re.findall(r"<img src='([^']+)'", page)
    # sensitivity, plus a histogram and a scatter per output (4 transient + 2 stability)
    assert len(images) == 1 + 2 * 6
    for name in images:
        path = finished / name
        assert path.stat().st_size > 1000, name
        pixels = matplotlib.image.imread(path)
        assert pixels.ndim == 3 and pixels.shape[0] > 100 and pixels.shape[1] > 100, name
        assert np.ptp(pixels) > 0, f"{name} is blank"
    for words in ("Probability of crossing each limit", "Sensitivity ranking", "Failed samples", "probe[1].orbit_diameter at 80000 rpm"):
        assert words in page, words
    assert str(finished / "report.html") in capsys.readouterr().out


def test_failed_runs_are_listed(serial, tmp_path) -> None:
    import dataclasses

    from turborotor_studies.engine import RunOptions, Study, run_study

    study = serial[0]
    broken = [dataclasses.replace(t, job=dataclasses.replace(t.job, model="no-such-model.toml")) if t.sample == 5 else t for t in study.tasks]
    out = tmp_path / "out"
    run_study(Study(study.spec, study.text, study.samples, broken), out, RunOptions(workers=0, progress=False))
    page = write_report(out).read_text(encoding="utf-8")
    assert "Failed samples (3 runs)" in page
    assert page.count("no-such-model.toml") >= 3


def test_exact_interval_of_the_crossing_probability() -> None:
    # Clopper-Pearson: no crossing in n gives the upper bound 1 - (alpha/2)^(1/n).
    p, lo, hi = crossing_probability(0, 10)
    assert (p, lo) == (0.0, 0.0)
    assert hi == pytest.approx(1 - 0.025 ** (1 / 10), rel=1e-9)
    p, lo, hi = crossing_probability(10, 10)
    assert lo == pytest.approx(0.025 ** (1 / 10), rel=1e-9) and hi == 1.0
    p, lo, hi = crossing_probability(5, 20)
    assert lo < 0.25 < hi and p == 0.25


def test_crossings_of_min_and_max_limits() -> None:
    v = pd.Series([1.0, 2.0, 3.0, 4.0])
    assert list(crossings(v, 1.5, 3.5, "x")) == [True, False, False, True]
    onset = pd.Series([1000.0, np.nan, 3000.0])
    # An empty onset speed is stable over the sweep: it never falls below a minimum onset.
    assert list(crossings(onset, 2000.0, None, "stability.onset_speed")) == [True, False, False]
    with pytest.raises(ValueError, match="empty values"):
        crossings(onset, 2000.0, None, "probe[1].orbit_diameter")


def test_report_without_results_is_an_error(tmp_path) -> None:
    assert main(["report", str(tmp_path)]) == 2

"""Execution: Dask equals serial exactly, a killed worker loses nothing, interrupted studies resume,
failed samples are kept with their error."""

from __future__ import annotations

import dataclasses
import io
import os
import signal
from pathlib import Path

import pytest

from conftest import SMALL_STUDY, write
from turborotor_studies.engine import RunOptions, Study, run_study
from turborotor_studies.store import read_results
from turborotor_studies.tasks import run_task

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def _rows(out: Path) -> list[dict]:
    return read_results(out).to_pylist()


def _quiet(**kw) -> RunOptions:
    return RunOptions(progress=False, **kw)


def test_serial_rows_are_complete_and_ok(serial) -> None:
    study, rows, _ = serial
    assert [(r["sample"], r["analysis"], r["speed_rpm"]) for r in rows] == sorted(
        ((t.sample, t.analysis, t.speed_rpm) for t in study.tasks), key=lambda k: (k[0], k[1], k[2] or 0.0)
    )
    assert all(r["status"] == "ok" and r["error"] is None for r in rows), [r["error"] for r in rows if r["error"]]
    transient = [r for r in rows if r["analysis"] == "transient"]
    assert all(r["probe[1].orbit_diameter"] > 0 and r["total_friction_power"] > 0 for r in transient)
    assert all(r["stability.min_log_dec"] is None for r in transient)
    # The design reaches the results unchanged.
    assert all(r["unbalance_scale"] == study.samples[r["sample"]]["unbalance_scale"] for r in rows)
    # Parameters act: friction and orbit differ between samples at one speed.
    at = [r["probe[1].orbit_diameter"] for r in transient if r["speed_rpm"] == pytest.approx(80000)]
    assert len(set(at)) == 16


def test_two_workers_give_exactly_the_serial_rows(serial, tmp_path) -> None:
    study, rows, _ = serial
    out = tmp_path / "out"
    run_study(study, out, _quiet(workers=2))
    assert _rows(out) == rows
    assert len(list((out / "results.parquet").glob("part-*.parquet"))) == 1


def test_a_killed_worker_loses_no_sample(serial, tmp_path) -> None:
    from distributed import LocalCluster

    study, rows, _ = serial
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        # The workers' pids from their nannies: no second client in this process.
        pids = sorted(nanny.process.pid for nanny in cluster.workers.values())
        victim = pids[0]
        seen = []

        def kill_after_three(row: dict) -> None:
            seen.append(row)
            if len(seen) == 3:
                os.kill(victim, signal.SIGKILL)

        run_study(study, tmp_path / "out", _quiet(scheduler=cluster.scheduler_address, on_result=kill_after_three))
        assert victim not in [nanny.process.pid for nanny in cluster.workers.values()]
    assert _rows(tmp_path / "out") == rows


def test_an_interrupted_study_resumes_with_the_missing_runs(serial, tmp_path) -> None:
    study, rows, _ = serial
    out = tmp_path / "out"

    def stop_after_ten(row: dict) -> None:
        if stop_after_ten.count == 10:
            raise KeyboardInterrupt
        stop_after_ten.count += 1

    stop_after_ten.count = 1
    with pytest.raises(KeyboardInterrupt):
        run_study(study, out, _quiet(workers=0, on_result=stop_after_ten, flush_interval=1e9))
    assert len(_rows(out)) == 10
    stream = io.StringIO()
    written = run_study(study, out, RunOptions(workers=0, stream=stream))
    assert written == len(rows) - 10
    assert "resuming, 10 of 48 runs already done" in stream.getvalue()
    assert "samples 16/16, runs 48/48 (0 failed)" in stream.getvalue()
    assert _rows(out) == rows
    assert run_study(study, out, _quiet(workers=0)) == 0


def test_another_study_in_the_same_directory_is_refused(serial, tmp_path, tools) -> None:
    study, _, _ = serial
    out = tmp_path / "out"
    run_study(Study(study.spec, study.text, study.samples, study.tasks[:2]), out, _quiet(workers=0))
    other = Study.load(write(tmp_path, SMALL_STUDY.replace("seed = 7", "seed = 9"), "other.toml"), tools)
    with pytest.raises(ValueError, match="holds results of another study"):
        run_study(other, out, _quiet(workers=0))


def test_a_failing_run_is_kept_with_its_error(serial, tmp_path) -> None:
    study, rows, _ = serial
    broken = [
        dataclasses.replace(t, job=dataclasses.replace(t.job, model="no-such-model.toml")) if t.sample == 3 else t
        for t in study.tasks
    ]
    out = tmp_path / "out"
    run_study(Study(study.spec, study.text, study.samples, broken), out, _quiet(workers=0))
    got = _rows(out)
    assert len(got) == len(rows)
    failed = [r for r in got if r["status"] == "failed"]
    assert {r["sample"] for r in failed} == {3} and len(failed) == 3
    assert all("no-such-model.toml" in r["error"] for r in failed), [r["error"] for r in failed]
    assert all(r["probe[1].orbit_diameter"] is None for r in failed if r["analysis"] == "transient")
    # The instance replaced after the failure gives the same rows as before for the next samples.
    assert [r for r in got if r["sample"] != 3] == [r for r in rows if r["sample"] != 3]


def test_a_task_is_a_small_picklable_record(serial) -> None:
    import pickle

    study, rows, _ = serial
    task = study.tasks[0]
    assert len(pickle.dumps(task)) < 2000
    row = run_task(pickle.loads(pickle.dumps(task)))
    stored = next(r for r in rows if (r["sample"], r["analysis"], r["speed_rpm"]) == (0, "transient", task.speed_rpm))
    assert row == {k: stored[k] for k in row}


def test_a_run_over_its_wall_budget_is_stopped_and_kept_as_failed(serial) -> None:
    study, rows, _ = serial
    task = study.tasks[0]
    row = run_task(dataclasses.replace(task, job=dataclasses.replace(task.job, max_wall=-1.0)))
    assert row["status"] == "failed"
    assert "exceeded max_wall = -1 s of wall time" in row["error"], row["error"]
    # The next run starts from a new instance and gives the stored row.
    again = run_task(task)
    stored = next(r for r in rows if (r["sample"], r["analysis"], r["speed_rpm"]) == (0, "transient", task.speed_rpm))
    assert again == {k: stored[k] for k in again}

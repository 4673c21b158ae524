"""Study throughput: runs per minute on 1 and 2 Dask workers in one process, and the overhead per run
against the bare FMU run of the same sample (the same fmpy step loop, called directly, on a warm
instance).

    .venv/bin/python examples/studies/bench_study.py [--samples 12] [--duration 0.05s]

Keep the sample count small on a shared machine: the figures are ratios measured in one run.
"""

from __future__ import annotations

import argparse
import tempfile
import textwrap
import time
from pathlib import Path

from distributed import Client, LocalCluster

from turborotor_studies.engine import RunOptions, Study, Tools, run_study
from turborotor_studies.fmu_runner import run_transient

SPEC = """
[study]
name = "bench"
method = "lhs"
samples = {samples}
seed = 3

[transient]
speeds = ["100000 rpm"]
duration = "{duration}"
outputs = ["probe[1].orbit_diameter", "whirl.frequency_ratio", "total_friction_power"]

[[parameter]]
name = "turbine_bearing.inner_clearance"
distribution = "uniform"
low = "0.9 mil"
high = "1.1 mil"

[[parameter]]
name = "unbalance_scale"
distribution = "uniform"
low = 0.5
high = 2.0
"""


def bare_seconds(study: Study) -> float:
    """Wall time of every run called directly in this process (one warm-up run first)."""
    run_transient(study.tasks[0].job)
    start = time.perf_counter()
    for task in study.tasks:
        run_transient(task.job)
    return time.perf_counter() - start


def study_seconds(study: Study, workers: int, base: Path) -> float:
    """Wall time of the study on a LocalCluster that is already up (its start-up excluded)."""
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            client.wait_for_workers(workers)
            start = time.perf_counter()
            run_study(study, base / f"out-{workers}", RunOptions(scheduler=cluster.scheduler_address, progress=False))
            return time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=12)
    ap.add_argument("--duration", default="0.05 s")
    args = ap.parse_args()
    tools = Tools.locate()
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp)
        spec = base / "bench.toml"
        spec.write_text(textwrap.dedent(SPEC.format(samples=args.samples, duration=args.duration)))
        study = Study.load(spec, tools)
        n = len(study.tasks)
        bare = bare_seconds(study)
        one = study_seconds(study, 1, base)
        two = study_seconds(study, 2, base)
    print(f"{n} runs of {args.duration} at 100000 rpm")
    print(f"bare FMU loop, this process: {bare / n * 1e3:8.1f} ms per run")
    print(f"1 worker:  {60 * n / one:8.1f} runs/min, {one / n * 1e3:8.1f} ms per run, overhead {100 * (one - bare) / bare:+.1f} %")
    print(f"2 workers: {60 * n / two:8.1f} runs/min, {two / n * 1e3:8.1f} ms per run, speed-up {one / two:.2f}x")


if __name__ == "__main__":
    main()

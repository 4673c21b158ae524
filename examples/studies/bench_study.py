"""Study throughput: runs per minute on 1 and 2 Dask workers, and the overhead per run against the
bare FMU run of the same sample.

    .venv/bin/python examples/studies/bench_study.py [--samples 40] [--duration "0.5 s"]

The bare run of a sample is the worker's own compute time for its task (Dask's task stream: the
fmpy step loop of that sample on the worker's warm FMU instance), measured in the same run as the
study's wall time, so machine load moves both alike. Each cluster is started and warmed up (one
run per worker: imports, FMU extraction, instantiation) before the clock starts; that one-time cost
is printed apart. The defaults keep each run (about 0.1 s of wall time) well above Dask's
per-task cost and the whole benchmark near 20 s; much shorter runs measure the scheduler.
"""

from __future__ import annotations

import argparse
import tempfile
import textwrap
import time
from pathlib import Path

from distributed import Client, LocalCluster, get_task_stream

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


def warm_up(job) -> float:
    """One run on a worker: imports, FMU extraction, instantiation (once per worker process)."""
    start = time.perf_counter()
    run_transient(job)
    return time.perf_counter() - start


def measure(study: Study, workers: int, out: Path) -> dict[str, float]:
    """Study wall time, the summed compute time of its tasks, and the warm-up of one worker."""
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            client.wait_for_workers(workers)
            warm = client.run(warm_up, study.tasks[0].job)
            with get_task_stream(client) as stream:
                start = time.perf_counter()
                run_study(study, out, RunOptions(scheduler=cluster.scheduler_address, progress=False))
                wall = time.perf_counter() - start
    compute = sum(
        s["stop"] - s["start"] for t in stream.data for s in t["startstops"] if s["action"] == "compute"
    )
    return {"wall": wall, "compute": compute, "warm": max(warm.values())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--duration", default="0.5 s")
    args = ap.parse_args()
    tools = Tools.locate()
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp)
        spec = base / "bench.toml"
        spec.write_text(textwrap.dedent(SPEC.format(samples=args.samples, duration=args.duration)))
        study = Study.load(spec, tools)
        n = len(study.tasks)
        one = measure(study, 1, base / "one")
        two = measure(study, 2, base / "two")
    print(f"{n} runs of {args.duration} at 100000 rpm (one sample = one run)")
    print(f"worker warm-up, once per worker process: {one['warm']:.2f} s")
    for label, m, workers in (("1 worker ", one, 1), ("2 workers", two, 2)):
        bare = m["compute"] / n
        overhead = (m["wall"] * workers - m["compute"]) / m["compute"]
        print(
            f"{label}: {60 * n / m['wall']:7.1f} runs/min, bare FMU run {1e3 * bare:7.1f} ms, "
            f"overhead per run {100 * overhead:+5.1f} %"
        )
    print(f"speed-up 2 workers / 1 worker: {one['wall'] / two['wall']:.2f}x")


if __name__ == "__main__":
    main()

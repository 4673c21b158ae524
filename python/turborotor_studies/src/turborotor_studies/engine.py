"""Running a study: the design, the tasks not yet done, a Dask client (or this process), the results.

``run_study`` submits every missing task to Dask (a ``LocalCluster`` of single-threaded worker
processes by default, or the scheduler at ``--scheduler``), writes each row as it arrives and shows
progress. Tasks are pure functions of their record, so rows do not depend on which worker ran them
or in which order; a worker that dies takes no row with it (the scheduler runs its tasks again,
and a task that kills workers repeatedly is recorded as failed).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Generator

from .fmu_runner import fmu_outputs
from .progress import Progress
from .sampling import design
from .spec import Catalog, StudySpec, load_spec
from .stability_runner import available_options
from .store import ResultWriter, done_keys, schema, write_study
from .tasks import Task, make_tasks, output_names, run_task


@dataclass
class Tools:
    """Where the FMU and the CLI binary are."""

    fmu: Path
    binary: str | None  # None: not built; a study with [stability] then cannot run

    @staticmethod
    def locate(fmu: str | None = None, binary: str | None = None) -> "Tools":
        return Tools(_find_fmu(fmu), _find_binary(binary))

    def catalog(self) -> Catalog:
        options = available_options(self.binary) if self.binary else frozenset()
        return Catalog(fmu_outputs(self.fmu), options)


def _search_up(relative: str) -> Path | None:
    for base in (Path.cwd(), *Path.cwd().parents):
        if (base / relative).exists():
            return base / relative
    return None


def _find_fmu(given: str | None) -> Path:
    text = given or os.environ.get("TURBOROTOR_FMU")
    path = Path(text) if text else _search_up("target/fmu/TurboRotor.fmu")
    if path is None or not path.is_file():
        raise FileNotFoundError(
            f"TurboRotor.fmu not found ({text or 'target/fmu/TurboRotor.fmu from here up'}): build it with "
            "`cargo run --release --bin package-fmu`, or give --fmu / TURBOROTOR_FMU"
        )
    return path.resolve()


def _find_binary(given: str | None) -> str | None:
    text = given or os.environ.get("TURBOROTOR_BIN")
    if text:
        if not Path(text).is_file() and shutil.which(text) is None:
            raise FileNotFoundError(f"turborotor binary '{text}' not found")
        return str(Path(text).resolve()) if Path(text).is_file() else text
    found = _search_up("target/release/turborotor")
    return str(found.resolve()) if found is not None else shutil.which("turborotor")


@dataclass
class Study:
    """A validated study with its design and tasks."""

    spec: StudySpec
    text: str
    samples: list[dict[str, float]]
    tasks: list[Task]

    @staticmethod
    def load(path: str | Path, tools: Tools) -> "Study":
        spec = load_spec(path, tools.catalog())
        if spec.stability is not None and tools.binary is None:
            raise FileNotFoundError(
                "[stability] needs the turborotor binary: build it with `cargo build --release --bin turborotor`, "
                "or give --turborotor / TURBOROTOR_BIN"
            )
        samples = design(spec)
        tasks = make_tasks(spec, samples, str(tools.fmu), tools.binary or "")
        return Study(spec, Path(path).read_text(encoding="utf-8"), samples, tasks)

    def record(self) -> dict[str, Any]:
        """What DIR/study.json keeps: enough for the report, and the hash that guards resumption."""
        s = self.spec
        extra = f"{s.model.read_bytes().hex() if s.model else ''}"
        return {
            "name": s.name,
            "method": s.method,
            "seed": s.seed,
            "spec_text": self.text,
            "spec_sha256": hashlib.sha256((self.text + extra).encode("utf-8")).hexdigest(),
            "samples": len(self.samples),
            "tasks": len(self.tasks),
            "parameters": [
                {"name": p.name, "distribution": p.distribution, "quantity": p.info.quantity.name}
                for p in s.parameters
            ],
            "varied": [p.name for p in s.varied],
            "speeds_rpm": sorted({t.speed_rpm for t in self.tasks if t.speed_rpm is not None}),
            "outputs": {name: q.name for name, q in s.output_quantities.items()},
            "limits": [{"output": l.output, "min": l.min, "max": l.max} for l in s.limits],
        }

    def columns(self) -> tuple[list[str], list[str]]:
        return [p.name for p in self.spec.parameters], output_names(self.spec)


@dataclass
class RunOptions:
    workers: int | None = None  # None: one per core; 0: in this process, no Dask
    scheduler: str | None = None
    flush_interval: float = 1.0
    on_result: Callable[[dict[str, Any]], None] | None = None
    progress: bool = True
    stream: Any = field(default_factory=lambda: sys.stderr)


def run_study(study: Study, out: Path, options: RunOptions) -> int:
    """Run the tasks that DIR does not hold yet; returns how many rows this call wrote."""
    write_study(out, study.record())
    done = done_keys(out)
    todo = [t for t in study.tasks if t.key not in done]
    writer = ResultWriter(out, schema(*study.columns()), options.flush_interval)
    pending = Counter({i: 0 for i in range(len(study.samples))})
    pending.update(t.sample for t in todo)
    progress = Progress(study.spec.name, len(study.samples), len(study.tasks), pending, options.stream, options.progress)
    written = 0
    rows = _execute(todo, options)
    try:
        for row in rows:
            writer.add(row)
            written += 1
            progress.update(row["sample"], row["status"] == "ok")
            if options.on_result is not None:
                options.on_result(row)
    finally:
        rows.close()  # shuts a cluster of our own down at once, also when interrupted
        writer.flush()
        progress.close()
    writer.compact()
    return written


def _execute(tasks: list[Task], options: RunOptions) -> Generator[dict[str, Any], None, None]:
    if options.workers == 0 and options.scheduler is None:
        return (run_task(t) for t in tasks)
    if not tasks:
        return (row for row in ())
    return _execute_dask(tasks, options)


def _execute_dask(tasks: list[Task], options: RunOptions) -> Generator[dict[str, Any], None, None]:
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if options.scheduler is not None:
        client = Client(options.scheduler)
    else:
        n = options.workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_task, tasks, pure=False)
        by_future = dict(zip(futures, tasks))
        for future in as_completed(futures):
            yield _result(future, by_future[future])
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _result(future: Any, task: Task) -> dict[str, Any]:
    """The task's row, or a failed row when its runs killed worker after worker. Other cluster
    errors stop the study (the rows so far are kept; run again to resume)."""
    from distributed import KilledWorker

    try:
        return future.result()
    except KilledWorker as e:
        row: dict[str, Any] = {"sample": task.sample, "analysis": task.analysis, "speed_rpm": task.speed_rpm}
        row.update(dict(task.values))
        row.update(status="failed", error=f"{type(e).__name__}: {e}")
        return row


def run_file(spec: str | Path, out: str | Path, tools: Tools, options: RunOptions) -> int:
    """Load, validate and run a study file."""
    return run_study(Study.load(spec, tools), Path(out), options)


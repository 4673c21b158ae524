"""Tasks and their results: small picklable records, one task per sample and analysis (and speed).

A task carries everything a worker needs (sample id, parameter values, the analysis settings) and
returns one row: the sample, its parameters, the speed, the outputs, ``status`` ("ok" or "failed")
and ``error``. A failing solver gives a failed row with the message, never an exception, so no
sample is lost.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .fmu_runner import TransientJob, run_transient
from .parameters import PARAMETERS
from .spec import STABILITY_OUTPUTS, StudySpec
from .stability_runner import StabilityJob, run_stability

TRANSIENT = "transient"
STABILITY = "stability"
RAD_S_PER_RPM = math.pi / 30.0


@dataclass(frozen=True)
class Task:
    sample: int
    analysis: str
    values: tuple[tuple[str, float], ...]  # study parameter name -> SI value
    job: TransientJob | StabilityJob

    @property
    def speed_rpm(self) -> float | None:
        return self.job.speed / RAD_S_PER_RPM if isinstance(self.job, TransientJob) else None

    @property
    def key(self) -> tuple[int, str, float | None]:
        return row_key(self.sample, self.analysis, self.speed_rpm)


def row_key(sample: int, analysis: str, speed_rpm: float | None) -> tuple[int, str, float | None]:
    """The identity of a row: sample, analysis and speed (None for the stability map)."""
    if speed_rpm is not None and math.isnan(speed_rpm):
        speed_rpm = None
    return (int(sample), str(analysis), None if speed_rpm is None else float(speed_rpm))


def output_names(spec: StudySpec) -> list[str]:
    """Output columns of the results, transient ones first."""
    names = list(spec.transient.outputs) if spec.transient else []
    return names + (list(STABILITY_OUTPUTS) if spec.stability else [])


def make_tasks(spec: StudySpec, samples: list[dict[str, float]], fmu: str, binary: str) -> list[Task]:
    """Every task of the study, in sample order (each sample's speeds, then its stability map)."""
    model = None if spec.model is None else str(spec.model)
    tasks = []
    for i, values in enumerate(samples):
        pairs = tuple(sorted(values.items()))
        fmu_params = tuple((PARAMETERS[n].fmu_variable, v) for n, v in pairs)
        if spec.transient:
            t = spec.transient
            for speed in t.speeds:
                job = TransientJob(fmu, model, speed, t.duration, t.step, fmu_params, t.outputs, t.max_wall)
                tasks.append(Task(i, TRANSIENT, pairs, job))
        if spec.stability:
            s = spec.stability
            job = StabilityJob(binary, model, s.start, s.stop, s.count, s.modes, pairs)
            tasks.append(Task(i, STABILITY, pairs, job))
    return tasks


def run_task(task: Task) -> dict[str, Any]:
    """Run one task; a failure becomes a failed row carrying the error message."""
    row: dict[str, Any] = {"sample": task.sample, "analysis": task.analysis, "speed_rpm": task.speed_rpm}
    row.update(dict(task.values))
    try:
        if isinstance(task.job, TransientJob):
            row.update(run_transient(task.job))
        else:
            row.update(run_stability(task.job))
        row.update(status="ok", error=None)
    except Exception as e:  # the row keeps the message; the study goes on
        row.update(status="failed", error=f"{type(e).__name__}: {e}" if not isinstance(e, RuntimeError) else str(e))
    return row

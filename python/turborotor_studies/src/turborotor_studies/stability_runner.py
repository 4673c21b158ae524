"""The stability analysis of one sample: ``turborotor stability-map --json`` with overrides."""

from __future__ import annotations

import json
import math
import re
import subprocess
from dataclasses import dataclass
from functools import lru_cache

from .parameters import cli_arguments


@dataclass(frozen=True)
class StabilityJob:
    binary: str
    model: str | None
    start: float  # rad/s
    stop: float
    count: int
    modes: int
    parameters: tuple[tuple[str, float], ...]  # study parameter name -> SI value


def command(job: StabilityJob) -> list[str]:
    """The command line of one stability map."""
    args = [
        job.binary,
        "stability-map",
        "--json",
        "--speeds",
        f"{job.start!r}rad/s:{job.stop!r}rad/s:{job.count}",
        "--modes",
        str(job.modes),
    ]
    if job.model is not None:
        args += ["--model", job.model]
    return args + cli_arguments(dict(job.parameters))


def run_stability(job: StabilityJob) -> dict[str, float | None]:
    """Onset speed (rad/s; None when stable over the whole sweep) and the least log dec."""
    done = subprocess.run(command(job), capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        message = done.stderr.strip().removeprefix("error: ") or f"exit code {done.returncode}"
        raise RuntimeError(f"stability-map: {message}")
    report = json.loads(done.stdout)
    logdecs = [p["min_log_dec"] for p in report["points"]]
    if not logdecs or any(v is None or not math.isfinite(v) for v in logdecs):
        raise RuntimeError("stability-map: a point has no finite log decrement")
    return {"stability.onset_speed": report["onset_speed_rad_s"], "stability.min_log_dec": min(logdecs)}


@lru_cache(maxsize=8)
def available_options(binary: str) -> frozenset[str]:
    """The long options ``stability-map --help`` lists."""
    done = subprocess.run([binary, "stability-map", "--help"], capture_output=True, text=True, timeout=60)
    if done.returncode != 0:
        raise RuntimeError(f"'{binary} stability-map --help' failed: {done.stderr.strip()}")
    return frozenset(re.findall(r"(--[a-z][a-z0-9-]+)", done.stdout + done.stderr))

"""The transient analysis of one sample at one speed, through TurboRotor.fmu with fmpy.

Each worker thread keeps one FMU instance and reuses it with fmi2Reset between tasks (extracting and
instantiating costs more than a short run). The running outputs' window (``outputs.pp_window``) is
set to the second half of the run, so orbit diameters, peak-to-peak values and the whirl line are
those of the settled window; the other outputs are averaged over the communication points in that
half.
"""

from __future__ import annotations

import atexit
import ctypes
import math
import shutil
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from .units import Quantity, quantity_of_unit

# Outputs computed by the FMU over its trailing window: their last value is the window's.
_WINDOW_OUTPUTS = (".pp_x", ".pp_y", ".orbit_diameter", "whirl.")
_ERROR = 3
_MAX_LOG = 20


def is_window_output(name: str) -> bool:
    return any(key in name for key in _WINDOW_OUTPUTS)


def fmu_outputs(fmu: Path) -> dict[str, Quantity]:
    """Every output of the FMU with the quantity of its unit."""
    md = read_model_description(str(fmu))
    return {
        v.name: quantity_of_unit(v.unit or "")
        for v in md.modelVariables
        if v.causality == "output" and v.type == "Real"
    }


def fmu_variables(fmu: Path) -> dict[str, tuple[str, str]]:
    """Name -> (causality, unit) of every Real variable of the FMU."""
    md = read_model_description(str(fmu))
    return {v.name: (v.causality, v.unit or "") for v in md.modelVariables if v.type == "Real"}


@dataclass(frozen=True)
class TransientJob:
    """One transient: speed in rad/s, parameters by FMU variable name (SI)."""

    fmu: str
    model: str | None
    speed: float
    duration: float
    step: float
    parameters: tuple[tuple[str, float], ...]
    outputs: tuple[str, ...]
    max_wall: float = 600.0  # s: a run still going after this wall time is stopped as failed


class _Instance:
    """An extracted, instantiated FMU with its value references and a log of its messages."""

    def __init__(self, fmu: str) -> None:
        md = read_model_description(fmu)
        self.unzipdir = extract(fmu)
        atexit.register(shutil.rmtree, self.unzipdir, True)
        self.real = {v.name: v.valueReference for v in md.modelVariables if v.type == "Real"}
        self.string = {v.name: v.valueReference for v in md.modelVariables if v.type == "String"}
        self.log: list[str] = []
        self.callbacks = self._callbacks()
        self.slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="study",
        )
        self.slave.instantiate(callbacks=self.callbacks)
        self.fresh = True

    def _callbacks(self) -> fmi2CallbackFunctions:
        @fmi2CallbackLoggerTYPE
        def logger(env, instance, status, category, message):  # type: ignore[no-untyped-def]
            if status >= _ERROR and len(self.log) < _MAX_LOG:
                self.log.append(message.decode("utf-8", "replace") if message else "")

        self._logger = logger  # kept alive as long as the instance
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = logger
        addLoggerProxy(ctypes.byref(callbacks))
        return callbacks

    def close(self) -> None:
        try:
            self.slave.freeInstance()
        finally:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


_LOCAL = threading.local()


def _instance(fmu: str) -> _Instance:
    cache: dict[str, _Instance] = getattr(_LOCAL, "instances", None) or {}
    _LOCAL.instances = cache
    if fmu not in cache:
        cache[fmu] = _Instance(fmu)
    return cache[fmu]


def _discard(fmu: str) -> None:
    inst = _LOCAL.instances.pop(fmu, None)
    if inst is not None:
        try:
            inst.close()
        except Exception:  # an instance in error may refuse to be freed; the process ends it
            pass


def pp_window(duration: float) -> float:
    """The running-output window: the second half of the run, within the FMU's range."""
    return min(max(0.5 * duration, 0.001), 1.0)


def run_transient(job: TransientJob) -> dict[str, float]:
    """Settled-window outputs of one run; raises RuntimeError with the FMU's message on failure."""
    inst = _instance(job.fmu)
    inst.log.clear()
    try:
        return _simulate(inst, job)
    except Exception as e:
        # After an error the instance's state is unknown: start the next task from a new one.
        _discard(job.fmu)
        detail = "; ".join(m for m in inst.log if m) or str(e)
        raise RuntimeError(detail) from None


def _simulate(inst: _Instance, job: TransientJob) -> dict[str, float]:
    s = inst.slave
    if not inst.fresh:
        s.reset()
    inst.fresh = False
    s.setupExperiment(startTime=0.0, stopTime=job.duration)
    if job.model is not None:
        s.setString([inst.string["model_file"]], [job.model])
    names = ["shaft.speed", "outputs.pp_window", *(n for n, _ in job.parameters)]
    values = [job.speed, pp_window(job.duration), *(v for _, v in job.parameters)]
    s.setReal([inst.real[n] for n in names], values)
    s.enterInitializationMode()
    s.exitInitializationMode()
    vrs = [inst.real[n] for n in job.outputs]
    n_steps = round(job.duration / job.step)
    sums = [0.0] * len(vrs)
    counted = 0
    last: list[float] = []
    deadline = time.monotonic() + job.max_wall
    for k in range(n_steps):
        if time.monotonic() > deadline:
            raise RuntimeError(
                f"stopped at t = {k * job.step:.6g} s of {job.duration:g} s: the run exceeded "
                f"max_wall = {job.max_wall:g} s of wall time (contact or violent whirl makes the "
                "integrator's steps small)"
            )
        s.doStep(currentCommunicationPoint=k * job.step, communicationStepSize=job.step)
        if 2 * (k + 1) > n_steps:
            last = s.getReal(vrs)
            sums = [a + b for a, b in zip(sums, last)]
            counted += 1
    s.terminate()
    out = {}
    for name, total, final in zip(job.outputs, sums, last):
        value = final if is_window_output(name) else total / counted
        if not math.isfinite(value):
            raise RuntimeError(f"{name} is not finite ({value}) at the end of the run")
        out[name] = value
    return out

"""Shared helpers for the fmpy-based FMU tests.

The FMU under test is target/fmu/TurboRotor.fmu (or $TURBOROTOR_FMU); build it with
`cargo run --release --features packager --bin package-fmu`. Low-level tests drive fmpy's FMU2Slave with our own
callbacks: the logger goes through fmpy's native proxy (it formats the printf-style message) into
a Python list, so every test can assert that an error was logged.
"""

import ctypes
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CoSimulation,
)
from fmpy.logging import addLoggerProxy

REPO = pathlib.Path(__file__).resolve().parent.parent
FMU = pathlib.Path(os.environ.get("TURBOROTOR_FMU", REPO / "target" / "fmu" / "TurboRotor.fmu"))

STATUS_ERROR = 3
# Pass as resource_uri to call fmi2Instantiate with a NULL fmuResourceLocation.
NULL = object()

# One process-wide sink: fmpy's logger proxy keeps a single Python logger.
LOG = []


@fmi2CallbackLoggerTYPE
def _logger(environment, instance_name, status, category, message):
    LOG.append(
        {
            "env": environment,
            "instance": instance_name.decode("utf-8", "replace") if instance_name else None,
            "status": status,
            "category": category.decode("utf-8", "replace") if category else None,
            "message": message.decode("utf-8", "replace") if message else "",
        }
    )


def make_callbacks(environment=None):
    """Callbacks without memory functions (canNotUseMemoryManagementFunctions="true")."""
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _logger
    callbacks.componentEnvironment = environment
    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks


def errors_logged(function_name=None):
    """Messages logged with status fmi2Error (optionally naming a function)."""
    return [
        m
        for m in LOG
        if m["status"] == STATUS_ERROR and (function_name is None or function_name in m["message"])
    ]


@pytest.fixture(autouse=True)
def clear_log():
    LOG.clear()
    yield


def packaged(path: pathlib.Path) -> pathlib.Path:
    """`path` if the packager has written it; otherwise the test fails saying how to make it."""
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo run --release --features packager --bin package-fmu` first")
    return path


def value_references(model_description) -> dict:
    """Variable name -> value reference."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def fmu_path():
    return packaged(FMU)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(str(fmu_path), unzipdir=str(tmp_path_factory.mktemp("fmu") / "TurboRotor"))


@pytest.fixture(scope="session")
def vrs(model_description):
    return value_references(model_description)


@pytest.fixture(scope="session")
def output_vrs(model_description):
    return [v.valueReference for v in model_description.modelVariables if v.causality == "output"]


class Slave:
    """A loaded and instantiated FMU2Slave with our callbacks."""

    def __init__(self, unzipdir, model_description, name="test", logging_on=True, guid=None,
                 resource_uri=None, environment=None, fmu_type=fmi2CoSimulation):
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.callbacks = make_callbacks(environment)
        uri = resource_uri if resource_uri is not None else pathlib.Path(unzipdir, "resources").as_uri()
        if uri is NULL:
            uri = None
        self.name = name.encode("utf-8") if isinstance(name, str) else name
        self.component = self.fmu.fmi2Instantiate(
            self.name,
            fmu_type,
            (guid or model_description.guid).encode("utf-8"),
            uri.encode("utf-8") if isinstance(uri, str) else uri,  # None = NULL
            ctypes.byref(self.callbacks),
            0,
            1 if logging_on else 0,
        )
        self.fmu.component = self.component

    @property
    def ok(self):
        return self.component is not None

    def raw(self, function, *args):
        """Call an FMI function directly and return its status (no exception)."""
        return self.fmu._functions[function](*args)

    def init(self, start=0.0, stop=None, tolerance=None, reals=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.fmu.enterInitializationMode()
        if reals:
            self.fmu.setReal(list(reals.keys()), list(reals.values()))
        self.fmu.exitInitializationMode()

    def run(self, output_vrs, t0, h, n):
        """n steps of size h from t0 (points t0 + k h); returns the outputs after each step."""
        rows = []
        for k in range(n):
            self.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
            rows.append(self.fmu.getReal(output_vrs))
        return np.array(rows)

    def free(self):
        if self.component is not None:
            self.fmu.fmi2FreeInstance(self.component)
            self.component = None
        self.fmu.freeLibrary()


@pytest.fixture
def slave_factory(unzipdir, model_description):
    made = []

    def make(**kwargs):
        kwargs.setdefault("unzipdir", unzipdir)
        s = Slave(model_description=model_description, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


def run_python(code, *args, timeout=120):
    """Run Python code in a fresh interpreter (crash-prone cases, fresh-process state restore)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pathlib.Path(__file__).resolve().parent) + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )


def copy_tree(src, dst):
    shutil.copytree(src, dst)
    return str(dst)

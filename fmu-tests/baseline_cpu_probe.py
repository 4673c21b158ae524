"""Load an extracted TurboRotor FMU with ctypes alone, step it and print its outputs.

Run by test_portability.py under `qemu-x86_64 -cpu qemu64`, an emulated x86_64 with the baseline
instruction set only (no SSE4, AVX, FMA): the standard library only, since numpy's wheels need more
than the baseline. Usage:

    python baseline_cpu_probe.py UNZIPDIR STEPS STEP_SIZE    prints one line of outputs per step
    python baseline_cpu_probe.py --avx-instruction          executes one AVX instruction (vzeroupper)
"""

from __future__ import annotations

import ctypes
import math
import mmap
import pathlib
import sys
import xml.etree.ElementTree as ET

FMI2_COSIMULATION = 1
FMI2_OK = 0
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
MESSAGES: list[str] = []


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


@LOGGER
def _logger(environment, instance, status, category, message):  # noqa: ANN001 - C callback
    # The message's printf arguments are not read: the FMU passes fully formatted messages.
    MESSAGES.append(f"status {status}: {message.decode('utf-8', 'replace') if message else ''}")


def _check(status: int, call: str) -> None:
    if status != FMI2_OK:
        sys.exit(f"{call} returned status {status}: {MESSAGES}")


def _model(unzipdir: pathlib.Path) -> tuple[str, str, list[tuple[str, int]]]:
    root = ET.parse(unzipdir / "modelDescription.xml").getroot()
    identifier = root.find("CoSimulation").get("modelIdentifier")
    outputs = [
        (v.get("name"), int(v.get("valueReference")))
        for v in root.iter("ScalarVariable")
        if v.get("causality") == "output" and v.find("Real") is not None
    ]
    return root.get("guid"), identifier, outputs


def _declare(lib: ctypes.CDLL) -> None:
    c = ctypes
    lib.fmi2Instantiate.restype = c.c_void_p
    lib.fmi2Instantiate.argtypes = [c.c_char_p, c.c_int, c.c_char_p, c.c_char_p, c.POINTER(Callbacks), c.c_int, c.c_int]
    lib.fmi2SetupExperiment.argtypes = [c.c_void_p, c.c_int, c.c_double, c.c_double, c.c_int, c.c_double]
    lib.fmi2EnterInitializationMode.argtypes = [c.c_void_p]
    lib.fmi2ExitInitializationMode.argtypes = [c.c_void_p]
    lib.fmi2DoStep.argtypes = [c.c_void_p, c.c_double, c.c_double, c.c_int]
    lib.fmi2GetReal.argtypes = [c.c_void_p, c.POINTER(c.c_uint), c.c_size_t, c.POINTER(c.c_double)]
    lib.fmi2FreeInstance.argtypes = [c.c_void_p]
    lib.fmi2FreeInstance.restype = None


def simulate(unzipdir: pathlib.Path, steps: int, step_size: float) -> None:
    guid, identifier, outputs = _model(unzipdir)
    lib = ctypes.CDLL(str(unzipdir / "binaries" / "linux64" / f"{identifier}.so"))
    _declare(lib)
    callbacks = Callbacks(logger=_logger)
    resources = (unzipdir / "resources").as_uri().encode()
    component = lib.fmi2Instantiate(b"probe", FMI2_COSIMULATION, guid.encode(), resources, ctypes.byref(callbacks), 0, 0)
    if not component:
        sys.exit(f"fmi2Instantiate returned NULL: {MESSAGES}")
    _check(lib.fmi2SetupExperiment(component, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment")
    _check(lib.fmi2EnterInitializationMode(component), "fmi2EnterInitializationMode")
    _check(lib.fmi2ExitInitializationMode(component), "fmi2ExitInitializationMode")
    refs = (ctypes.c_uint * len(outputs))(*[vr for _, vr in outputs])
    values = (ctypes.c_double * len(outputs))()
    for k in range(steps):
        _check(lib.fmi2DoStep(component, k * step_size, step_size, 1), "fmi2DoStep")
        _check(lib.fmi2GetReal(component, refs, len(outputs), values), "fmi2GetReal")
        if not all(math.isfinite(v) for v in values):
            sys.exit(f"non-finite output after step {k}")
        print(" ".join(repr(v) for v in values))
    lib.fmi2FreeInstance(component)


def execute_avx_instruction() -> None:
    """Run `vzeroupper; ret` from an executable page: SIGILL on a CPU without AVX."""
    code = bytes([0xC5, 0xF8, 0x77, 0xC3])
    page = mmap.mmap(-1, mmap.PAGESIZE, prot=mmap.PROT_READ | mmap.PROT_WRITE | mmap.PROT_EXEC)
    page.write(code)
    address = ctypes.addressof(ctypes.c_char.from_buffer(page))
    ctypes.CFUNCTYPE(None)(address)()
    print("executed an AVX instruction")


if __name__ == "__main__":
    if sys.argv[1:] == ["--avx-instruction"]:
        execute_avx_instruction()
    else:
        simulate(pathlib.Path(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]))

"""Real-time factor of the FMU through fmpy against the library in the same run.

Experiment: the reference turbo (default model) at 100,000 rpm from rest, default parameters,
0.1 s simulated, communication steps of 50 us and 1 ms. The FMU is driven with fmpy's FMU2Slave
like a master does: doStep, then getReal of every output. The library side is
`cargo run --release --example bench_fmu_library` (Simulator::advance_to at the same points).
Each case runs twice; the faster is kept.

    .venv/bin/python fmu-tests/bench_fmu.py [simulated_seconds]

Needs target/fmu/TurboRotor.fmu (cargo run --release --features packager --bin package-fmu) or $TURBOROTOR_FMU.
"""

import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parent.parent
FMU = pathlib.Path(os.environ.get("TURBOROTOR_FMU", REPO / "target" / "fmu" / "TurboRotor.fmu"))
SPEED = 100_000 / 60 * 2 * math.pi


def run_fmu(unzipdir, md, h, t_end):
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal([vrs["shaft.speed"]], [SPEED])
        fmu.exitInitializationMode()
        n = int(round(t_end / h))
        start = time.perf_counter()
        for k in range(n):
            fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            values = fmu.getReal(outputs)
        wall = time.perf_counter() - start
        # The master's own cost: the same number of getReal calls without stepping.
        start = time.perf_counter()
        for k in range(n):
            fmu.getReal(outputs)
        master = time.perf_counter() - start
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return wall, master


def run_library(t_end):
    cmd = ["cargo", "run", "--release", "--quiet", "--example", "bench_fmu_library", "--",
           str(t_end)]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, check=True).stdout
    rtf = {"library": {}, "instance": {}}
    for line in out.splitlines():
        m = re.match(r"(library|instance) h=(\S+) simulated=\S+ wall=(\S+) rtf=(\S+)", line)
        if m:
            rtf[m.group(1)][float(m.group(2))] = (float(m.group(3)), float(m.group(4)))
    return rtf


def main():
    t_end = float(sys.argv[1]) if len(sys.argv) > 1 else 0.1
    if not FMU.exists():
        sys.exit(f"{FMU} is missing: run `cargo run --release --features packager --bin package-fmu` first")
    md = read_model_description(str(FMU))
    tmp = tempfile.mkdtemp(prefix="turborotor-bench-")
    try:
        unzipdir = extract(str(FMU), unzipdir=tmp)
        measured = run_library(t_end)
        library, instance = measured["library"], measured["instance"]
        print(f"{t_end} s at 100,000 rpm, reference turbo, default settings")
        print(f"{'comm step':>10} {'FMU wall':>9} {'FMU RTF':>8} {'getReal':>8} {'lib wall':>9}"
              f" {'lib RTF':>8} {'FMU/lib':>8} {'inst RTF':>9} {'inst/lib':>9}")
        for h in (5e-5, 1e-3):
            wall, master = min(run_fmu(unzipdir, md, h, t_end) for _ in range(2))
            lib_wall, lib_rtf = library[h]
            rtf = t_end / wall
            inst_rtf = instance[h][1]
            print(f"{h * 1e6:>8.0f}us {wall:>8.3f}s {rtf:>8.3f} {master:>7.3f}s {lib_wall:>8.3f}s"
                  f" {lib_rtf:>8.3f} {rtf / lib_rtf:>8.3f} {inst_rtf:>9.3f} {inst_rtf / lib_rtf:>9.3f}")
        print("getReal: wall time of the same number of fmi2GetReal calls (all outputs) alone,"
              " i.e. the fmpy/ctypes share of the FMU wall time; inst: the FMU instance driven"
              " from Rust (doStep + getReal, no fmpy)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()

"""The packaged binary loads on old Linux systems and on any x86_64 CPU.

- glibc: the highest GLIBC_ symbol version that TurboRotor.so needs is at most 2.17 (manylinux2014:
  RHEL 7, Ubuntu 18.04 and everything newer), read from its ELF version sections (elf_versions.py).
- CPU: the binary loads and steps on an emulated baseline x86_64 (`qemu-x86_64 -cpu qemu64`: no
  SSE4, AVX or FMA), where the run-time dispatch must pick the scalar kernels; a control checks that
  this emulated CPU really rejects an AVX instruction. scripts/setup.sh installs qemu-user.
"""

from __future__ import annotations

import math
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys

import pytest

from elf_versions import read_symbol_versions

HERE = pathlib.Path(__file__).resolve().parent
PROBE = HERE / "baseline_cpu_probe.py"
GLIBC_LIMIT = (2, 17)
BASELINE_CPU = ["qemu-x86_64", "-cpu", "qemu64"]
# 20 communication steps of 0.5 ms: 0.01 s, 17 revolutions at the default 100,000 rpm.
STEPS, STEP_SIZE = 20, 5e-4


def _so(unzipdir: str) -> pathlib.Path:
    return pathlib.Path(unzipdir, "binaries", "linux64", "TurboRotor.so")


def test_needs_glibc_2_17_at_most(unzipdir):
    versions = read_symbol_versions(_so(unzipdir).read_bytes())
    glibc = versions.glibc_needed()
    assert glibc, "TurboRotor.so needs no GLIBC_ version at all: the version sections were not read"
    floor = max(glibc)
    print("glibc floor:", ".".join(map(str, floor)))
    too_new = {".".join(map(str, v)): symbols for v, symbols in glibc.items() if v > GLIBC_LIMIT}
    assert not too_new, f"symbols needing glibc above 2.17 (build with package-fmu's portable default): {too_new}"
    assert not any(name.startswith("GLIBC_") for name in versions.defined)
    # A strong reference without a version (a libc function missing from glibc 2.17's symbol
    # list, say) would bind to anything at load time and fail on old systems: there must be none.
    assert not versions.strong_unversioned, sorted(versions.strong_unversioned)


def _readelf_versions(path: pathlib.Path) -> tuple[set[tuple[str, str]], set[str]]:
    text = subprocess.run(["readelf", "-V", "--wide", str(path)], capture_output=True, text=True, check=True).stdout
    needed, defined, library = set(), set(), None
    for line in text.splitlines():
        if m := re.search(r"File: (\S+)", line):
            library = m.group(1)
        elif (m := re.search(r"^\s+0x[0-9a-f]+:\s+Name: (\S+)", line)) and library:
            needed.add((library, m.group(1)))
        elif m := re.search(r"Rev: \d+\s+Flags: .*Name: (\S+)", line):
            defined.add(m.group(1))
    return needed, defined


@pytest.mark.skipif(shutil.which("readelf") is None, reason="binutils' readelf is not installed")
def test_version_reader_agrees_with_readelf(unzipdir):
    """The reader itself: same versions as binutils on the FMU and on binaries that need newer glibc."""
    others = [pathlib.Path(os.path.realpath(sys.executable)), pathlib.Path(shutil.which("qemu-x86_64") or sys.executable)]
    newest = []
    for path in [_so(unzipdir), *others]:
        ours = read_symbol_versions(path.read_bytes())
        assert (ours.needed, ours.defined) == _readelf_versions(path), path
        newest.append(max(ours.glibc_needed()))
    # The interpreter or qemu, built on this machine's newer glibc, must be read as needing more.
    assert max(newest[1:]) > GLIBC_LIMIT, "no control binary needs a glibc above 2.17: the check cannot fail"


def _run(command: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(command, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def baseline_cpu():
    if shutil.which(BASELINE_CPU[0]) is None:
        pytest.fail("qemu-x86_64 is missing: run `bash scripts/setup.sh` (installs Debian's qemu-user)")
    return BASELINE_CPU


def test_baseline_cpu_rejects_avx(baseline_cpu):
    """Control: the emulated CPU has no AVX, so an AVX instruction in the FMU would stop the probe."""
    result = _run([*baseline_cpu, sys.executable, str(PROBE), "--avx-instruction"])
    assert result.returncode == -signal.SIGILL, (result.returncode, result.stdout, result.stderr)


def test_loads_and_steps_on_baseline_x86_64(unzipdir, baseline_cpu):
    """Every call returns fmi2OK and every output is finite after each step (the probe checks).

    No comparison with a native run: the scalar and AVX kernels round differently, and at the
    default tolerance the adaptive step control turns that into differences of a few percent in
    the first revolutions (measured up to 14 % of a column's peak, in a running amplitude)."""
    emulated = _run([*baseline_cpu, sys.executable, str(PROBE), unzipdir, str(STEPS), str(STEP_SIZE)])
    assert emulated.returncode == 0, (emulated.returncode, emulated.stdout[-2000:], emulated.stderr[-2000:])
    rows = [[float(x) for x in line.split()] for line in emulated.stdout.splitlines()]
    assert len(rows) == STEPS
    assert all(math.isfinite(x) for row in rows for x in row)
    assert rows[0] != rows[-1], "the outputs did not move over 17 revolutions"

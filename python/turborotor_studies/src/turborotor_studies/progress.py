"""Progress of a running study on stderr: samples and runs done / total, failures, rate, time left."""

from __future__ import annotations

import time
from collections import Counter
from typing import TextIO


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


class Progress:
    """Prints a line at most every ``interval`` seconds (in place on a terminal).

    ``pending`` counts the runs still to do per sample (one per speed, plus the stability map); a
    sample is done when all its runs are.
    """

    def __init__(
        self, name: str, samples: int, runs: int, pending: Counter[int], stream: TextIO, enabled: bool = True
    ) -> None:
        self.name = name
        self.samples = samples
        self.runs = runs
        self.pending = pending
        self.todo = sum(pending.values())
        self.new = 0
        self.failed = 0
        self.stream = stream
        self.enabled = enabled
        self.start = time.monotonic()
        self.last = 0.0
        self.tty = bool(getattr(stream, "isatty", lambda: False)())
        self.interval = 0.5 if self.tty else 10.0
        if enabled and self.todo < runs:
            print(f"{name}: resuming, {runs - self.todo} of {runs} runs already done", file=stream, flush=True)

    def line(self) -> str:
        elapsed = time.monotonic() - self.start
        rate = self.new / elapsed if elapsed > 0 else 0.0
        left = (self.todo - self.new) / rate if rate > 0 else None
        samples_done = self.samples - sum(1 for n in self.pending.values() if n > 0)
        return (
            f"{self.name}: samples {samples_done}/{self.samples}, runs {self.runs - self.todo + self.new}/{self.runs} "
            f"({self.failed} failed), {60.0 * rate:.1f} runs/min, {_clock(left) if left is not None else '?'} left"
        )

    def update(self, sample: int, ok: bool) -> None:
        self.new += 1
        self.pending[sample] -= 1
        self.failed += 0 if ok else 1
        now = time.monotonic()
        finished = self.new == self.todo
        if self.enabled and (now - self.last >= self.interval or finished):
            self.last = now
            end = "\r" if self.tty and not finished else "\n"
            print(self.line(), end=end, file=self.stream, flush=True)

    def close(self) -> None:
        if self.enabled:
            elapsed = time.monotonic() - self.start
            print(f"{self.name}: {self.new} runs in {_clock(elapsed)}", file=self.stream, flush=True)

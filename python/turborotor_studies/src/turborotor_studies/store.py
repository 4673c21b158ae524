"""DIR/results.parquet: rows written as they arrive, readable at any moment, resumable.

The results are a Parquet dataset (a directory of part files that pyarrow and pandas read as one
table: ``pandas.read_parquet("DIR/results.parquet")``). Each flush writes one new part file
atomically (temporary name, then rename), so a study stopped at any point leaves only complete
files; at the end of a run the parts are merged into one. DIR/study.json records the study
(its text's hash, the design's size, the outputs and limits) so a second ``run`` resumes the same
study and ``report`` needs no FMU.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from .tasks import row_key

RESULTS = "results.parquet"
STUDY = "study.json"


def schema(parameters: list[str], outputs: list[str]) -> pa.Schema:
    """Columns: sample, analysis, the parameters, speed_rpm, the outputs, status, error."""
    fields = [pa.field("sample", pa.int64()), pa.field("analysis", pa.string())]
    fields += [pa.field(p, pa.float64()) for p in parameters]
    fields += [pa.field("speed_rpm", pa.float64())]
    fields += [pa.field(o, pa.float64()) for o in outputs]
    fields += [pa.field("status", pa.string()), pa.field("error", pa.string())]
    return pa.schema(fields)


def read_results(out: Path) -> pa.Table | None:
    """Every row written so far, sorted by sample, analysis and speed; None before the first."""
    parts = sorted((out / RESULTS).glob("part-*.parquet")) if (out / RESULTS).is_dir() else []
    if not parts:
        return None
    table = pa.concat_tables([pq.read_table(p) for p in parts])
    table = table.sort_by([("sample", "ascending"), ("analysis", "ascending"), ("speed_rpm", "ascending")])
    return _unique(table)


def _unique(table: pa.Table) -> pa.Table:
    """Drop repeated rows of one key (left when a merge of the parts was interrupted)."""
    cols = table.select(["sample", "analysis", "speed_rpm"]).to_pydict()
    seen: set[tuple[int, str, float | None]] = set()
    keep = []
    for s, a, v in zip(cols["sample"], cols["analysis"], cols["speed_rpm"]):
        key = row_key(s, a, v)
        keep.append(key not in seen)
        seen.add(key)
    return table if all(keep) else table.filter(pa.array(keep))


def done_keys(out: Path) -> set[tuple[int, str, float | None]]:
    """The (sample, analysis, speed) of every row already written, ok or failed."""
    table = read_results(out)
    if table is None:
        return set()
    cols = table.select(["sample", "analysis", "speed_rpm"]).to_pydict()
    return {row_key(s, a, v) for s, a, v in zip(cols["sample"], cols["analysis"], cols["speed_rpm"])}


def write_study(out: Path, record: dict[str, Any]) -> None:
    """Write DIR/study.json, or check that DIR holds this same study."""
    path = out / STUDY
    if path.exists():
        old = json.loads(path.read_text(encoding="utf-8"))
        if old.get("spec_sha256") != record["spec_sha256"]:
            raise ValueError(
                f"{out} holds results of another study ('{old.get('name')}', or an edited file): "
                "give a new --out directory"
            )
        return
    out.mkdir(parents=True, exist_ok=True)
    _atomic_write(path, json.dumps(record, indent=1, sort_keys=True).encode("utf-8"))


def read_study(out: Path) -> dict[str, Any]:
    path = out / STUDY
    if not path.exists():
        raise FileNotFoundError(f"{out} has no {STUDY}: run `turborotor-study run SPEC --out {out}` first")
    return json.loads(path.read_text(encoding="utf-8"))


def _atomic_write(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class ResultWriter:
    """Buffers rows and writes them as part files, at most every ``interval`` seconds."""

    def __init__(self, out: Path, table_schema: pa.Schema, interval: float = 1.0) -> None:
        self.dir = out / RESULTS
        self.dir.mkdir(parents=True, exist_ok=True)
        self.schema = table_schema
        self.interval = interval
        self.rows: list[dict[str, Any]] = []
        self.last = time.monotonic()
        self.next_part = 1 + max((int(p.stem.split("-")[1]) for p in self.dir.glob("part-*.parquet")), default=0)

    def add(self, row: dict[str, Any]) -> None:
        self.rows.append(row)
        if time.monotonic() - self.last >= self.interval:
            self.flush()

    def flush(self) -> None:
        self.last = time.monotonic()
        if not self.rows:
            return
        table = pa.Table.from_pylist(self.rows, schema=self.schema)
        self._write(f"part-{self.next_part:06d}.parquet", table)
        self.next_part += 1
        self.rows = []

    def _write(self, name: str, table: pa.Table) -> None:
        tmp = self.dir / f".{name}.tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, self.dir / name)

    def compact(self) -> None:
        """Merge every part into one (the merged part is in place before the old ones go)."""
        self.flush()
        parts = sorted(self.dir.glob("part-*.parquet"))
        if len(parts) <= 1:
            return
        table = read_results(self.dir.parent)
        name = f"part-{self.next_part:06d}.parquet"
        self._write(name, table)
        self.next_part += 1
        for p in parts:
            p.unlink()

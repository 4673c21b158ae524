"""``turborotor-study run SPEC.toml --out DIR`` and ``turborotor-study report DIR``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .engine import RunOptions, Study, Tools, run_study
from .spec import SpecError
from .units import UnitError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="turborotor-study",
        description="Design and tolerance studies of TurboRotor: Monte Carlo, Latin hypercube, Sobol' and "
        "grid designs through the FMU (transient) and the stability map, on Dask.",
    )
    sub = p.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a study (resumes when DIR holds part of it)")
    run.add_argument("spec", help="study file (TOML)")
    run.add_argument("--out", required=True, help="result directory (DIR/results.parquet, DIR/study.json)")
    where = run.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=int,
        help="local Dask worker processes, one thread each (default: one per core; 0: run in this process)",
    )
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    run.add_argument("--fmu", help="TurboRotor.fmu (default: $TURBOROTOR_FMU or target/fmu/TurboRotor.fmu)")
    run.add_argument(
        "--turborotor", help="turborotor binary (default: $TURBOROTOR_BIN, target/release/turborotor or PATH)"
    )
    run.add_argument("--quiet", action="store_true", help="no progress lines")
    run.add_argument("--check", action="store_true", help="validate the study and print its size; run nothing")
    report = sub.add_parser("report", help="write DIR/report.html with its figures")
    report.add_argument("dir", help="result directory of a study")
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return _run(args)
        return _report(args)
    except (SpecError, UnitError, FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the rows written so far are kept; run again with the same --out to resume", file=sys.stderr)
        return 130


def _run(args: argparse.Namespace) -> int:
    if args.workers is not None and args.workers < 0:
        raise ValueError(f"--workers {args.workers}: expected 0 (this process) or a positive count")
    tools = Tools.locate(args.fmu, args.turborotor)
    study = Study.load(args.spec, tools)
    if args.check:
        print(f"{study.spec.name}: {len(study.samples)} samples, {len(study.tasks)} runs")
        return 0
    options = RunOptions(workers=args.workers, scheduler=args.scheduler, progress=not args.quiet)
    run_study(study, Path(args.out), options)
    return 0


def _report(args: argparse.Namespace) -> int:
    from .report import write_report

    path = write_report(Path(args.dir))
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())

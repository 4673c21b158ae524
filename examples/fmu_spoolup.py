"""Turbocharger spool-up through the TurboRotor FMU, driven with fmpy's low-level FMU2Slave API.

A simple engine model is the master: at t_load an engine load step raises the shaft speed target
from 60,000 to 120,000 rpm; the turbo speed follows the target as a first-order lag (time constant
tau, the turbo's inertia against the turbine torque surplus), advanced exactly over each
communication step. The oil supply temperature is a second input: the engine oil warms from
60 to 100 degC over the run. The rotor model is the reference turbo with its film viscosities
from an oil (examples/models/reference-turbo-oil-temperature.toml), so the oil temperature acts
through the Walther law.

Writes a CSV of time, speed and the FMU outputs, and a figure (PNG and SVG, by matplotlib) with one
panel per quantity: speed [krpm] with the oil supply temperature, compressor-nut running p-p [um],
ring speed ratios, friction power [W], sub-synchronous whirl frequency [Hz].

    .venv/bin/python examples/fmu_spoolup.py [--stop 1.0] [--step 1e-4] [--out target/spoolup]

Needs target/fmu/TurboRotor.fmu (cargo run --release --features packager --bin package-fmu) or $TURBOROTOR_FMU.
"""

import argparse
import csv
import math
import os
import pathlib
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.ticker import AutoMinorLocator, ScalarFormatter  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parent.parent
FMU = pathlib.Path(os.environ.get("TURBOROTOR_FMU", REPO / "target" / "fmu" / "TurboRotor.fmu"))
MODEL = REPO / "examples" / "models" / "reference-turbo-oil-temperature.toml"
RPM = 2 * math.pi / 60  # rad/s per rpm

OUTPUTS = [
    ("probe[1].pp_x", "nut p-p x [um]", 1e6),
    ("compressor_bearing.ring_speed_ratio_actual", "ring speed ratio, compressor", 1.0),
    ("turbine_bearing.ring_speed_ratio_actual", "ring speed ratio, turbine", 1.0),
    ("total_friction_power", "friction power [W]", 1.0),
    ("whirl.frequency", "sub-synchronous whirl [Hz]", 1.0),
]


class Engine:
    """Speed target with a load step, first-order turbo response, oil warming linearly."""

    def __init__(self, t_load: float, tau: float, n_low: float, n_high: float,
                 oil_start: float, oil_end: float, stop: float) -> None:
        self.t_load, self.tau = t_load, tau
        self.n_low, self.n_high = n_low, n_high
        self.oil_start, self.oil_end, self.stop = oil_start, oil_end, stop
        self.speed = n_low * RPM

    def target(self, t: float) -> float:
        return (self.n_high if t >= self.t_load else self.n_low) * RPM

    def advance(self, t: float, h: float) -> float:
        # Exact solution of speed' = (target - speed) / tau with the target held over [t, t + h].
        self.speed += (self.target(t) - self.speed) * (1.0 - math.exp(-h / self.tau))
        return self.speed

    def oil_temperature(self, t: float) -> float:
        return 273.15 + self.oil_start + (self.oil_end - self.oil_start) * min(t / self.stop, 1.0)


def simulate(args: argparse.Namespace) -> list[list[float]]:
    md = read_model_description(str(FMU))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    tmp = tempfile.mkdtemp(prefix="turborotor-spoolup-")
    unzipdir = extract(str(FMU), unzipdir=tmp)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="spoolup")
    engine = Engine(args.t_load, args.tau, 60_000, 120_000, 60.0, 100.0, args.stop)
    inputs = [vrs["shaft.speed"], vrs["oil.supply_temperature"]]
    outputs = [vrs[name] for name, _, _ in OUTPUTS]
    rows = []
    try:
        fmu.instantiate()
        fmu.setString([vrs["model_file"]], [str(MODEL)])
        fmu.setupExperiment(startTime=0.0, stopTime=args.stop)
        fmu.enterInitializationMode()
        fmu.setReal(inputs, [engine.speed, engine.oil_temperature(0.0)])
        fmu.exitInitializationMode()
        n = int(round(args.stop / args.step))
        wall = time.perf_counter()
        for k in range(n):
            t = k * args.step
            # Inputs over [t, t + h]: the speed reached at the end of the step (the FMU holds its
            # input over the step), and the oil temperature now.
            speed = engine.advance(t, args.step)
            fmu.setReal(inputs, [speed, engine.oil_temperature(t)])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=args.step)
            values = fmu.getReal(outputs)
            rows.append([t + args.step, speed / RPM, engine.oil_temperature(t) - 273.15] + values)
        wall = time.perf_counter() - wall
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"simulated {args.stop} s in {wall:.1f} s wall (real-time factor {args.stop / wall:.2f})")
    return rows


def write_csv(path: pathlib.Path, rows: list[list[float]]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "speed_rpm", "oil_supply_degC"] + [name for name, _, _ in OUTPUTS])
        w.writerows(rows)


@dataclass(frozen=True)
class Curve:
    """One plotted quantity: column in the rows, legend label, factor from the FMU's SI unit."""

    column: int
    label: str
    factor: float
    # The FMU reports 0 for "no line found": drawn as a gap, not as a line at 0.
    zero_is_gap: bool = False


@dataclass(frozen=True)
class Panel:
    title: str
    unit: str
    curves: tuple[Curve, ...]
    # Fixed axis range (None: fit the data); ratios get a physical range so that a constant
    # curve is drawn as a flat line, not blown up around its value.
    limits: tuple[float, float] | None = None


PANELS = (
    Panel("Shaft speed", "krpm", (Curve(1, "speed", 1e-3),)),
    Panel("Compressor-nut orbit", "um p-p", (Curve(3, "peak-to-peak x", 1e6),)),
    Panel("Ring speed ratio (ring / shaft)", "ratio",
          (Curve(4, "compressor bearing", 1.0), Curve(5, "turbine bearing", 1.0)), (0.0, 0.5)),
    Panel("Total friction power", "W", (Curve(6, "both bearings", 1.0),)),
    Panel("Sub-synchronous whirl", "Hz", (Curve(7, "dominant forward line", 1.0, zero_is_gap=True),)),
)


def column(rows: list[list[float]], curve: Curve) -> list[float]:
    """A curve's values in plot units (NaN: not drawn)."""
    values = [r[curve.column] * curve.factor for r in rows]
    if curve.zero_is_gap:
        values = [v if v != 0.0 else math.nan for v in values]
    return values


def draw_panel(ax: Axes, time_ms: list[float], rows: list[list[float]], panel: Panel) -> None:
    drawn = False
    for curve in panel.curves:
        values = column(rows, curve)
        ax.plot(time_ms, values, linewidth=1.2, label=curve.label)
        drawn = drawn or any(math.isfinite(v) for v in values)
    if not drawn:
        ax.text(0.5, 0.5, "none found", transform=ax.transAxes, ha="center", va="center",
                color="0.4")
    ax.set_title(panel.title, loc="left", fontsize=10)
    ax.set_ylabel(panel.unit)
    if panel.limits is not None:
        top = max([panel.limits[1]] + [v for c in panel.curves for v in column(rows, c)
                                       if math.isfinite(v)])
        ax.set_ylim(panel.limits[0], top)
    ax.yaxis.set_major_formatter(ScalarFormatter(useOffset=False))
    ax.xaxis.set_minor_locator(AutoMinorLocator())
    ax.yaxis.set_minor_locator(AutoMinorLocator())
    ax.grid(True, which="major", color="0.85")
    ax.grid(True, which="minor", color="0.94", linewidth=0.6)
    if len(panel.curves) > 1:
        ax.legend(loc="best", fontsize=8)


def draw_oil_temperature(ax: Axes, time_ms: list[float], rows: list[list[float]]) -> None:
    """The second input, on the speed panel's right axis."""
    oil = ax.twinx()
    oil.plot(time_ms, [r[2] for r in rows], color="tab:red", linewidth=1.0, linestyle="--")
    oil.set_ylabel("oil supply [degC]", color="tab:red")
    oil.tick_params(axis="y", colors="tab:red")


def write_figures(stem: pathlib.Path, rows: list[list[float]]) -> list[pathlib.Path]:
    """Stacked panels sharing the time axis, written as PNG and SVG beside `stem`."""
    time_ms = [r[0] * 1e3 for r in rows]
    fig, axes = plt.subplots(len(PANELS), 1, sharex=True, figsize=(8.0, 11.0),
                             constrained_layout=True)
    for ax, panel in zip(axes, PANELS):
        draw_panel(ax, time_ms, rows, panel)
    draw_oil_temperature(axes[0], time_ms, rows)
    axes[-1].set_xlabel("time [ms]")
    axes[-1].set_xlim(time_ms[0], time_ms[-1])
    fig.suptitle("Turbocharger spool-up through the TurboRotor FMU", fontsize=12)
    paths = [stem.with_suffix(".png"), stem.with_suffix(".svg")]
    for path in paths:
        fig.savefig(path, dpi=150)
    plt.close(fig)
    return paths


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=1.0, help="simulated time [s]")
    ap.add_argument("--step", type=float, default=1e-4, help="communication step [s]")
    ap.add_argument("--t-load", dest="t_load", type=float, default=0.05,
                    help="time of the engine load step [s]")
    ap.add_argument("--tau", type=float, default=0.3, help="turbo speed time constant [s]")
    ap.add_argument("--out", default=str(REPO / "target" / "spoolup"),
                    help="output path without extension (.csv, .png and .svg are written)")
    args = ap.parse_args()
    if not FMU.exists():
        sys.exit(f"{FMU} is missing: run `cargo run --release --features packager --bin package-fmu` first")
    rows = simulate(args)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(out.with_suffix(".csv"), rows)
    figures = write_figures(out, rows)
    last = rows[-1]
    print(f"wrote {out.with_suffix('.csv')}, " + " and ".join(str(p) for p in figures))
    print(f"end: {last[1]:.0f} rpm, nut p-p {last[3] * 1e6:.1f} um, ring speed ratios "
          f"{last[4]:.3f}/{last[5]:.3f}, friction {last[6]:.0f} W, whirl {last[7]:.0f} Hz")


if __name__ == "__main__":
    main()

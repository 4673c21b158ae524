"""Turbocharger spool-up through the TurboRotor FMU, driven with fmpy's low-level FMU2Slave API.

A simple engine model is the master: at t_load an engine load step raises the shaft speed target
from 60,000 to 120,000 rpm; the turbo speed follows the target as a first-order lag (time constant
tau, the turbo's inertia against the turbine torque surplus), advanced exactly over each
communication step. The oil supply temperature is a second input: the engine oil warms from
60 to 100 degC over the run. The rotor model is the reference turbo with its film viscosities
from an oil (examples/models/reference-turbo-oil-temperature.toml), so the oil temperature acts
through the Walther law.

Writes a CSV of time, speed and the FMU outputs, and an SVG with one panel per quantity (speed,
compressor-nut running p-p, ring speed ratios, friction power, sub-synchronous whirl frequency).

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

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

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

    def __init__(self, t_load, tau, n_low, n_high, oil_start, oil_end, stop):
        self.t_load, self.tau = t_load, tau
        self.n_low, self.n_high = n_low, n_high
        self.oil_start, self.oil_end, self.stop = oil_start, oil_end, stop
        self.speed = n_low * RPM

    def target(self, t):
        return (self.n_high if t >= self.t_load else self.n_low) * RPM

    def advance(self, t, h):
        # Exact solution of speed' = (target - speed) / tau with the target held over [t, t + h].
        self.speed += (self.target(t) - self.speed) * (1.0 - math.exp(-h / self.tau))
        return self.speed

    def oil_temperature(self, t):
        return 273.15 + self.oil_start + (self.oil_end - self.oil_start) * min(t / self.stop, 1.0)


def simulate(args):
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


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "speed_rpm", "oil_supply_degC"] + [name for name, _, _ in OUTPUTS])
        w.writerows(rows)


def write_svg(path, rows, stride=1):
    """Stacked line plots, one per quantity, sharing the time axis (a tiny SVG writer)."""
    series = [("speed [rpm]", 1, 1.0)] + [(label, 3 + i, scale)
                                          for i, (_, label, scale) in enumerate(OUTPUTS)]
    width, panel, left, top, gap = 760, 120, 90, 20, 30
    height = top + len(series) * (panel + gap) + 20
    t = [r[0] for r in rows[::stride]]
    t0, t1 = t[0], t[-1]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    plot_w = width - left - 20
    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
    for p, (label, col, scale) in enumerate(series):
        y0 = top + p * (panel + gap)
        v = [r[col] * scale for r in rows[::stride]]
        lo, hi = min(v), max(v)
        if hi - lo < 1e-12 * max(1.0, abs(hi)):
            lo, hi = lo - 0.5, hi + 0.5
        pts = " ".join(f"{left + (ti - t0) / (t1 - t0) * plot_w:.1f},"
                       f"{y0 + panel - (vi - lo) / (hi - lo) * panel:.1f}" for ti, vi in zip(t, v))
        out.append(f'<rect x="{left}" y="{y0}" width="{plot_w}" height="{panel}" fill="none" '
                   f'stroke="#999"/>')
        out.append(f'<polyline fill="none" stroke="{colors[p % len(colors)]}" stroke-width="1" '
                   f'points="{pts}"/>')
        out.append(f'<text x="{left + 4}" y="{y0 - 4}">{label}</text>')
        out.append(f'<text x="{left - 4}" y="{y0 + 10}" text-anchor="end">{hi:.4g}</text>')
        out.append(f'<text x="{left - 4}" y="{y0 + panel}" text-anchor="end">{lo:.4g}</text>')
    y_axis = top + len(series) * (panel + gap) - gap + 14
    out.append(f'<text x="{left}" y="{y_axis}">{t0:.3g} s</text>')
    out.append(f'<text x="{left + plot_w}" y="{y_axis}" text-anchor="end">{t1:.3g} s</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=1.0, help="simulated time [s]")
    ap.add_argument("--step", type=float, default=1e-4, help="communication step [s]")
    ap.add_argument("--t-load", dest="t_load", type=float, default=0.05,
                    help="time of the engine load step [s]")
    ap.add_argument("--tau", type=float, default=0.3, help="turbo speed time constant [s]")
    ap.add_argument("--out", default=str(REPO / "target" / "spoolup"),
                    help="output path without extension (.csv and .svg are written)")
    args = ap.parse_args()
    if not FMU.exists():
        sys.exit(f"{FMU} is missing: run `cargo run --release --features packager --bin package-fmu` first")
    rows = simulate(args)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(out.with_suffix(".csv"), rows)
    write_svg(out.with_suffix(".svg"), rows, stride=max(1, len(rows) // 2000))
    last = rows[-1]
    print(f"wrote {out.with_suffix('.csv')} and {out.with_suffix('.svg')}")
    print(f"end: {last[1]:.0f} rpm, nut p-p {last[3] * 1e6:.1f} um, ring speed ratios "
          f"{last[4]:.3f}/{last[5]:.3f}, friction {last[6]:.0f} W, whirl {last[7]:.0f} Hz")


if __name__ == "__main__":
    main()

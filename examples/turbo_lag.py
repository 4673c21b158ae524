"""Turbo lag through the TurboRotor FMU in free-shaft mode, with fmpy as the master.

A mean-value turbine and compressor (turborotor_studies.turbo_lag: exhaust enthalpy flow with an
engine load step at 0.3 s, turbine efficiency over the blade speed ratio, compressor torque
k omega^2) drive the FMU's shaft; the FMU's speed follows I_p domega/dt = T_turbine - T_compressor
- T_bearings - T_rubs with its own floating-bush films. Three runs from the part-load balance:

* no bearing losses (the same balance integrated without bearings),
* the reference bushes (radial clearances 1 / 2 mil inner / outer),
* enlarged clearances (1.5 / 3 mil: the 3/6 mil diametral variant of the source paper).

Prints, for each, the final speed, the time from the load step to 90 % of it and the time to 90 %
of the loss-free final speed (one target for all three); writes the time series (CSV) and a figure of speed, bearing friction power, nut orbit and whirl frequency.

    .venv/bin/python examples/turbo_lag.py [--duration 4.0] [--step 1e-3] [--out target/turbo-lag]

Needs target/fmu/TurboRotor.fmu (cargo run --release --features packager --bin package-fmu) or
$TURBOROTOR_FMU.
"""

from __future__ import annotations

import argparse
import csv
import os
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from turborotor_studies.turbo_lag import (  # noqa: E402
    RPM,
    MeanValueTurbo,
    Trace,
    spool_up,
    spool_up_without_losses,
    time_to_fraction,
    time_to_speed,
)

REPO = Path(__file__).resolve().parent.parent
FMU = Path(os.environ.get("TURBOROTOR_FMU", REPO / "target" / "fmu" / "TurboRotor.fmu"))
MIL = 25.4e-6  # m

VARIANTS = {
    "reference bushes (1 / 2 mil)": {},
    "enlarged clearances (1.5 / 3 mil)": {
        f"{b}_bearing.{film}_clearance": c * MIL
        for b in ("compressor", "turbine")
        for film, c in (("inner", 1.5), ("outer", 3.0))
    },
}


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=4.0, help="simulated time [s]")
    p.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--out", type=Path, default=REPO / "target" / "turbo-lag")
    return p.parse_args()


def write_csv(path: Path, label: str, trace: Trace) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow([f"# {label}"])
        w.writerow(["time_s", "speed_rpm", "turbine_torque_Nm", "compressor_torque_Nm",
                    "bearing_friction_torque_Nm", "friction_power_W", "orbit_diameter_um", "whirl_Hz"])
        for row in zip(trace.time, trace.speed / RPM, trace.turbine_torque, trace.compressor_torque,
                       trace.friction_torque, trace.friction_power, trace.orbit_diameter * 1e6,
                       trace.whirl_frequency):
            w.writerow([f"{x:.6g}" for x in row])


def plot(path: Path, lossless: tuple[np.ndarray, np.ndarray], runs: dict[str, Trace], step_time: float) -> None:
    fig, axes = plt.subplots(4, 1, figsize=(8, 9.5), sharex=True)
    t0, w0 = lossless
    axes[0].plot(t0, w0 / RPM / 1e3, "k--", lw=1.2, label="no bearing losses")
    for label, tr in runs.items():
        axes[0].plot(tr.time, tr.speed / RPM / 1e3, lw=1.4, label=label)
        axes[1].plot(tr.time, tr.friction_power, lw=1.2, label=label)
        axes[2].plot(tr.time, tr.orbit_diameter * 1e6, lw=1.0, label=label)
        axes[3].plot(tr.time, tr.whirl_frequency, lw=1.0, label=label)
    labels = ["shaft speed [krpm]", "bearing friction power [W]", "nut orbit diameter [um]",
              "sub-synchronous whirl [Hz]"]
    for ax, label in zip(axes, labels):
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.axvline(step_time, color="0.6", lw=0.8)
    axes[0].legend(loc="lower right", fontsize=8)
    axes[0].set_title("Turbo lag: engine load step at %.1f s, TurboRotor FMU in free-shaft mode" % step_time,
                      fontsize=10)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def final_mean(time: np.ndarray, values: np.ndarray, window: float = 0.2) -> float:
    """Mean over the last `window` seconds (the friction power oscillates with the whirl)."""
    return float(np.mean(values[time >= time[-1] - window]))


def main() -> None:
    args = parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    turbo = MeanValueTurbo()
    start = turbo.balanced_speed(turbo.engine.part_load)
    step_time = turbo.engine.step_time
    runs: dict[str, Trace] = {}
    for i, (label, parameters) in enumerate(VARIANTS.items()):
        clock = time.perf_counter()
        runs[label] = spool_up(FMU, turbo, start, args.duration, args.step, parameters)
        print(f"{label}: {args.duration:g} s simulated in {time.perf_counter() - clock:.1f} s")
        write_csv(args.out / f"variant-{i + 1}.csv", label, runs[label])
    polar_moment = next(iter(runs.values())).polar_moment
    lossless = spool_up_without_losses(turbo, polar_moment, start, args.duration)
    print(f"start {start / RPM:,.0f} rpm (part-load balance without losses), load step at {step_time:g} s, "
          f"I_p = {polar_moment:.4e} kg m^2")
    common = 0.9 * lossless[1][-1]
    print(f"{'run':36s} {'final speed':>12s} {'t90 (own final)':>16s} {f'to {common / RPM:,.0f} rpm':>16s} "
          f"{'friction, last 0.2 s':>21s}")
    rows = [("no bearing losses", lossless[0], lossless[1], 0.0)]
    rows += [(label, tr.time, tr.speed, final_mean(tr.time, tr.friction_power)) for label, tr in runs.items()]
    for label, t, w, power in rows:
        t90 = time_to_fraction(t, w, 0.9, step_time)
        t_common = time_to_speed(t, w, common, step_time)
        print(f"{label:36s} {w[-1] / RPM:>8,.0f} rpm {t90:>14.3f} s {t_common:>14.3f} s {power:>19.0f} W")
    figure = args.out / "turbo-lag.png"
    plot(figure, lossless, runs, step_time)
    print(f"wrote {figure} and {args.out}/variant-*.csv")


if __name__ == "__main__":
    main()

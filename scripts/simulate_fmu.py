"""Simulate target/fmu/TurboRotor.fmu with fmpy (default experiment) and print a short summary.

Usage: .venv/bin/python scripts/simulate_fmu.py [stop_time_s] [speed_rpm]
"""
import os
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

default_fmu = Path(__file__).resolve().parent.parent / "target" / "fmu" / "TurboRotor.fmu"
fmu = Path(os.environ.get("TURBOROTOR_FMU", default_fmu))
stop = float(sys.argv[1]) if len(sys.argv) > 1 else None
rpm = float(sys.argv[2]) if len(sys.argv) > 2 else None

md = read_model_description(str(fmu))
outputs = [v.name for v in md.modelVariables if v.causality == "output"]
kwargs = {}
if stop is not None:
    kwargs["stop_time"] = stop
if rpm is not None:
    kwargs["start_values"] = {"shaft.speed": rpm * np.pi / 30.0}
res = simulate_fmu(str(fmu), output=outputs, **kwargs)

t = res["time"]
late = t >= t[0] + 0.5 * (t[-1] - t[0])
print(f"TurboRotor.fmu ({md.guid}): simulated {t[-1] - t[0]:.4f} s in {len(t) - 1} communication steps")
mil = 1.0 / 25.4e-6
for k in range(1, 6):
    x, y = res[f"probe[{k}].x"][late], res[f"probe[{k}].y"][late]
    print(f"  probe[{k}]: x p-p {np.ptp(x) * mil:7.3f} mil, y p-p {np.ptp(y) * mil:7.3f} mil (second half of the run)")
for b in ("compressor_bearing", "turbine_bearing"):
    print(
        f"  {b}: ring speed ratio {res[b + '.ring_speed_ratio_actual'][-1]:.4f}, "
        f"eps inner/outer {res[b + '.inner_eccentricity'][-1]:.3f}/{res[b + '.outer_eccentricity'][-1]:.3f}, "
        f"friction {res[b + '.friction_power'][-1]:.1f} W"
    )
print(f"  total friction power {res['total_friction_power'][-1]:.1f} W")

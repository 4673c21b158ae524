"""Turbo lag: a mean-value turbine and compressor coupled to the TurboRotor FMU in free-shaft mode.

The engine side is a mean-value model, small on purpose:

* exhaust state: mass flow, turbine inlet temperature and expansion ratio move from their
  part-load to their full-load values with a first-order lag (the manifold's filling time) after
  a load step;
* turbine: the isentropic enthalpy drop dh_s = cp T3 (1 - pi^-(k-1)/k), the spouting velocity
  c0 = sqrt(2 dh_s), an efficiency parabola in the blade speed ratio u / c0 (peak eta_max at
  sigma_opt, zero at 0 and 2 sigma_opt) and the torque eta mdot dh_s / omega;
* compressor: an absorbed torque k_c omega^2 (fan law).

The FMU integrates I_p domega/dt = T_turbine - T_compressor - T_bearings - T_rubs with its own
bearing films; the master reads the speed at each communication point and sets both torques,
held over the step. `spool_up_without_losses` integrates the same balance without bearings, the
reference for what the bearings cost in spool-up time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from scipy.optimize import brentq

RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


@dataclass(frozen=True)
class ExhaustState:
    mass_flow: float  # kg/s
    inlet_temperature: float  # K
    expansion_ratio: float  # total-to-static, > 1


@dataclass(frozen=True)
class EngineLoadStep:
    """Part load until `step_time`, then the exhaust approaches full load with `manifold_lag`."""

    part_load: ExhaustState = ExhaustState(0.042, 800.0, 1.25)
    full_load: ExhaustState = ExhaustState(0.100, 1050.0, 1.8)
    step_time: float = 0.3  # s
    manifold_lag: float = 0.1  # s

    def exhaust(self, t: float) -> ExhaustState:
        if t <= self.step_time:
            return self.part_load
        w = 1.0 - math.exp(-(t - self.step_time) / self.manifold_lag)
        a, b = self.part_load, self.full_load
        return ExhaustState(
            a.mass_flow + w * (b.mass_flow - a.mass_flow),
            a.inlet_temperature + w * (b.inlet_temperature - a.inlet_temperature),
            a.expansion_ratio + w * (b.expansion_ratio - a.expansion_ratio),
        )


@dataclass(frozen=True)
class Turbine:
    tip_radius: float = 0.025  # m
    peak_efficiency: float = 0.70
    optimal_speed_ratio: float = 0.70  # u / c0 at the peak
    cp: float = 1150.0  # J/(kg K), exhaust gas
    kappa: float = 1.33

    def isentropic_drop(self, gas: ExhaustState) -> float:
        """dh_s [J/kg] over the expansion ratio."""
        exponent = (self.kappa - 1.0) / self.kappa
        return self.cp * gas.inlet_temperature * (1.0 - gas.expansion_ratio ** (-exponent))

    def efficiency(self, speed: float, gas: ExhaustState) -> float:
        c0 = math.sqrt(2.0 * self.isentropic_drop(gas))
        sigma = speed * self.tip_radius / c0
        x = (sigma - self.optimal_speed_ratio) / self.optimal_speed_ratio
        return max(0.0, self.peak_efficiency * (1.0 - x * x))

    def torque(self, speed: float, gas: ExhaustState) -> float:
        """Torque on the shaft [N m] at `speed` [rad/s] > 0."""
        power = self.efficiency(speed, gas) * gas.mass_flow * self.isentropic_drop(gas)
        return power / speed


@dataclass(frozen=True)
class Compressor:
    torque_coefficient: float = 6.5e-9  # N m s^2: T = k omega^2

    def torque(self, speed: float) -> float:
        return self.torque_coefficient * speed * speed


@dataclass(frozen=True)
class MeanValueTurbo:
    engine: EngineLoadStep = field(default_factory=EngineLoadStep)
    turbine: Turbine = field(default_factory=Turbine)
    compressor: Compressor = field(default_factory=Compressor)

    def torques(self, t: float, speed: float) -> tuple[float, float]:
        """(turbine torque, compressor torque) [N m] at time t and shaft speed [rad/s]."""
        return self.turbine.torque(speed, self.engine.exhaust(t)), self.compressor.torque(speed)

    def balanced_speed(self, gas: ExhaustState, loss: float = 0.0) -> float:
        """Speed [rad/s] at which the turbine drives the compressor plus a constant loss torque."""
        excess = lambda w: self.turbine.torque(w, gas) - self.compressor.torque(w) - loss  # noqa: E731
        return brentq(excess, 100.0, 4.9e4)


@dataclass
class Trace:
    """A coupled run at the communication points."""

    time: np.ndarray  # s
    speed: np.ndarray  # rad/s
    turbine_torque: np.ndarray  # N m
    compressor_torque: np.ndarray  # N m
    friction_torque: np.ndarray  # N m, both bearings
    friction_power: np.ndarray  # W
    orbit_diameter: np.ndarray  # m, running, at the compressor nut
    whirl_frequency: np.ndarray  # Hz, 0 when no sub-synchronous line
    polar_moment: float  # kg m^2


OUTPUTS = (
    "shaft.running_speed",
    "compressor_bearing.friction_torque",
    "turbine_bearing.friction_torque",
    "total_friction_power",
    "probe[1].orbit_diameter",
    "whirl.frequency",
)


class FreeShaftFmu:
    """One FMU instance in free-shaft mode, stepped by the caller."""

    def __init__(self, fmu_path: Path, parameters: dict[str, float], start_speed: float) -> None:
        md = read_model_description(str(fmu_path))
        self._vr = {v.name: v.valueReference for v in md.modelVariables}
        self._unzipped = extract(str(fmu_path))
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self._unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="turbo-lag",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setBoolean([self._vr["free_shaft"]], [True])
        names = ["shaft.start_speed", *parameters]
        self.fmu.setReal([self._vr[n] for n in names], [start_speed, *parameters.values()])
        self.fmu.exitInitializationMode()
        self.polar_moment = self.read("shaft.polar_moment")[0]

    def read(self, *names: str) -> list[float]:
        return self.fmu.getReal([self._vr[n] for n in names])

    def step(self, t: float, h: float, turbine: float, compressor: float) -> None:
        self.fmu.setReal([self._vr["turbine.torque"], self._vr["compressor.torque"]], [turbine, compressor])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def spool_up(
    fmu_path: Path,
    turbo: MeanValueTurbo,
    start_speed: float,
    duration: float,
    step: float = 1e-3,
    parameters: dict[str, float] | None = None,
) -> Trace:
    """The FMU in free-shaft mode driven by `turbo` (torques from the speed at each point)."""
    sim = FreeShaftFmu(fmu_path, parameters or {}, start_speed)
    n = int(round(duration / step))
    rows = np.empty((n + 1, len(OUTPUTS) + 2))  # time, speed, two torques, the outputs
    try:
        for k in range(n + 1):
            t = k * step
            speed, bearing_c, bearing_t, power, orbit, whirl = sim.read(*OUTPUTS)
            turbine, compressor = turbo.torques(t, speed)
            rows[k] = (t, speed, turbine, compressor, bearing_c + bearing_t, power, orbit, whirl)
            if k < n:
                sim.step(t, step, turbine, compressor)
    finally:
        sim.close()
    return Trace(
        time=rows[:, 0],
        speed=rows[:, 1],
        turbine_torque=rows[:, 2],
        compressor_torque=rows[:, 3],
        friction_torque=rows[:, 4],
        friction_power=rows[:, 5],
        orbit_diameter=rows[:, 6],
        whirl_frequency=rows[:, 7],
        polar_moment=sim.polar_moment,
    )


def spool_up_without_losses(
    turbo: MeanValueTurbo, polar_moment: float, start_speed: float, duration: float, step: float = 1e-4
) -> tuple[np.ndarray, np.ndarray]:
    """(time, speed) of I_p domega/dt = T_turbine - T_compressor by classical Runge-Kutta."""

    def rate(t: float, w: float) -> float:
        tt, tc = turbo.torques(t, w)
        return (tt - tc) / polar_moment

    n = int(round(duration / step))
    t = np.arange(n + 1) * step
    w = np.empty(n + 1)
    w[0] = start_speed
    for k in range(n):
        tk, wk = t[k], w[k]
        k1 = rate(tk, wk)
        k2 = rate(tk + step / 2, wk + step / 2 * k1)
        k3 = rate(tk + step / 2, wk + step / 2 * k2)
        k4 = rate(tk + step, wk + step * k3)
        w[k + 1] = wk + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return t, w


def time_to_speed(time: np.ndarray, speed: np.ndarray, target: float, after: float) -> float:
    """Time from `after` [s] to the first point after it at which the speed reaches `target`
    (linear interpolation between points); NaN if it never does."""
    idx = np.nonzero((time > after) & (speed >= target))[0]
    if len(idx) == 0:
        return math.nan
    k = idx[0]
    if time[k - 1] <= after or speed[k - 1] >= target:
        return time[k] - after
    w0, w1 = speed[k - 1], speed[k]
    return time[k - 1] + (target - w0) / (w1 - w0) * (time[k] - time[k - 1]) - after


def time_to_fraction(time: np.ndarray, speed: np.ndarray, fraction: float, after: float) -> float:
    """Time from `after` [s] to `fraction` of the run's final speed."""
    return time_to_speed(time, speed, fraction * speed[-1], after)

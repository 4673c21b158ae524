//! Inputs that follow straight lines over an interval (the FMU's input derivatives, a CLI ramp):
//! the shaft speed ramps inside the integration (speed-change terms included) and is held at
//! its range's bound once the line leaves the range; the oil inputs, parameters of the film
//! model, are applied piecewise constant at the midpoints of pieces no longer than the
//! integrator's step limit (second order in the piece length).

use super::simulator::{SimError, Simulator};

/// An input along `value + slope (t - t0)` from the simulator's current time t0, clamped to
/// [min, max].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputLine {
    pub value: f64,
    /// [unit/s]; 0 holds the value.
    pub slope: f64,
    pub min: f64,
    pub max: f64,
}

impl InputLine {
    /// The value at time offset `dt` [s] from the line's start, clamped to its range.
    pub fn at(&self, dt: f64) -> f64 {
        (self.value + self.slope * dt).clamp(self.min, self.max)
    }
}

/// The three inputs of a run: shaft speed [rad/s], oil supply temperature [K], viscosity scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputLines {
    pub shaft_speed: InputLine,
    pub oil_supply_temperature: InputLine,
    pub viscosity_scale: InputLine,
}

/// Where `Simulator::advance_inputs_to` left the inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputsReached {
    /// The inputs at the end of the interval (along their lines, clamped).
    pub shaft_speed: f64,
    pub oil_supply_temperature: f64,
    pub viscosity_scale: f64,
    /// First time the shaft speed line was held at a bound of its range, if it was.
    pub speed_held_from: Option<f64>,
    /// False when the interval was shorter than `Simulator::time_resolution` and nothing was
    /// integrated (the inputs then stay where they were).
    pub integrated: bool,
}

impl Simulator {
    /// Integrate to `target` with the inputs following `lines` from the current time.
    /// `max_step(w)` is the longest integrator step when the shaft speed peaks at `w` over the
    /// interval; `on_step` sees every accepted step (see `advance_to_observed`). An interval
    /// shorter than `time_resolution()` (a master's rounding) is not integrated: the caller's
    /// clock moves on and the interval is covered by the next longer call. The oil inputs end at
    /// their values at `target`.
    pub fn advance_inputs_to(
        &mut self,
        target: f64,
        lines: &InputLines,
        max_step: &dyn Fn(f64) -> f64,
        on_step: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<InputsReached, SimError> {
        let t0 = self.time();
        let target = target.max(t0);
        let speed = lines.shaft_speed;
        let (supply, scale) = (lines.oil_supply_temperature, lines.viscosity_scale);
        if target - t0 < self.time_resolution() {
            return Ok(InputsReached {
                shaft_speed: speed.value,
                oil_supply_temperature: supply.value,
                viscosity_scale: scale.value,
                speed_held_from: None,
                integrated: false,
            });
        }
        let speed_end = speed.at(target - t0);
        let supply_end = supply.at(target - t0);
        let scale_end = scale.at(target - t0);
        let oil_ramps = supply.slope != 0.0 || scale.slope != 0.0;
        let knot = max_step(speed.value.max(speed_end));
        // Ramping oil inputs: pieces of at most one step limit; else the whole interval is one
        // integration.
        let pieces = if oil_ramps {
            (((target - t0) / knot) * (1.0 - 1e-9)).ceil().max(1.0) as u64
        } else {
            1
        };
        let mut held_from: Option<f64> = None;
        if !oil_ramps {
            self.set_oil(supply.value, scale.value)?;
        }
        self.set_shaft_speed(speed.value)?;
        for j in 1..=pieces {
            let a = self.time();
            let b = if j == pieces {
                target
            } else {
                t0 + (target - t0) * (j as f64 / pieces as f64)
            };
            if oil_ramps {
                let mid = 0.5 * (a + b) - t0;
                self.set_oil(supply.at(mid), scale.at(mid))?;
            }
            if speed.slope == 0.0 {
                self.advance_to_observed(b, knot, on_step)?;
                continue;
            }
            // The line starts inside the range, so it leaves it at most once: ramp to the
            // crossing, hold at the bound after it.
            let line_b = speed.value + speed.slope * (b - t0);
            if (speed.min..=speed.max).contains(&line_b) {
                let end = if j == pieces { speed_end } else { line_b };
                self.advance_ramp_to_observed(b, end, knot, on_step)?;
            } else {
                let bound = if line_b < speed.min {
                    speed.min
                } else {
                    speed.max
                };
                let crossing = t0 + (bound - speed.value) / speed.slope;
                if crossing > a && crossing < b {
                    self.advance_ramp_to_observed(crossing, bound, knot, on_step)?;
                    held_from.get_or_insert(crossing);
                } else {
                    self.set_shaft_speed(bound)?;
                    held_from.get_or_insert(a);
                }
                self.advance_to_observed(b, knot, on_step)?;
            }
        }
        if oil_ramps {
            self.set_oil(supply_end, scale_end)?;
        }
        let rate = if held_from.is_some() {
            0.0
        } else {
            speed.slope
        };
        self.state_mut().shaft = super::ShaftBalance {
            acceleration: rate,
            ..Default::default()
        };
        Ok(InputsReached {
            shaft_speed: speed_end,
            oil_supply_temperature: supply_end,
            viscosity_scale: scale_end,
            speed_held_from: held_from,
            integrated: true,
        })
    }
}

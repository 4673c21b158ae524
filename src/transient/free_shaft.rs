//! Free-shaft mode: the shaft speed follows the spin torque balance
//!
//!   I_p dOmega/dt = T_turbine - T_compressor - T_bearings - T_rubs,
//!
//! with I_p the rotor's full polar moment (`RotorBearingSystem::polar_moment`), T_bearings the
//! films' drag on the journals (`RotorBearingSystem::spin_loss_torque`: the floating bushes'
//! inner films, the rings spinning as configured) and T_rubs the rubs' friction torques.
//!
//! Integration. The interval is cut into pieces no longer than the integrator's step limit
//! (0.1 ms or 1/12 revolution for the FMU). Over a piece [a, b] the rotor runs on the exact speed
//! ramp from Omega(a) to Omega(b) (`advance_ramp_to_observed`: the speed-change terms of the
//! unbalance and of the gyroscopic forces included), with
//!
//!   Omega(b) = Omega(a) + p + (integral of T_drive over [a, b] - (b - a) T_loss(a)) / I_p,
//!
//! T_drive = T_turbine - T_compressor (exact for straight input lines) and T_loss(a) the loss
//! torque at the piece's start. After the piece the loss integral is taken as the trapezoid
//! (b - a) (T_loss(a) + T_loss(b)) / 2, and the difference to the predicted one is kept as the
//! pending speed p = (b - a) (T_loss(a) - T_loss(b)) / (2 I_p), given to the next piece: the
//! angular momentum I_p (Omega + p) follows the trapezoidal rule exactly, the speed lags it by
//! p (of the order of 1e-3 rad/s on the reference turbo). `ShaftBalance` (part of `SimState`)
//! carries p, so saved states continue bit for bit.

use super::inputs::InputLine;
use super::simulator::{SimError, Simulator, MAX_SHAFT_SPEED};
use serde::{Deserialize, Serialize};

/// The shaft's spin balance at the simulator's time.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ShaftBalance {
    /// dOmega/dt [rad/s^2]: in free-shaft mode (T_drive - T_loss) / I_p at the current state;
    /// with a prescribed speed the rate of its line over the last interval (0 when held).
    pub acceleration: f64,
    /// T_turbine - T_compressor at the current time [N m] (0 with a prescribed speed).
    pub drive_torque: f64,
    /// Free-shaft mode: speed not yet given to the rotor's ramp [rad/s] (see the module notes).
    pub pending_speed: f64,
}

/// The inputs of a free-shaft interval, each a straight line from the simulator's time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeShaftLines {
    /// Torque of the turbine on the shaft, driving [N m].
    pub turbine_torque: InputLine,
    /// Torque the compressor takes from the shaft, braking [N m].
    pub compressor_torque: InputLine,
    pub oil_supply_temperature: InputLine,
    pub viscosity_scale: InputLine,
}

/// Where `Simulator::advance_free_to` left the inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeShaftReached {
    pub turbine_torque: f64,
    pub compressor_torque: f64,
    pub oil_supply_temperature: f64,
    pub viscosity_scale: f64,
    /// False when the interval was shorter than `Simulator::time_resolution` (nothing done).
    pub integrated: bool,
}

impl Simulator {
    /// Integrate to `target` in free-shaft mode: the shaft speed starts at the current speed
    /// (`set_shaft_speed`) and follows the torque balance with the torques along `lines`
    /// (see the module notes). `max_step(w)` is the longest piece and integrator step at speed
    /// w; `on_step` sees every accepted step. A speed that leaves (0, MAX_SHAFT_SPEED] or is not
    /// finite ends the call with `SimError::SpeedOutOfRange` (the state is that of the last
    /// piece inside the range). The oil inputs are set at the midpoints of the pieces while
    /// they ramp. Allocates nothing on success.
    pub fn advance_free_to(
        &mut self,
        target: f64,
        lines: &FreeShaftLines,
        max_step: &dyn Fn(f64) -> f64,
        on_step: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<FreeShaftReached, SimError> {
        let t0 = self.time();
        let target = target.max(t0);
        let (tt, tc) = (lines.turbine_torque, lines.compressor_torque);
        let (supply, scale) = (lines.oil_supply_temperature, lines.viscosity_scale);
        for (field, line) in [
            ("turbine torque", tt),
            ("compressor torque", tc),
            (
                "turbine torque derivative",
                InputLine {
                    value: tt.slope,
                    ..tt
                },
            ),
            (
                "compressor torque derivative",
                InputLine {
                    value: tc.slope,
                    ..tc
                },
            ),
        ] {
            if !line.value.is_finite() {
                return Err(SimError::InvalidInput {
                    field: field.into(),
                    value: line.value,
                    expected: "a finite value in N m (N m/s for a derivative)".into(),
                });
            }
        }
        if target - t0 < self.time_resolution() {
            return Ok(FreeShaftReached {
                turbine_torque: tt.value,
                compressor_torque: tc.value,
                oil_supply_temperature: supply.value,
                viscosity_scale: scale.value,
                integrated: false,
            });
        }
        let ip = self.system().polar_moment();
        if !(ip.is_finite() && ip > 0.0) {
            return Err(SimError::Model(format!(
                "free shaft: the rotor's polar moment of inertia is {ip} kg m^2; it must be > 0"
            )));
        }
        let oil_ramps = supply.slope != 0.0 || scale.slope != 0.0;
        if !oil_ramps {
            self.set_oil(supply.value, scale.value)?;
        }
        let drive = |dt: f64| tt.at(dt) - tc.at(dt);
        let mut loss_a = self.spin_loss(self.time())?;
        loop {
            let a = self.time();
            let left = target - a;
            if left <= 0.0 {
                break;
            }
            let omega_a = self.state().shaft_speed;
            let knot = max_step(omega_a);
            let pieces = ((left / knot) * (1.0 - 1e-9)).ceil().max(1.0);
            let b = if pieces <= 1.0 {
                target
            } else {
                a + left / pieces
            };
            let h = b - a;
            if oil_ramps {
                let mid = 0.5 * (a + b) - t0;
                self.set_oil(supply.at(mid), scale.at(mid))?;
            }
            let (da, db) = (drive(a - t0), drive(b - t0));
            let pending = self.state().shaft.pending_speed;
            let omega_b = omega_a + pending + h * (0.5 * (da + db) - loss_a) / ip;
            if !(omega_b.is_finite() && omega_b > 0.0 && omega_b <= MAX_SHAFT_SPEED) {
                return Err(SimError::SpeedOutOfRange {
                    time: b,
                    speed: omega_b,
                    max: MAX_SHAFT_SPEED,
                    reason: format!(
                        "from {omega_a} rad/s at t = {a} s with drive torque {da} N m and loss torque {loss_a} N m, polar moment {ip} kg m^2"
                    ),
                });
            }
            self.advance_ramp_to_observed(b, omega_b, knot, on_step)?;
            let loss_b = self.spin_loss(b)?;
            let st = self.state_mut();
            st.shaft.pending_speed = h * (loss_a - loss_b) / (2.0 * ip);
            st.shaft.drive_torque = db;
            st.shaft.acceleration = (db - loss_b) / ip;
            loss_a = loss_b;
        }
        if oil_ramps {
            self.set_oil(supply.at(target - t0), scale.at(target - t0))?;
        }
        Ok(FreeShaftReached {
            turbine_torque: tt.at(target - t0),
            compressor_torque: tc.at(target - t0),
            oil_supply_temperature: supply.at(target - t0),
            viscosity_scale: scale.at(target - t0),
            integrated: true,
        })
    }

    /// The loss torque T_bearings + T_rubs at the current state (time `t` = the current time).
    fn spin_loss(&self, t: f64) -> Result<f64, SimError> {
        Ok(self.system().spin_loss_torque(t, &self.state().y)?.total())
    }

    /// The net spin torque on the rotor, I_p dOmega/dt [N m] (`ShaftBalance::acceleration`).
    pub fn net_torque(&self) -> f64 {
        self.system().polar_moment() * self.state().shaft.acceleration
    }
}

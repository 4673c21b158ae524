//! Error-controlled explicit Runge-Kutta integrator: Dormand-Prince 5(4) with FSAL and a PI
//! step-size controller.
//!
//! The integrator owns its scratch (allocated once); `advance` allocates nothing. It lands exactly
//! on the requested end time by shortening the last step, and remembers the step size the
//! controller proposed before that shortening, so a continuation is independent of where the
//! communication points fall (up to the forced landings themselves).

use serde::{Deserialize, Serialize};

/// A first-order ODE y' = f(t, y).
pub trait OdeSystem {
    /// Why f(t, y) cannot be evaluated; the integrator passes it on as the source of its error.
    type Error: std::error::Error + Send + Sync + 'static;
    fn dim(&self) -> usize;
    /// Evaluate f(t, y) into `dy`. An error aborts the integration (non-finite state, contact...).
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error>;
    /// Write the Jacobian df/dy at (t, y) row-major into `jac` (dim x dim) and return true, or
    /// return false to let an implicit integrator use finite differences.
    fn jacobian(&mut self, _t: f64, _y: &[f64], _jac: &mut [f64]) -> Result<bool, Self::Error> {
        Ok(false)
    }
    /// Number nq of leading states q whose derivative is exactly the next nq states (q' = v), as
    /// in every mechanical system; lets an implicit integrator eliminate q from its linear
    /// systems. Only used together with an analytic `jacobian`.
    fn second_order_states(&self) -> usize {
        0
    }
    /// Write the explicit time derivative df/dt at (t, y), given f = f(t, y), into `dfdt` and
    /// return true; false (the default) for an autonomous system. Rosenbrock methods need it
    /// for their order when f depends on t (a speed ramp).
    fn time_derivative(
        &mut self,
        _t: f64,
        _y: &[f64],
        _f: &[f64],
        _dfdt: &mut [f64],
    ) -> Result<bool, Self::Error> {
        Ok(false)
    }
    /// Structured iteration matrices (optional): a system that knows the structure of its
    /// Jacobian can factor and solve W = I - hd J itself, which an implicit integrator then
    /// prefers to its dense LU. `structured_jacobian` evaluates what the system needs of J at
    /// (t, y) and returns false when it cannot take this point (the integrator then uses
    /// `jacobian`); after a true, `structured_factor(hd)` prepares W (false when singular) and
    /// `structured_solve` overwrites b with W^-1 b. The system may solve with a slightly
    /// approximate W (hd within 1e-7, a gyroscopic term within 1e-3: harmless to W-methods and
    /// far below the error of Rosenbrock methods), but its answers must depend only on
    /// (t, y, hd), never on history.
    /// f(t, y) where the integrator will most likely ask for the Jacobian next (the start of
    /// the next step): a system may evaluate parts of it alongside. Same result as `rhs`.
    fn rhs_preparing_jacobian(
        &mut self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
    ) -> Result<(), Self::Error> {
        self.rhs(t, y, dy)
    }
    fn structured_jacobian(&mut self, _t: f64, _y: &[f64]) -> Result<bool, Self::Error> {
        Ok(false)
    }
    fn structured_factor(&mut self, _hd: f64) -> bool {
        false
    }
    fn structured_solve(&mut self, _b: &mut [f64]) {}
    /// Structural role of state i in the Jacobian, which lets an implicit integrator eliminate
    /// trivial rows from its linear systems. Only used together with an analytic `jacobian`;
    /// the default derives it from `second_order_states`.
    /// Longest step an error-controlled implicit integrator may take on this system [s]
    /// (infinity by default): for systems whose embedded error estimate is known to under-report
    /// the error of long steps.
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }
    /// Weight of state i in the error norm of the error-controlled Rosenbrock integrators
    /// (1 by default): a weight w makes the controller hold that state's local error to 1/w of
    /// its tolerance, for a state whose errors matter more than its tolerance says (read once per
    /// integrator, at its first `advance`).
    fn error_weight(&self, _i: usize) -> f64 {
        1.0
    }
    fn state_kind(&self, i: usize) -> StateKind {
        let nq = self.second_order_states();
        if i < nq && 2 * nq <= self.dim() {
            StateKind::Position { velocity: nq + i }
        } else {
            StateKind::General
        }
    }
}

/// How a state's derivative depends on the state (see `OdeSystem::state_kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateKind {
    /// Anything.
    General,
    /// Its derivative is exactly the state `velocity` (x' = v): its Jacobian row is a unit row.
    Position { velocity: usize },
    /// Its derivative depends on no state (a clock such as the rotor angle): a zero Jacobian row.
    Clock,
}

/// Controller memory that must survive a snapshot for an identical continuation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepControl {
    /// Next step size to try [s] (0 = choose automatically).
    pub h: f64,
    /// Error norm of the last accepted step (PI controller memory).
    pub err_prev: f64,
    /// Accepted and rejected steps since construction.
    pub accepted: u64,
    pub rejected: u64,
}

impl Default for StepControl {
    fn default() -> Self {
        StepControl {
            h: 0.0,
            err_prev: 1e-4,
            accepted: 0,
            rejected: 0,
        }
    }
}

/// Why an integration stopped.
#[derive(Debug, Clone)]
pub enum IntegrationError {
    /// The system could not evaluate f(t, y) (or its Jacobian) at time t; `source` says why.
    Rhs {
        t: f64,
        source: std::sync::Arc<dyn std::error::Error + Send + Sync>,
    },
    /// The implicit integrator's iteration matrix I - h gamma J is singular at time t.
    SingularIterationMatrix {
        t: f64,
    },
    StepSizeUnderflow {
        t: f64,
        h: f64,
    },
    TooManySteps {
        t: f64,
        steps: u64,
    },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::Rhs { t, source } => write!(f, "at t = {t:.9} s: {source}"),
            IntegrationError::SingularIterationMatrix { t } => {
                write!(
                    f,
                    "at t = {t:.9} s: the Rosenbrock iteration matrix is singular"
                )
            }
            IntegrationError::StepSizeUnderflow { t, h } => {
                write!(f, "step size fell to {h:.3e} s at t = {t:.9} s (the system is too stiff or singular there)")
            }
            IntegrationError::TooManySteps { t, steps } => {
                write!(
                    f,
                    "gave up after {steps} steps at t = {t:.9} s; shorten the communication step"
                )
            }
        }
    }
}

impl std::error::Error for IntegrationError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            IntegrationError::Rhs { source, .. } => Some(source.as_ref()),
            _ => None,
        }
    }
}

impl IntegrationError {
    /// The system failed to evaluate at time t.
    pub fn rhs<E: std::error::Error + Send + Sync + 'static>(t: f64, source: E) -> Self {
        IntegrationError::Rhs {
            t,
            source: std::sync::Arc::new(source),
        }
    }
}

/// Dormand-Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Error coefficients b - b_hat.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

pub struct DormandPrince {
    k: [Vec<f64>; 7],
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: Vec<f64>,
    /// Upper bound of the step [s].
    pub h_max: f64,
    /// Steps allowed per `advance` call.
    pub max_steps: u64,
    fsal_valid: bool,
}

impl DormandPrince {
    pub fn new(dim: usize, rtol: f64, atol: Vec<f64>, h_max: f64) -> Self {
        assert_eq!(
            atol.len(),
            dim,
            "atol length must equal the system dimension"
        );
        DormandPrince {
            k: std::array::from_fn(|_| vec![0.0; dim]),
            y_stage: vec![0.0; dim],
            y_new: vec![0.0; dim],
            rtol,
            atol,
            h_max,
            max_steps: 5_000_000,
            fsal_valid: false,
        }
    }

    /// Forget the cached derivative (call when the right-hand side changed, e.g. a new input).
    pub fn invalidate(&mut self) {
        self.fsal_valid = false;
    }

    fn error_norm(&self, y: &[f64], h: f64) -> f64 {
        let mut sum = 0.0;
        let n = y.len();
        for i in 0..n {
            let e = h
                * (E1 * self.k[0][i]
                    + E3 * self.k[2][i]
                    + E4 * self.k[3][i]
                    + E5 * self.k[4][i]
                    + E6 * self.k[5][i]
                    + E7 * self.k[6][i]);
            let sc = self.atol[i] + self.rtol * y[i].abs().max(self.y_new[i].abs());
            let r = e / sc;
            sum += r * r;
        }
        (sum / n as f64).sqrt()
    }

    fn initial_step(&self, y: &[f64], t_span: f64) -> f64 {
        // Hairer's heuristic from the first derivative only: h ~ 0.01 * |y| / |f|.
        let n = y.len();
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..n {
            let sc = self.atol[i] + self.rtol * y[i].abs();
            d0 += (y[i] / sc).powi(2);
            d1 += (self.k[0][i] / sc).powi(2);
        }
        let (d0, d1) = ((d0 / n as f64).sqrt(), (d1 / n as f64).sqrt());
        let h = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h.min(self.h_max).min(t_span.max(f64::MIN_POSITIVE))
    }

    /// Integrate from `*t` to `t_end`, updating `y`, `*t` and `ctl`. Lands exactly on `t_end`.
    pub fn advance<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        ctl: &mut StepControl,
    ) -> Result<(), IntegrationError> {
        self.advance_observed(sys, t, y, t_end, ctl, |_, _| {})
    }

    /// `advance`, calling `on_step(t, y)` after every accepted step with the state at its end.
    pub fn advance_observed<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        ctl: &mut StepControl,
        mut on_step: impl FnMut(f64, &[f64]),
    ) -> Result<(), IntegrationError> {
        let n = y.len();
        if t_end <= *t {
            return Ok(());
        }
        if !self.fsal_valid {
            sys.rhs(*t, y, &mut self.k[0])
                .map_err(|e| IntegrationError::rhs(*t, e))?;
            self.fsal_valid = true;
        }
        if ctl.h <= 0.0 || !ctl.h.is_finite() {
            ctl.h = self.initial_step(y, t_end - *t);
        }
        let mut steps = 0u64;
        let end_tol = 1e-12 * t_end.abs().max(1e-3);
        while *t < t_end {
            steps += 1;
            if steps > self.max_steps {
                return Err(IntegrationError::TooManySteps {
                    t: *t,
                    steps: steps - 1,
                });
            }
            let proposed = ctl.h.min(self.h_max);
            let remaining = t_end - *t;
            // Land exactly on t_end; absorb a tiny remainder instead of taking a micro step.
            let last = proposed >= remaining - end_tol;
            let h = if last { remaining } else { proposed };
            if h < 1e-14 * t.abs().max(1.0) {
                return Err(IntegrationError::StepSizeUnderflow { t: *t, h });
            }
            self.stages(sys, *t, y, h)
                .map_err(|e| IntegrationError::rhs(*t, e))?;
            let err = self.error_norm(y, h);
            if err <= 1.0 && err.is_finite() {
                // PI controller (Hairer & Wanner II, beta = 0.04).
                let fac = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.7 / 5.0) * ctl.err_prev.powf(0.04)).clamp(0.2, 5.0)
                };
                ctl.err_prev = err.max(1e-4);
                ctl.accepted += 1;
                *t = if last { t_end } else { *t + h };
                y.copy_from_slice(&self.y_new[..n]);
                self.k.swap(0, 6);
                // A forced landing keeps the controller's own proposal for the next step.
                ctl.h = if last {
                    proposed.max(h * fac).min(proposed * 5.0)
                } else {
                    h * fac
                };
                on_step(*t, y);
            } else {
                ctl.rejected += 1;
                let fac = if err.is_finite() {
                    (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
                } else {
                    0.1
                };
                ctl.h = h * fac;
            }
        }
        Ok(())
    }

    fn stages<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<(), S::Error> {
        let n = y.len();
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        let ys = &mut self.y_stage;
        for i in 0..n {
            ys[i] = y[i] + h * A21 * k1[i];
        }
        sys.rhs(t + C2 * h, ys, k2)?;
        for i in 0..n {
            ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        sys.rhs(t + C3 * h, ys, k3)?;
        for i in 0..n {
            ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        sys.rhs(t + C4 * h, ys, k4)?;
        for i in 0..n {
            ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        sys.rhs(t + C5 * h, ys, k5)?;
        for i in 0..n {
            ys[i] =
                y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        sys.rhs(t + h, ys, k6)?;
        let yn = &mut self.y_new;
        for i in 0..n {
            yn[i] = y[i] + h * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i]);
        }
        sys.rhs(t + h, yn, k7)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Damped oscillator x'' + 2 zeta w x' + w^2 x = 0 with a closed-form solution.
    struct Oscillator {
        w: f64,
        zeta: f64,
    }
    impl OdeSystem for Oscillator {
        type Error = std::io::Error;
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
            dy[0] = y[1];
            dy[1] = -2.0 * self.zeta * self.w * y[1] - self.w * self.w * y[0];
            Ok(())
        }
    }

    fn exact(w: f64, zeta: f64, t: f64) -> f64 {
        let wd = w * (1.0 - zeta * zeta).sqrt();
        (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
    }

    #[test]
    fn oscillator_matches_closed_form_and_converges_with_tolerance() {
        let mut errors = vec![];
        for rtol in [1e-5, 1e-7, 1e-9] {
            let mut sys = Oscillator {
                w: 50.0,
                zeta: 0.05,
            };
            let mut dp = DormandPrince::new(2, rtol, vec![rtol * 1e-3; 2], 1.0);
            let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0], StepControl::default());
            // Many communication points, one not commensurate with the others.
            for k in 1..=37 {
                dp.advance(&mut sys, &mut t, &mut y, k as f64 * 0.027, &mut ctl)
                    .unwrap();
                assert_eq!(
                    t,
                    k as f64 * 0.027,
                    "lands exactly on the communication point"
                );
            }
            errors.push((y[0] - exact(50.0, 0.05, t)).abs());
        }
        assert!(errors[0] < 1e-4, "{errors:?}");
        assert!(
            errors[1] < errors[0] / 10.0 && errors[2] < errors[1] / 10.0,
            "{errors:?}"
        );
    }

    #[test]
    fn snapshot_continuation_is_bitwise_identical() {
        let mut sys = Oscillator {
            w: 80.0,
            zeta: 0.01,
        };
        let mut dp = DormandPrince::new(2, 1e-8, vec![1e-12; 2], 1.0);
        let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0], StepControl::default());
        dp.advance(&mut sys, &mut t, &mut y, 0.1, &mut ctl).unwrap();
        let snap = (t, y, ctl);
        dp.advance(&mut sys, &mut t, &mut y, 0.2, &mut ctl).unwrap();
        let mut dp2 = DormandPrince::new(2, 1e-8, vec![1e-12; 2], 1.0);
        let (mut t2, mut y2, mut ctl2) = snap;
        dp2.advance(&mut sys, &mut t2, &mut y2, 0.2, &mut ctl2)
            .unwrap();
        assert_eq!((t, y), (t2, y2));
    }

    #[test]
    fn rhs_errors_and_step_limits_are_reported() {
        struct Failing;
        impl OdeSystem for Failing {
            type Error = std::io::Error;
            fn dim(&self) -> usize {
                1
            }
            fn rhs(&mut self, t: f64, _y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
                if t > 0.5 {
                    return Err(std::io::Error::other("contact"));
                }
                dy[0] = 1.0;
                Ok(())
            }
        }
        let mut dp = DormandPrince::new(1, 1e-6, vec![1e-9], 0.01);
        let (mut t, mut y, mut ctl) = (0.0, [0.0], StepControl::default());
        let e = dp
            .advance(&mut Failing, &mut t, &mut y, 1.0, &mut ctl)
            .unwrap_err();
        assert!(matches!(e, IntegrationError::Rhs { .. }), "{e:?}");
        let mut dp = DormandPrince::new(2, 1e-6, vec![1e-9; 2], 1e-3);
        dp.max_steps = 10;
        let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0], StepControl::default());
        let e = dp
            .advance(
                &mut Oscillator { w: 1.0, zeta: 0.0 },
                &mut t,
                &mut y,
                1.0,
                &mut ctl,
            )
            .unwrap_err();
        assert!(matches!(e, IntegrationError::TooManySteps { .. }), "{e:?}");
    }
}

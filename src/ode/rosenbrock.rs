//! Linearly implicit Rosenbrock integrators for the stiff film/ring dynamics.
//!
//! Two methods share the linear algebra:
//! * `Method::W23`: the L-stable Rosenbrock-W pair of order 2(3) by Shampine & Reichelt (the
//!   ode23s scheme). Being a W-method it stays second order with an approximate Jacobian, so one
//!   Jacobian may serve several steps (`jacobian_reuse`).
//! * `Method::Ros4`: the four-stage, fourth-order A-stable Rosenbrock method of Kaps & Rentrop
//!   with Shampine's (1982) parameter set and its embedded third-order error estimate. Four
//!   linear solves but only three right-hand sides per step; it needs the exact Jacobian at the
//!   start of every step. The turbo's steps are limited by the accuracy of the whirl orbit
//!   (about 30 steps per revolution at second order), so the fourth order pays for itself.
//!
//! The iteration matrix W = I - h gamma J is factored on a reduced set of unknowns: states whose
//! derivative is exactly another state (positions, x' = v) or depends on no state (the rotor
//! angle) are eliminated by substitution (`OdeSystem::state_kind`), which halves the LU work of
//! the mechanical system. Steps inside an interval are equalised so the landing on `t_end` needs
//! no extra factorisation. All scratch is allocated once.
//!
//! Starting every call from a fresh Jacobian keeps a restored snapshot bit-for-bit identical to
//! the uninterrupted run: the only memory carried between calls is `StepControl`.

use super::integrator::{IntegrationError, OdeSystem, StateKind, StepControl};

/// W23: d = 1 / (2 + sqrt 2).
const D: f64 = 0.292_893_218_813_452_5;
/// W23: e32 = 6 + sqrt 2.
const E32: f64 = 7.414_213_562_373_095;

/// Ros4 (Kaps-Rentrop form, Shampine's parameters): gamma, stage weights a_ij, the coupling
/// coefficients c_ij of the stage equations (1/(gamma h) - J) g_i = f(Y_i) + sum_j c_ij g_j / h,
/// solution weights b_i and error weights e_i.
mod ros4 {
    pub const GAMMA: f64 = 0.5;
    pub const A21: f64 = 2.0;
    pub const A31: f64 = 48.0 / 25.0;
    pub const A32: f64 = 6.0 / 25.0;
    pub const C21: f64 = -8.0;
    pub const C31: f64 = 372.0 / 25.0;
    pub const C32: f64 = 12.0 / 5.0;
    pub const C41: f64 = -112.0 / 125.0;
    pub const C42: f64 = -54.0 / 125.0;
    pub const C43: f64 = -2.0 / 5.0;
    pub const B1: f64 = 19.0 / 9.0;
    pub const B2: f64 = 1.0 / 2.0;
    pub const B3: f64 = 25.0 / 108.0;
    pub const B4: f64 = 125.0 / 108.0;
    pub const E1: f64 = 17.0 / 54.0;
    pub const E2: f64 = 7.0 / 36.0;
    pub const E3: f64 = 0.0;
    pub const E4: f64 = 125.0 / 108.0;
    /// Stage times as fractions of h.
    pub const T2: f64 = 1.0;
    pub const T3: f64 = 3.0 / 5.0;
    /// Weights of h df/dt in the four stage equations (non-autonomous systems).
    pub const D1: f64 = 1.0 / 2.0;
    pub const D2: f64 = -3.0 / 2.0;
    pub const D3: f64 = 121.0 / 50.0;
    pub const D4: f64 = 29.0 / 250.0;
}

/// Which Rosenbrock scheme `Rosenbrock` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Rosenbrock-W 2(3), Shampine & Reichelt (ode23s).
    W23,
    /// Rosenbrock 4(3), Kaps & Rentrop with Shampine's parameters.
    Ros4,
}

impl Method {
    fn gamma(self) -> f64 {
        match self {
            Method::W23 => D,
            Method::Ros4 => ros4::GAMMA,
        }
    }
    /// err^(-1 / (order of the error estimate + 1)), the step-size controller's factor before
    /// safety and limits: an inverse cube root by Newton's iteration or two square roots
    /// (`powf` and `cbrt` are library calls that each cost about 1.5 % of a step). Exact
    /// for the controller's range (the factor is clamped to [0.1, 5] after it).
    fn error_factor(self, err: f64) -> f64 {
        match self {
            Method::W23 => crate::numeric::elementary::inverse_cube_root(err),
            Method::Ros4 => 1.0 / err.sqrt().sqrt(),
        }
    }
}

/// Steps per factor of two in the step-size ladder of long intervals (`ladder_floor`).
const LADDER_PER_OCTAVE: f64 = 8.0;

/// The largest 2^(k / LADDER_PER_OCTAVE) not above h (h itself if not positive and finite).
fn ladder_floor(h: f64) -> f64 {
    if !(h > 0.0 && h.is_finite()) {
        return h;
    }
    // The 1e-9 keeps a step already on the ladder on its own rung despite rounding in log2.
    let k = (h.log2() * LADDER_PER_OCTAVE + 1e-9).floor();
    let step = (k / LADDER_PER_OCTAVE).exp2();
    // Then exp2 may land a hair above h.
    if step > h {
        ((k - 1.0) / LADDER_PER_OCTAVE).exp2()
    } else {
        step
    }
}

/// No partner (an eliminated clock state, or a kept unknown without an eliminated position).
const NONE: usize = usize::MAX;

pub struct Rosenbrock {
    n: usize,
    pub method: Method,
    /// Reduction of W: unknowns kept in the LU (`kept`, m of them), and the eliminated states
    /// with their velocity (`NONE` for a clock). `slot[i]` is the position of state i in `kept`.
    structure_ready: bool,
    structure_analytic: bool,
    /// The system solves W itself at the current Jacobian (`OdeSystem::structured_jacobian`).
    structured: bool,
    kept: Vec<usize>,
    eliminated: Vec<(usize, usize)>,
    slot: Vec<usize>,
    /// h gamma of the current factorisation.
    hd: f64,
    /// Row-major Jacobian (n x n) and LU factors of the reduced W (m x m).
    jac: Vec<f64>,
    lu: Vec<f64>,
    piv: Vec<usize>,
    reduced: Vec<f64>,
    /// df/dt at the Jacobian's point (`has_dfdt`: the system is not autonomous there).
    dfdt: Vec<f64>,
    has_dfdt: bool,
    f0: Vec<f64>,
    f1: Vec<f64>,
    f2: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    /// Finite-difference scratch for systems without an analytic Jacobian.
    fd: Vec<f64>,
    pub rtol: f64,
    pub atol: Vec<f64>,
    pub h_max: f64,
    pub max_steps: u64,
    /// Accepted steps one Jacobian may serve (W23 only: Ros4 needs the exact one every step).
    pub jacobian_reuse: u32,
    fsal_valid: bool,
    /// Per-state weights of the error norm (`OdeSystem::error_weight`), read once; `weighted`
    /// when any differs from one.
    weight: Vec<f64>,
    weights_ready: bool,
    weighted: bool,
}

/// Where the Jacobian/W factorisation stands inside one `advance` call.
struct WState {
    jac_valid: bool,
    jac_age: u32,
    /// Step size W is factored for (0 = not factored).
    h: f64,
}

impl Rosenbrock {
    pub fn new(dim: usize, rtol: f64, atol: Vec<f64>, h_max: f64) -> Self {
        Self::with_method(Method::W23, dim, rtol, atol, h_max)
    }

    pub fn with_method(method: Method, dim: usize, rtol: f64, atol: Vec<f64>, h_max: f64) -> Self {
        assert_eq!(
            atol.len(),
            dim,
            "atol length must equal the system dimension"
        );
        let v = || vec![0.0; dim];
        Rosenbrock {
            n: dim,
            method,
            structure_ready: false,
            structure_analytic: false,
            structured: false,
            kept: Vec::with_capacity(dim),
            eliminated: Vec::with_capacity(dim),
            slot: vec![NONE; dim],
            hd: 0.0,
            jac: vec![0.0; dim * dim],
            lu: vec![0.0; dim * dim],
            piv: vec![0; dim],
            reduced: v(),
            dfdt: v(),
            has_dfdt: false,
            f0: v(),
            f1: v(),
            f2: v(),
            k1: v(),
            k2: v(),
            k3: v(),
            k4: v(),
            y_stage: v(),
            y_new: v(),
            fd: v(),
            rtol,
            atol,
            h_max,
            max_steps: 5_000_000,
            jacobian_reuse: 20,
            fsal_valid: false,
            weight: vec![1.0; dim],
            weights_ready: false,
            weighted: false,
        }
    }

    /// Forget the cached derivative (call when the right-hand side changed, e.g. a new input).
    pub fn invalidate(&mut self) {
        self.fsal_valid = false;
    }

    /// Unknowns of the reduced linear systems (for diagnostics and benchmarks).
    pub fn reduced_dimension(&self) -> usize {
        self.kept.len()
    }

    /// Decide once which states are eliminated from W. A position is eliminated only when its
    /// velocity is itself kept, so every substitution is one level deep. No allocation: the
    /// vectors have capacity n.
    fn set_structure<S: OdeSystem>(&mut self, sys: &S, analytic: bool) {
        if self.structure_ready && self.structure_analytic == analytic {
            return;
        }
        let n = self.n;
        self.kept.clear();
        self.eliminated.clear();
        let kind = |i: usize| {
            if analytic {
                sys.state_kind(i)
            } else {
                StateKind::General
            }
        };
        for i in 0..n {
            let keep = match kind(i) {
                StateKind::General => true,
                StateKind::Clock => false,
                StateKind::Position { velocity } => {
                    !(velocity < n && velocity != i && kind(velocity) == StateKind::General)
                }
            };
            if keep {
                self.slot[i] = self.kept.len();
                self.kept.push(i);
            } else {
                self.slot[i] = NONE;
                let partner = match kind(i) {
                    StateKind::Position { velocity } => velocity,
                    _ => NONE,
                };
                self.eliminated.push((i, partner));
            }
        }
        self.structure_ready = true;
        self.structure_analytic = analytic;
    }

    fn jacobian<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64]) -> Result<(), S::Error> {
        self.structured = sys.structured_jacobian(t, y)?;
        if self.structured {
            return Ok(());
        }
        if sys.jacobian(t, y, &mut self.jac)? {
            self.set_structure(sys, true);
            return Ok(());
        }
        self.set_structure(sys, false);
        // Forward differences around (t, y) with f(t, y) = f0.
        let n = self.n;
        self.y_stage.copy_from_slice(y);
        for c in 0..n {
            let dy = 1e-7 * (y[c].abs().max(self.atol[c] / self.rtol.max(1e-300)));
            let dy = if dy > 0.0 { dy } else { 1e-10 };
            self.y_stage[c] = y[c] + dy;
            sys.rhs(t, &self.y_stage, &mut self.fd)?;
            self.y_stage[c] = y[c];
            for r in 0..n {
                self.jac[r * n + c] = (self.fd[r] - self.f0[r]) / dy;
            }
        }
        Ok(())
    }

    /// LU with partial pivoting of the reduced iteration matrix into `lu`/`piv`, for W = I - h
    /// gamma J. An eliminated position p with velocity v has x_p = b_p + h gamma x_v, so its
    /// column folds into v's column; an eliminated clock has x_p = b_p. False when singular.
    fn factor<S: OdeSystem>(&mut self, sys: &mut S, h: f64) -> bool {
        let n = self.n;
        let m = self.kept.len();
        let hd = h * self.method.gamma();
        self.hd = hd;
        if self.structured {
            return sys.structured_factor(hd);
        }
        let a = &mut self.lu[..m * m];
        for (i, &ri) in self.kept.iter().enumerate() {
            let jrow = &self.jac[ri * n..(ri + 1) * n];
            let row = &mut a[i * m..(i + 1) * m];
            for (x, &c) in row.iter_mut().zip(&self.kept) {
                *x = -hd * jrow[c];
            }
            row[i] += 1.0;
            for &(p, v) in &self.eliminated {
                if v != NONE {
                    row[self.slot[v]] -= hd * hd * jrow[p];
                }
            }
        }
        crate::numeric::linalg::lu_factor_in_place(a, m, &mut self.piv[..m])
    }

    /// Solve W x = b in place.
    fn solve<S: OdeSystem>(&mut self, sys: &mut S, b: &mut [f64]) {
        if self.structured {
            sys.structured_solve(b);
            return;
        }
        let n = self.n;
        let m = self.kept.len();
        let hd = self.hd;
        // Reduced right-hand side: b_i + h gamma sum_p J_ip b_p over the eliminated states.
        let x = &mut self.reduced[..m];
        for (xi, &ri) in x.iter_mut().zip(&self.kept) {
            let jrow = &self.jac[ri * n..(ri + 1) * n];
            let mut s = 0.0;
            for &(p, _) in &self.eliminated {
                s += jrow[p] * b[p];
            }
            *xi = b[ri] + hd * s;
        }
        crate::numeric::linalg::lu_solve_in_place(&self.lu[..m * m], m, &self.piv[..m], x);
        for (&xi, &ri) in x.iter().zip(&self.kept) {
            b[ri] = xi;
        }
        // Back-substitute the eliminated states.
        for &(p, v) in &self.eliminated {
            if v != NONE {
                b[p] += hd * b[v];
            }
        }
    }

    /// Solve W x = b for the vector `which` in place (borrow juggling around `solve`).
    fn solve_stage<S: OdeSystem>(&mut self, sys: &mut S, which: Stage) {
        let mut k = std::mem::take(self.stage_mut(which));
        self.solve(sys, &mut k);
        *self.stage_mut(which) = k;
    }

    fn stage_mut(&mut self, which: Stage) -> &mut Vec<f64> {
        match which {
            Stage::K1 => &mut self.k1,
            Stage::K2 => &mut self.k2,
            Stage::K3 => &mut self.k3,
            Stage::K4 => &mut self.k4,
        }
    }

    /// Weighted RMS norm of the error estimate against the tolerances; `err` holds the estimate
    /// on entry (any scratch vector of the step).
    fn error_norm(&self, y: &[f64], err: &[f64]) -> f64 {
        // In lanes of four (they vectorise, and four partial sums do not chain every addition
        // on the previous one), then the remainder.
        let lanes = |a: &[f64], y: &[f64], yn: &[f64], e: &[f64], acc: &mut [f64]| {
            for ((((s, a), y), yn), e) in acc.iter_mut().zip(a).zip(y).zip(yn).zip(e) {
                let r = e / (a + self.rtol * y.abs().max(yn.abs()));
                *s += r * r;
            }
        };
        if self.weighted {
            // Per-state weights (`OdeSystem::error_weight`): the plain loop, only when some
            // weight differs from one.
            let mut sum = 0.0;
            for i in 0..self.n {
                let sc = self.atol[i] + self.rtol * y[i].abs().max(self.y_new[i].abs());
                let r = self.weight[i] * err[i] / sc;
                sum += r * r;
            }
            return (sum / self.n as f64).sqrt();
        }
        let mut acc = [0.0; 4];
        let quads = self.atol.chunks_exact(4).zip(y.chunks_exact(4));
        let quads = quads
            .zip(self.y_new.chunks_exact(4))
            .zip(err.chunks_exact(4));
        for (((a, y), yn), e) in quads {
            lanes(a, y, yn, e, &mut acc);
        }
        let tail = self.atol.len() / 4 * 4;
        let mut rest = [0.0; 4];
        lanes(
            &self.atol[tail..],
            &y[tail..],
            &self.y_new[tail..],
            &err[tail..],
            &mut rest,
        );
        let sum = (acc[0] + acc[1]) + (acc[2] + acc[3]) + (rest[0] + rest[1] + rest[2]);
        (sum / self.n as f64).sqrt()
    }

    /// One step of size h from (t, y) (W factored for h, f0 = f(t, y)); writes y_new and returns
    /// the error norm.
    fn step<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<f64, S::Error> {
        match self.method {
            Method::W23 => self.step_w23(sys, t, y, h),
            Method::Ros4 => self.step_ros4(sys, t, y, h),
        }
    }

    /// W23 step; leaves f(t + h, y_new) in f2 (first same as last).
    fn step_w23<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<f64, S::Error> {
        // (Zipped iterators: the vectors share one length, so no bounds checks in the loops.)
        let hdt = if self.has_dfdt { h * D } else { 0.0 };
        for ((k1, f0), d) in self.k1.iter_mut().zip(&self.f0).zip(&self.dfdt) {
            *k1 = f0 + hdt * d;
        }
        self.solve_stage(sys, Stage::K1);
        for ((ys, yi), k1) in self.y_stage.iter_mut().zip(y).zip(&self.k1) {
            *ys = yi + 0.5 * h * k1;
        }
        sys.rhs(t + 0.5 * h, &self.y_stage, &mut self.f1)?;
        for ((k2, f1), k1) in self.k2.iter_mut().zip(&self.f1).zip(&self.k1) {
            *k2 = f1 - k1;
        }
        self.solve_stage(sys, Stage::K2);
        for (((k2, yn), yi), k1) in self.k2.iter_mut().zip(&mut self.y_new).zip(y).zip(&self.k1) {
            *k2 += k1;
            *yn = yi + h * *k2;
        }
        sys.rhs_preparing_jacobian(t + h, &self.y_new, &mut self.f2)?;
        let stages = self.k3.iter_mut().zip(&self.f2).zip(&self.k2).zip(&self.f1);
        for ((((k3, f2), k2), f1), ((k1, f0), d)) in
            stages.zip(self.k1.iter().zip(&self.f0).zip(&self.dfdt))
        {
            *k3 = f2 - E32 * (k2 - f1) - 2.0 * (k1 - f0) + hdt * d;
        }
        self.solve_stage(sys, Stage::K3);
        // The stage point is free now: it takes the error estimate.
        let mut err = std::mem::take(&mut self.y_stage);
        for (((e, k1), k2), k3) in err.iter_mut().zip(&self.k1).zip(&self.k2).zip(&self.k3) {
            *e = h / 6.0 * (k1 - 2.0 * k2 + k3);
        }
        let norm = self.error_norm(y, &err);
        self.y_stage = err;
        Ok(norm)
    }

    /// Ros4 step with stage increments g_i = h gamma W^-1 (f(Y_i) + sum_j c_ij g_j / h).
    fn step_ros4<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<f64, S::Error> {
        use ros4::*;
        let n = self.n;
        let gh = GAMMA * h;
        let ih = 1.0 / h;
        let ht = if self.has_dfdt { h } else { 0.0 };
        for i in 0..n {
            self.k1[i] = self.f0[i] + ht * D1 * self.dfdt[i];
        }
        self.solve_stage(sys, Stage::K1);
        for i in 0..n {
            self.k1[i] *= gh;
            self.y_stage[i] = y[i] + A21 * self.k1[i];
        }
        sys.rhs(t + T2 * h, &self.y_stage, &mut self.f1)?;
        for i in 0..n {
            self.k2[i] = self.f1[i] + C21 * ih * self.k1[i] + ht * D2 * self.dfdt[i];
        }
        self.solve_stage(sys, Stage::K2);
        for i in 0..n {
            self.k2[i] *= gh;
            self.y_stage[i] = y[i] + A31 * self.k1[i] + A32 * self.k2[i];
        }
        sys.rhs(t + T3 * h, &self.y_stage, &mut self.f2)?;
        for i in 0..n {
            self.k3[i] =
                self.f2[i] + ih * (C31 * self.k1[i] + C32 * self.k2[i]) + ht * D3 * self.dfdt[i];
        }
        self.solve_stage(sys, Stage::K3);
        for i in 0..n {
            self.k3[i] *= gh;
            self.k4[i] = self.f2[i]
                + ih * (C41 * self.k1[i] + C42 * self.k2[i] + C43 * self.k3[i])
                + ht * D4 * self.dfdt[i];
        }
        self.solve_stage(sys, Stage::K4);
        for i in 0..n {
            self.k4[i] *= gh;
            self.y_new[i] =
                y[i] + B1 * self.k1[i] + B2 * self.k2[i] + B3 * self.k3[i] + B4 * self.k4[i];
        }
        let mut err = std::mem::take(&mut self.y_stage);
        for i in 0..n {
            err[i] = E1 * self.k1[i] + E2 * self.k2[i] + E3 * self.k3[i] + E4 * self.k4[i];
        }
        let norm = self.error_norm(y, &err);
        self.y_stage = err;
        Ok(norm)
    }

    /// Take the accepted step: y <- y_new and f0 <- f(t_new, y_new) (carried over by W23,
    /// evaluated lazily by Ros4 at the start of the next step).
    fn accept(&mut self, y: &mut [f64]) {
        y.copy_from_slice(&self.y_new);
        match self.method {
            Method::W23 => std::mem::swap(&mut self.f0, &mut self.f2),
            Method::Ros4 => self.fsal_valid = false,
        }
    }

    fn ensure_f0<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
    ) -> Result<(), IntegrationError> {
        if !self.fsal_valid {
            sys.rhs_preparing_jacobian(t, y, &mut self.f0)
                .map_err(|e| IntegrationError::rhs(t, e))?;
            self.fsal_valid = true;
        }
        Ok(())
    }

    /// Make f0 and W ready for step h at (t, y): a fresh Jacobian when missing or old (every
    /// step for Ros4), a factorisation when h differs from the factored one.
    fn prepare<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        w: &mut WState,
    ) -> Result<(), IntegrationError> {
        self.ensure_f0(sys, t, y)?;
        let reuse = match self.method {
            Method::W23 => self.jacobian_reuse,
            Method::Ros4 => 1,
        };
        if !w.jac_valid || w.jac_age >= reuse {
            self.jacobian(sys, t, y)
                .map_err(|e| IntegrationError::rhs(t, e))?;
            self.has_dfdt = sys
                .time_derivative(t, y, &self.f0, &mut self.dfdt)
                .map_err(|e| IntegrationError::rhs(t, e))?;
            (w.jac_valid, w.jac_age, w.h) = (true, 0, 0.0);
        }
        if w.h != h {
            if !self.factor(sys, h) {
                return Err(IntegrationError::SingularIterationMatrix { t });
            }
            w.h = h;
        }
        Ok(())
    }

    /// Error-controlled integration from `*t` to `t_end`, landing exactly on it.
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
        if t_end <= *t {
            return Ok(());
        }
        if !self.weights_ready {
            for (i, w) in self.weight.iter_mut().enumerate() {
                *w = sys.error_weight(i);
            }
            self.weighted = self.weight.iter().any(|&w| w != 1.0);
            self.weights_ready = true;
        }
        if ctl.h <= 0.0 || !ctl.h.is_finite() {
            ctl.h = 1e-6f64.min(t_end - *t);
        }
        let system_max_step = sys.max_step();
        let mut w = WState {
            jac_valid: false,
            jac_age: 0,
            h: 0.0,
        };
        let mut steps = 0u64;
        // Equal steps to the end of the interval; recomputed only when the proposal shrinks.
        let mut h_step = 0.0;
        let mut steps_left = 0u64;
        while *t < t_end {
            steps += 1;
            if steps > self.max_steps {
                return Err(IntegrationError::TooManySteps {
                    t: *t,
                    steps: steps - 1,
                });
            }
            let remaining = t_end - *t;
            let proposed = ctl.h.min(self.h_max).min(system_max_step);
            // W is refactored every step when the Jacobian is: then follow the controller's
            // proposal at every step; with a reused Jacobian keep the equal steps while allowed.
            let fresh_w = self.method == Method::Ros4 || self.jacobian_reuse <= 1;
            if fresh_w || steps_left == 0 || proposed < h_step {
                let count = (remaining / proposed * (1.0 - 1e-12)).ceil().max(1.0);
                h_step = remaining / count;
                steps_left = count.min(u64::MAX as f64) as u64;
                if fresh_w && count >= 3.0 {
                    // Far from the landing: a step from a fixed geometric ladder below the
                    // proposal, so that long intervals repeat a few step sizes (and a system
                    // that caches its iteration matrix per step size finds it again).
                    h_step = ladder_floor(proposed);
                }
            }
            let h = h_step;
            if h < 1e-14 * t.abs().max(1.0) {
                return Err(IntegrationError::StepSizeUnderflow { t: *t, h });
            }
            self.prepare(sys, *t, y, h, &mut w)?;
            let err = self
                .step(sys, *t, y, h)
                .map_err(|e| IntegrationError::rhs(*t, e))?;
            if err <= 1.0 && err.is_finite() {
                let fac = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * self.method.error_factor(err)).clamp(0.2, 5.0)
                };
                ctl.err_prev = err.max(1e-4);
                ctl.accepted += 1;
                w.jac_age += 1;
                steps_left -= 1;
                let last = steps_left == 0;
                *t = if last { t_end } else { *t + h };
                self.accept(y);
                // A forced landing keeps the controller's own proposal for the next interval.
                ctl.h = if last {
                    proposed.max(h * fac).min(proposed * 5.0)
                } else {
                    h * fac
                };
                on_step(*t, y);
            } else {
                ctl.rejected += 1;
                let fac = if err.is_finite() {
                    (0.9 * self.method.error_factor(err)).clamp(0.1, 0.9)
                } else {
                    0.1
                };
                ctl.h = h * fac;
                steps_left = 0;
                // A rejection may mean the Jacobian no longer describes the state: refresh it.
                if w.jac_age > 0 {
                    w.jac_valid = false;
                }
            }
        }
        Ok(())
    }

    /// Fixed cost: the fewest equal steps no longer than `max_step`, a Jacobian and a
    /// factorisation every `jacobian_reuse` steps (every step for Ros4), no error control and
    /// no rejection. `ctl.accepted` counts steps; `on_step(t, y)` sees the state after each.
    pub fn advance_fixed<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        max_step: f64,
        ctl: &mut StepControl,
        mut on_step: impl FnMut(f64, &[f64]),
    ) -> Result<(), IntegrationError> {
        let span = t_end - *t;
        if span <= 0.0 {
            return Ok(());
        }
        let count = ((span / max_step) * (1.0 - 1e-12)).ceil().max(1.0);
        if count > self.max_steps as f64 {
            return Err(IntegrationError::TooManySteps {
                t: *t,
                steps: self.max_steps,
            });
        }
        let count = count as u64;
        let h = span / count as f64;
        let mut w = WState {
            jac_valid: false,
            jac_age: 0,
            h: 0.0,
        };
        let t0 = *t;
        for i in 1..=count {
            self.prepare(sys, *t, y, h, &mut w)?;
            self.step(sys, *t, y, h)
                .map_err(|e| IntegrationError::rhs(*t, e))?;
            self.accept(y);
            *t = if i == count { t_end } else { t0 + h * i as f64 };
            ctl.accepted += 1;
            w.jac_age += 1;
            on_step(*t, y);
        }
        Ok(())
    }
}

#[derive(Clone, Copy)]
enum Stage {
    K1,
    K2,
    K3,
    K4,
}

#[cfg(test)]
mod tests;

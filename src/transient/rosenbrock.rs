//! Linearly implicit Rosenbrock integrator for the stiff film/ring dynamics: the L-stable
//! Rosenbrock-W pair of order 2(3) by Shampine & Reichelt (the ode23s scheme).
//!
//! Being a W-method it stays second order with an approximate Jacobian, so one Jacobian (and one
//! LU of W = I - h d J) serves several steps: it is formed at the start of every `advance` call
//! (one communication interval), refreshed after `jacobian_reuse` steps or a rejection, and W is
//! refactored only when the step size must change. Steps inside an interval are equalised so the
//! landing on `t_end` needs no extra factorisation. All scratch is allocated once.
//!
//! Starting every call from a fresh Jacobian keeps a restored snapshot bit-for-bit identical to
//! the uninterrupted run: the only memory carried between calls is `StepControl`.

use super::integrator::{IntegrationError, OdeSystem, StepControl};

/// d = 1 / (2 + sqrt 2).
const D: f64 = 0.292_893_218_813_452_5;
/// e32 = 6 + sqrt 2.
const E32: f64 = 7.414_213_562_373_095;

pub struct Rosenbrock {
    n: usize,
    /// Leading states q with q' = v, v the next `nq` states (`OdeSystem::second_order_states`):
    /// W is factored on the reduced [v, rest] block, (n - nq)^3 rather than n^3 work.
    nq: usize,
    /// h d of the current factorisation.
    hd: f64,
    /// Row-major Jacobian and LU factors of W.
    jac: Vec<f64>,
    lu: Vec<f64>,
    piv: Vec<usize>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    f2: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    /// Finite-difference scratch for systems without an analytic Jacobian.
    fd: Vec<f64>,
    pub rtol: f64,
    pub atol: Vec<f64>,
    pub h_max: f64,
    pub max_steps: u64,
    /// Accepted steps one Jacobian may serve.
    pub jacobian_reuse: u32,
    fsal_valid: bool,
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
        assert_eq!(
            atol.len(),
            dim,
            "atol length must equal the system dimension"
        );
        let v = || vec![0.0; dim];
        Rosenbrock {
            n: dim,
            nq: 0,
            hd: 0.0,
            jac: vec![0.0; dim * dim],
            lu: vec![0.0; dim * dim],
            piv: vec![0; dim],
            f0: v(),
            f1: v(),
            f2: v(),
            k1: v(),
            k2: v(),
            k3: v(),
            y_stage: v(),
            y_new: v(),
            fd: v(),
            rtol,
            atol,
            h_max,
            max_steps: 5_000_000,
            jacobian_reuse: 20,
            fsal_valid: false,
        }
    }

    /// Forget the cached derivative (call when the right-hand side changed, e.g. a new input).
    pub fn invalidate(&mut self) {
        self.fsal_valid = false;
    }

    fn jacobian<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64]) -> Result<(), String> {
        if sys.jacobian(t, y, &mut self.jac)? {
            let nq = sys.second_order_states();
            self.nq = if 2 * nq <= self.n { nq } else { 0 };
            return Ok(());
        }
        self.nq = 0;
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

    /// LU with partial pivoting of the (reduced) iteration matrix W = I - h d J into `lu`/`piv`.
    /// With q' = v for the first nq states, x_q = b_q + h d x_v eliminates q: the reduced matrix
    /// on [v, rest] is W_ij + h d W_i,q(j) for v columns j. False when singular.
    fn factor(&mut self, h: f64) -> bool {
        let (n, nq) = (self.n, self.nq);
        let m = n - nq;
        let hd = h * D;
        self.hd = hd;
        let a = &mut self.lu[..m * m];
        for i in 0..m {
            let jrow = &self.jac[(nq + i) * n..(nq + i + 1) * n];
            let row = &mut a[i * m..(i + 1) * m];
            for j in 0..m {
                row[j] = -hd * jrow[nq + j];
            }
            row[i] += 1.0;
            for j in 0..nq {
                row[j] -= hd * hd * jrow[j];
            }
        }
        for k in 0..m {
            let mut p = k;
            let mut best = a[k * m + k].abs();
            for r in k + 1..m {
                let v = a[r * m + k].abs();
                if v > best {
                    (best, p) = (v, r);
                }
            }
            if !(best > 0.0 && best.is_finite()) {
                return false;
            }
            self.piv[k] = p;
            if p != k {
                for c in 0..m {
                    a.swap(k * m + c, p * m + c);
                }
            }
            let inv = 1.0 / a[k * m + k];
            for r in k + 1..m {
                let l = a[r * m + k] * inv;
                a[r * m + k] = l;
                if l != 0.0 {
                    let (top, bottom) = a.split_at_mut(r * m);
                    let src = &top[k * m + k + 1..k * m + m];
                    for (x, s) in bottom[k + 1..m].iter_mut().zip(src) {
                        *x -= l * s;
                    }
                }
            }
        }
        true
    }

    /// Solve W x = b in place.
    fn solve(&self, b: &mut [f64]) {
        let (n, nq) = (self.n, self.nq);
        let m = n - nq;
        let hd = self.hd;
        // Right-hand side of the reduced system: b_i + h d sum_k J_ik b_q,k.
        if nq > 0 {
            let (bq, rest) = b.split_at_mut(nq);
            for (i, x) in rest.iter_mut().enumerate() {
                let jrow = &self.jac[(nq + i) * n..(nq + i) * n + nq];
                let mut s = 0.0;
                for (j, q) in jrow.iter().zip(bq.iter()) {
                    s += j * q;
                }
                *x += hd * s;
            }
        }
        let (lu, piv) = (&self.lu[..m * m], &self.piv[..m]);
        let x = &mut b[nq..];
        for k in 0..m {
            x.swap(k, piv[k]);
        }
        for r in 1..m {
            let row = &lu[r * m..r * m + r];
            let mut s = x[r];
            for (l, v) in row.iter().zip(&x[..r]) {
                s -= l * v;
            }
            x[r] = s;
        }
        for r in (0..m).rev() {
            let row = &lu[r * m..(r + 1) * m];
            let mut s = x[r];
            for c in r + 1..m {
                s -= row[c] * x[c];
            }
            x[r] = s / row[r];
        }
        // Back-substitute the eliminated positions: x_q = b_q + h d x_v.
        for k in 0..nq {
            b[k] += hd * b[nq + k];
        }
    }

    /// One step of size h from (t, y) (W factored for h); writes y_new, f2 and returns the error
    /// norm.
    fn step<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<f64, String> {
        let n = self.n;
        self.k1.copy_from_slice(&self.f0);
        let mut k = std::mem::take(&mut self.k1);
        self.solve(&mut k);
        self.k1 = k;
        for i in 0..n {
            self.y_stage[i] = y[i] + 0.5 * h * self.k1[i];
        }
        sys.rhs(t + 0.5 * h, &self.y_stage, &mut self.f1)?;
        for i in 0..n {
            self.k2[i] = self.f1[i] - self.k1[i];
        }
        let mut k = std::mem::take(&mut self.k2);
        self.solve(&mut k);
        self.k2 = k;
        for i in 0..n {
            self.k2[i] += self.k1[i];
            self.y_new[i] = y[i] + h * self.k2[i];
        }
        sys.rhs(t + h, &self.y_new, &mut self.f2)?;
        for i in 0..n {
            self.k3[i] =
                self.f2[i] - E32 * (self.k2[i] - self.f1[i]) - 2.0 * (self.k1[i] - self.f0[i]);
        }
        let mut k = std::mem::take(&mut self.k3);
        self.solve(&mut k);
        self.k3 = k;
        let mut sum = 0.0;
        for i in 0..n {
            let e = h / 6.0 * (self.k1[i] - 2.0 * self.k2[i] + self.k3[i]);
            let sc = self.atol[i] + self.rtol * y[i].abs().max(self.y_new[i].abs());
            sum += (e / sc) * (e / sc);
        }
        Ok((sum / n as f64).sqrt())
    }

    fn ensure_f0<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
    ) -> Result<(), IntegrationError> {
        if !self.fsal_valid {
            sys.rhs(t, y, &mut self.f0)
                .map_err(|m| IntegrationError::Rhs { t, message: m })?;
            self.fsal_valid = true;
        }
        Ok(())
    }

    /// Make W ready for step h at (t, y): a fresh Jacobian when missing or old, a factorisation
    /// when h differs from the factored one.
    fn prepare<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        w: &mut WState,
    ) -> Result<(), IntegrationError> {
        if !w.jac_valid || w.jac_age >= self.jacobian_reuse {
            self.jacobian(sys, t, y)
                .map_err(|m| IntegrationError::Rhs { t, message: m })?;
            (w.jac_valid, w.jac_age, w.h) = (true, 0, 0.0);
        }
        if w.h != h {
            if !self.factor(h) {
                return Err(IntegrationError::Rhs {
                    t,
                    message: "the Rosenbrock iteration matrix is singular".into(),
                });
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
        if t_end <= *t {
            return Ok(());
        }
        self.ensure_f0(sys, *t, y)?;
        if ctl.h <= 0.0 || !ctl.h.is_finite() {
            ctl.h = 1e-6f64.min(t_end - *t);
        }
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
            let proposed = ctl.h.min(self.h_max);
            if steps_left == 0 || proposed < h_step {
                let count = (remaining / proposed * (1.0 - 1e-12)).ceil().max(1.0);
                h_step = remaining / count;
                steps_left = count.min(u64::MAX as f64) as u64;
            }
            let h = h_step;
            if h < 1e-14 * t.abs().max(1.0) {
                return Err(IntegrationError::StepSizeUnderflow { t: *t, h });
            }
            self.prepare(sys, *t, y, h, &mut w)?;
            let err = self
                .step(sys, *t, y, h)
                .map_err(|m| IntegrationError::Rhs { t: *t, message: m })?;
            if err <= 1.0 && err.is_finite() {
                let fac = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 5.0)
                };
                ctl.err_prev = err.max(1e-4);
                ctl.accepted += 1;
                w.jac_age += 1;
                steps_left -= 1;
                let last = steps_left == 0;
                *t = if last { t_end } else { *t + h };
                y.copy_from_slice(&self.y_new);
                std::mem::swap(&mut self.f0, &mut self.f2);
                // A forced landing keeps the controller's own proposal for the next interval.
                ctl.h = if last {
                    proposed.max(h * fac).min(proposed * 5.0)
                } else {
                    h * fac
                };
            } else {
                ctl.rejected += 1;
                let fac = if err.is_finite() {
                    (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9)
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
    /// factorisation every `jacobian_reuse` steps, no error control and no rejection.
    /// `ctl.accepted` counts steps.
    pub fn advance_fixed<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
        t_end: f64,
        max_step: f64,
        ctl: &mut StepControl,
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
        self.ensure_f0(sys, *t, y)?;
        let mut w = WState {
            jac_valid: false,
            jac_age: 0,
            h: 0.0,
        };
        let t0 = *t;
        let mut result = Ok(());
        for i in 1..=count {
            if let Err(e) = self.prepare(sys, *t, y, h, &mut w) {
                result = Err(e);
                break;
            }
            if let Err(m) = self.step(sys, *t, y, h) {
                result = Err(IntegrationError::Rhs { t: *t, message: m });
                break;
            }
            y.copy_from_slice(&self.y_new);
            std::mem::swap(&mut self.f0, &mut self.f2);
            *t = if i == count { t_end } else { t0 + h * i as f64 };
            ctl.accepted += 1;
            w.jac_age += 1;
        }
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Stiff linear test: a lightly damped oscillator plus a fast decaying mode coupled to it.
    struct Stiff {
        w: f64,
        zeta: f64,
        lambda: f64,
        /// Provide the analytic Jacobian and the q' = v structure (else finite differences).
        analytic: bool,
    }
    impl OdeSystem for Stiff {
        fn dim(&self) -> usize {
            3
        }
        fn jacobian(&mut self, _t: f64, _y: &[f64], jac: &mut [f64]) -> Result<bool, String> {
            let (w, z, l) = (self.w, self.zeta, self.lambda);
            jac.copy_from_slice(&[0.0, 1.0, 0.0, -w * w, -2.0 * z * w, 0.0, l, 0.0, -l]);
            Ok(self.analytic)
        }
        fn second_order_states(&self) -> usize {
            1
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
            dy[0] = y[1];
            dy[1] = -2.0 * self.zeta * self.w * y[1] - self.w * self.w * y[0];
            // Fast mode relaxing onto the oscillator position.
            dy[2] = -self.lambda * (y[2] - y[0]);
            Ok(())
        }
    }

    fn exact(w: f64, zeta: f64, t: f64) -> f64 {
        let wd = w * (1.0 - zeta * zeta).sqrt();
        (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
    }

    #[test]
    fn stiff_oscillator_converges_with_tolerance_and_large_steps() {
        for analytic in [false, true] {
            let mut errors = vec![];
            for rtol in [1e-4, 1e-6, 1e-8] {
                let mut sys = Stiff {
                    w: 50.0,
                    zeta: 0.05,
                    lambda: 1e7,
                    analytic,
                };
                let mut ros = Rosenbrock::new(3, rtol, vec![rtol * 1e-3; 3], 1.0);
                let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
                for k in 1..=37 {
                    ros.advance(&mut sys, &mut t, &mut y, k as f64 * 0.027, &mut ctl)
                        .unwrap();
                    assert_eq!(t, k as f64 * 0.027);
                }
                errors.push((y[0] - exact(50.0, 0.05, t)).abs());
                // Far fewer steps than the explicit stability limit 3 / lambda would need.
                assert!(ctl.accepted < 100_000, "{ctl:?}");
            }
            assert!(errors[0] < 1e-2, "{errors:?}");
            assert!(
                errors[1] < errors[0] / 10.0 && errors[2] < errors[1] / 10.0,
                "{errors:?}"
            );
        }
    }

    #[test]
    fn fixed_steps_converge_at_second_order() {
        let mut errors = vec![];
        for h in [1e-3, 5e-4] {
            let mut sys = Stiff {
                w: 50.0,
                zeta: 0.05,
                lambda: 1e7,
                analytic: true,
            };
            let mut ros = Rosenbrock::new(3, 1e-6, vec![1e-9; 3], 1.0);
            let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
            for k in 1..=20 {
                ros.advance_fixed(&mut sys, &mut t, &mut y, k as f64 * 0.05, h, &mut ctl)
                    .unwrap();
            }
            assert_eq!(ctl.accepted, (1.0 / h).round() as u64);
            errors.push((y[0] - exact(50.0, 0.05, t)).abs());
        }
        let ratio = errors[0] / errors[1];
        assert!(ratio > 3.0 && ratio < 5.5, "{errors:?}");
    }
}

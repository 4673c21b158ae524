//! Rosenbrock integrators against closed-form solutions, finite differences and step control.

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
    type Error = std::io::Error;
    fn dim(&self) -> usize {
        3
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], jac: &mut [f64]) -> Result<bool, Self::Error> {
        let (w, z, l) = (self.w, self.zeta, self.lambda);
        jac.copy_from_slice(&[0.0, 1.0, 0.0, -w * w, -2.0 * z * w, 0.0, l, 0.0, -l]);
        Ok(self.analytic)
    }
    fn second_order_states(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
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
fn ladder_steps_are_the_largest_powers_of_the_ladder_ratio_below_the_proposal() {
    let r = 2f64.powf(1.0 / LADDER_PER_OCTAVE);
    for h in [1e-9, 2.2e-5, 2.5e-5, 3.7e-3, 1.0, 17.0] {
        let l = ladder_floor(h);
        assert!(l <= h && l * r > h * (1.0 - 1e-12), "{h} -> {l}");
        // On the ladder: log2 is a multiple of 1/8 (to rounding), and idempotent.
        let k = l.log2() * LADDER_PER_OCTAVE;
        assert!((k - k.round()).abs() < 1e-9, "{h} -> {l}");
        assert_eq!(ladder_floor(l), l);
    }
    // Nearby proposals share a step: what makes a cache of iteration matrices hit.
    assert_eq!(ladder_floor(2.31e-5), ladder_floor(2.32e-5));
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

/// Fixed-step error of `method` on the stiff oscillator at steps h.
fn fixed_step_errors(method: Method, steps: &[f64]) -> Vec<f64> {
    steps
        .iter()
        .map(|&h| {
            let mut sys = Stiff {
                w: 50.0,
                zeta: 0.05,
                lambda: 1e7,
                analytic: true,
            };
            let mut ros = Rosenbrock::with_method(method, 3, 1e-6, vec![1e-9; 3], 1.0);
            let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
            // Largest error over the record (a single end point can sit near a node of the
            // error wave and mislead the observed order).
            let mut worst: f64 = 0.0;
            for k in 1..=20 {
                ros.advance_fixed(
                    &mut sys,
                    &mut t,
                    &mut y,
                    k as f64 * 0.05,
                    h,
                    &mut ctl,
                    |_, _| {},
                )
                .unwrap();
                worst = worst.max((y[0] - exact(50.0, 0.05, t)).abs());
            }
            assert_eq!(ctl.accepted, (1.0 / h).round() as u64);
            worst
        })
        .collect()
}

/// Non-autonomous test: y'' + y = cos(2 t), y(0) = 1, y'(0) = 0, with or without df/dt.
struct Forced {
    with_dfdt: bool,
}
impl OdeSystem for Forced {
    type Error = std::io::Error;
    fn dim(&self) -> usize {
        2
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], jac: &mut [f64]) -> Result<bool, Self::Error> {
        jac.copy_from_slice(&[0.0, 1.0, -1.0, 0.0]);
        Ok(true)
    }
    fn second_order_states(&self) -> usize {
        1
    }
    fn time_derivative(
        &mut self,
        t: f64,
        _y: &[f64],
        _f: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, Self::Error> {
        dfdt[0] = 0.0;
        dfdt[1] = -2.0 * (2.0 * t).sin();
        Ok(self.with_dfdt)
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
        dy[0] = y[1];
        dy[1] = -y[0] + (2.0 * t).cos();
        Ok(())
    }
}

fn forced_error(method: Method, h: f64, with_dfdt: bool) -> f64 {
    // Exact: y = (4/3) cos t - (1/3) cos 2t.
    let mut sys = Forced { with_dfdt };
    let mut ros = Rosenbrock::with_method(method, 2, 1e-6, vec![1e-9; 2], 1.0);
    let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0], StepControl::default());
    let mut worst: f64 = 0.0;
    for k in 1..=8 {
        ros.advance_fixed(
            &mut sys,
            &mut t,
            &mut y,
            k as f64 * 0.5,
            h,
            &mut ctl,
            |_, _| {},
        )
        .unwrap();
        let exact = 4.0 / 3.0 * t.cos() - (2.0 * t).cos() / 3.0;
        worst = worst.max((y[0] - exact).abs());
    }
    worst
}

/// With the explicit time derivative both schemes keep their order on a forced system;
/// without it the fourth-order one falls back to a low order.
#[test]
fn time_dependent_systems_keep_the_order_with_df_dt() {
    let r4 = [0.05, 0.025].map(|h| forced_error(Method::Ros4, h, true));
    let w23 = [0.05, 0.025].map(|h| forced_error(Method::W23, h, true));
    let r4_ratio = r4[0] / r4[1];
    let w23_ratio = w23[0] / w23[1];
    assert!(r4_ratio > 13.0 && r4_ratio < 19.0, "{r4:?}");
    assert!(w23_ratio > 3.2 && w23_ratio < 4.8, "{w23:?}");
    let r4_blind = [0.05, 0.025].map(|h| forced_error(Method::Ros4, h, false));
    assert!(r4_blind[0] / r4_blind[1] < 9.0, "{r4_blind:?}");
    assert!(r4_blind[1] > 10.0 * r4[1], "{r4_blind:?} vs {r4:?}");
}

#[test]
fn ros4_fixed_steps_converge_at_fourth_order() {
    let e = fixed_step_errors(Method::Ros4, &[2.5e-3, 1.25e-3, 6.25e-4]);
    // Halving h divides the error by 2^4 = 16 (asymptotically).
    for w in e.windows(2) {
        let ratio = w[0] / w[1];
        assert!(ratio > 14.0 && ratio < 18.0, "{e:?}");
    }
    // Far more accurate than the second-order pair at the same step.
    let e2 = fixed_step_errors(Method::W23, &[1.25e-3]);
    assert!(e[1] < e2[0] / 50.0, "ros4 {e:?} vs w23 {e2:?}");
}

#[test]
fn ros4_error_control_converges_with_tolerance() {
    let mut errors = vec![];
    for rtol in [1e-4, 1e-6, 1e-8] {
        let mut sys = Stiff {
            w: 50.0,
            zeta: 0.05,
            lambda: 1e7,
            analytic: true,
        };
        let mut ros = Rosenbrock::with_method(Method::Ros4, 3, rtol, vec![rtol * 1e-3; 3], 1.0);
        let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
        for k in 1..=37 {
            ros.advance(&mut sys, &mut t, &mut y, k as f64 * 0.027, &mut ctl)
                .unwrap();
            assert_eq!(t, k as f64 * 0.027);
        }
        errors.push((y[0] - exact(50.0, 0.05, t)).abs());
        assert!(ctl.accepted < 20_000, "{ctl:?}");
    }
    assert!(errors[0] < 1e-2, "{errors:?}");
    assert!(
        errors[1] < errors[0] / 10.0 && errors[2] < errors[1] / 10.0,
        "{errors:?}"
    );
}

/// The stiff oscillator with a weight on the velocity's error (`OdeSystem::error_weight`).
struct Weighted(Stiff, f64);
impl OdeSystem for Weighted {
    type Error = std::io::Error;
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
        self.0.rhs(t, y, dy)
    }
    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut [f64]) -> Result<bool, Self::Error> {
        self.0.jacobian(t, y, jac)
    }
    fn second_order_states(&self) -> usize {
        1
    }
    fn error_weight(&self, i: usize) -> f64 {
        if i == 1 {
            self.1
        } else {
            1.0
        }
    }
}

/// Weight 1 is the plain norm bit for bit; a heavy weight on one state tightens the control
/// (a smaller error).
#[test]
fn error_weights_tighten_the_control_of_their_state() {
    let solve = |weight: f64, atol_v: f64| {
        let stiff = Stiff {
            w: 50.0,
            zeta: 0.05,
            lambda: 1e7,
            analytic: true,
        };
        let mut sys = Weighted(stiff, weight);
        let mut ros = Rosenbrock::new(3, 1e-4, vec![1e-7, atol_v, 1e-7], 1.0);
        let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
        for k in 1..=40 {
            ros.advance(&mut sys, &mut t, &mut y, k as f64 * 0.025, &mut ctl)
                .unwrap();
        }
        ((y[0] - exact(50.0, 0.05, t)).abs(), ctl.accepted, y)
    };
    let plain = solve(1.0, 1e-5);
    let mut unweighted = Rosenbrock::new(3, 1e-4, vec![1e-7, 1e-5, 1e-7], 1.0);
    let mut sys = Stiff {
        w: 50.0,
        zeta: 0.05,
        lambda: 1e7,
        analytic: true,
    };
    let (mut t, mut y, mut ctl) = (0.0, [1.0, 0.0, 1.0], StepControl::default());
    for k in 1..=40 {
        unweighted
            .advance(&mut sys, &mut t, &mut y, k as f64 * 0.025, &mut ctl)
            .unwrap();
    }
    assert_eq!(plain.2, y);
    // A heavy weight on the velocity: at least as many steps and a smaller error.
    let loose = solve(1.0, 1e-1);
    let weighted = solve(1000.0, 1e-1);
    assert!(weighted.1 >= loose.1, "{weighted:?} vs {loose:?}");
    assert!(weighted.0 < loose.0 / 2.0, "{weighted:?} vs {loose:?}");
}

#[test]
fn fixed_steps_converge_at_second_order() {
    let e = fixed_step_errors(Method::W23, &[1e-3, 5e-4]);
    let ratio = e[0] / e[1];
    assert!(ratio > 3.0 && ratio < 5.5, "{e:?}");
}

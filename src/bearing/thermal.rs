//! Optional lumped thermal model of a floating bush (physics.md E, simplified from San Andres &
//! Kerth 2004): one effective temperature per film,
//!
//! T_k = T_supply + kappa_k P_k / (rho(T_k) c_p Q_k),
//! P_k = 2 pi mu_k R_k^3 L_k dOmega_k^2 / (C_k sqrt(1 - eps_k^2))   (Couette dissipation),
//! Q_k = max(Q_side, Q_feed), Q_side = 2 eps_k C_k L_k R_k |wbar_k|,
//! Q_feed = 2 pi R_k C_k^3 p_feed (1 + 1.5 eps_k^2) / (3 mu_k L_k),
//!
//! with mu_k = mu(T_k) from a Walther oil. For fixed eccentricities and speeds each film's
//! equation has a unique root (left side rises, right side falls with T), found by bisection; the
//! outer loop re-solves the static equilibrium with the new viscosities until the temperatures
//! stop changing. Quasi-static by design (the FMU updates it per communication step).

use super::error::{check, BearingError};
use super::film::{Film, FilmOptions};
use super::floating_bush::{BushEquilibrium, FloatingBushBearing};
use crate::model::viscosity::WaltherOil;
use std::f64::consts::PI;

/// Heat-transport parameters of one film.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmHeat {
    /// Fraction kappa of the friction heat carried away by this film's oil, in [0, 1].
    pub heat_fraction: f64,
    /// Feed pressure of a circumferential groove [Pa] (0: side leakage only).
    pub feed_pressure: f64,
}

/// Thermal model of one floating bush.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermalBush {
    pub oil: WaltherOil,
    /// Oil specific heat c_p [J/(kg K)].
    pub specific_heat: f64,
    pub inner: FilmHeat,
    pub outer: FilmHeat,
}

/// Converged thermal operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermalEquilibrium {
    pub inner_temperature: f64,
    pub outer_temperature: f64,
    pub inner_viscosity: f64,
    pub outer_viscosity: f64,
    /// Static equilibrium with these viscosities.
    pub equilibrium: BushEquilibrium,
    pub iterations: usize,
}

/// Friction power and oil flow of one film at an operating point.
fn power_and_flow(
    film: &Film,
    eps: f64,
    omega_in: f64,
    omega_out: f64,
    heat: &FilmHeat,
) -> (f64, f64) {
    let d = omega_in - omega_out;
    let q = (1.0 - eps) * (1.0 + eps);
    let power = film.couette_coefficient() * d * d / q.sqrt();
    let side = 2.0
        * eps
        * film.clearance
        * film.length
        * film.radius
        * (0.5 * (omega_in + omega_out)).abs();
    let feed = 2.0
        * PI
        * film.radius
        * film.clearance.powi(3)
        * heat.feed_pressure
        * (1.0 + 1.5 * eps * eps)
        / (3.0 * film.viscosity * film.length);
    (power, side.max(feed))
}

impl ThermalBush {
    pub fn validate(&self) -> Result<(), BearingError> {
        check(
            "specific_heat",
            self.specific_heat,
            self.specific_heat > 0.0,
            "> 0 J/(kg K)",
        )?;
        for h in [&self.inner, &self.outer] {
            check(
                "heat_fraction",
                h.heat_fraction,
                (0.0..=1.0).contains(&h.heat_fraction),
                "0 <= kappa <= 1",
            )?;
            check(
                "feed_pressure",
                h.feed_pressure,
                h.feed_pressure >= 0.0,
                ">= 0 Pa",
            )?;
        }
        Ok(())
    }

    /// Residual T - T_supply - kappa P / (rho c_p Q) of one film at temperature `t`.
    #[allow(clippy::too_many_arguments)]
    pub fn film_residual(
        &self,
        film: &Film,
        heat: &FilmHeat,
        eps: f64,
        omega_in: f64,
        omega_out: f64,
        supply: f64,
        t: f64,
    ) -> f64 {
        let f = Film {
            viscosity: self.oil.dynamic_viscosity(t),
            ..*film
        };
        let (p, q) = power_and_flow(&f, eps, omega_in, omega_out, heat);
        if heat.heat_fraction == 0.0 || p == 0.0 {
            return t - supply;
        }
        t - supply - heat.heat_fraction * p / (self.oil.density(t) * self.specific_heat * q)
    }

    /// Film temperature at fixed eccentricity and speeds (bisection on [T_supply, T_supply + 1000 K]).
    fn film_temperature(
        &self,
        film: &Film,
        heat: &FilmHeat,
        eps: f64,
        omega_in: f64,
        omega_out: f64,
        supply: f64,
    ) -> Result<f64, BearingError> {
        let r = |t: f64| self.film_residual(film, heat, eps, omega_in, omega_out, supply, t);
        let (mut lo, mut hi) = (supply, supply + 1000.0);
        if r(lo) >= 0.0 {
            return Ok(lo);
        }
        let rhi = r(hi);
        if rhi.is_nan() || rhi <= 0.0 {
            return Err(BearingError::NoConvergence {
                what: "film temperature (no oil flow?)",
                iterations: 0,
                residual: rhi,
            });
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if r(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }

    /// Thermal static equilibrium of a bush under a journal load along -y at an oil supply
    /// temperature [degC]. The bush's own viscosities are replaced by mu(T_k).
    pub fn solve(
        &self,
        bush: &FloatingBushBearing,
        load: f64,
        ring_weight: f64,
        shaft_speed: f64,
        supply_temperature: f64,
        opts: &FilmOptions,
    ) -> Result<ThermalEquilibrium, BearingError> {
        self.validate()?;
        let mut b = *bush;
        let (mut ti, mut to) = (supply_temperature, supply_temperature);
        for it in 1..=200 {
            b.inner.viscosity = self.oil.dynamic_viscosity(ti);
            b.outer.viscosity = self.oil.dynamic_viscosity(to);
            let eq = b.static_equilibrium(load, ring_weight, shaft_speed, opts)?;
            let eps_o = eq.outer.eccentricity_ratio;
            let new_to = self.film_temperature(
                &b.outer,
                &self.outer,
                eps_o,
                eq.ring_speed,
                0.0,
                supply_temperature,
            )?;
            let new_ti = match &eq.inner {
                Some(inner) => self.film_temperature(
                    &b.inner,
                    &self.inner,
                    inner.eccentricity_ratio,
                    shaft_speed,
                    eq.ring_speed,
                    supply_temperature,
                )?,
                None => new_to,
            };
            let change = (new_ti - ti).abs().max((new_to - to).abs());
            ti = new_ti;
            to = new_to;
            if change < 1e-10 {
                b.inner.viscosity = self.oil.dynamic_viscosity(ti);
                b.outer.viscosity = self.oil.dynamic_viscosity(to);
                let equilibrium = b.static_equilibrium(load, ring_weight, shaft_speed, opts)?;
                return Ok(ThermalEquilibrium {
                    inner_temperature: ti,
                    outer_temperature: to,
                    inner_viscosity: b.inner.viscosity,
                    outer_viscosity: b.outer.viscosity,
                    equilibrium,
                    iterations: it,
                });
            }
        }
        Err(BearingError::NoConvergence {
            what: "thermal bush fixed point",
            iterations: 200,
            residual: f64::NAN,
        })
    }
}

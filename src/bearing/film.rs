//! Short-bearing (Ocvirk) fluid film with half-Sommerfeld (pi-film) cavitation under dynamic load,
//! friction torques, dissipated power, a rub contact model and the analytic force Jacobian.
//!
//! Equations: physics.md A.1-A.4 and B.1. A film has an inner member (the "journal", spin
//! `omega_inner`) and an outer member (the "sleeve", spin `omega_outer`). The kinematics are the
//! inner-member centre relative to the outer-member centre. Forces are on the inner member; the
//! outer member receives the opposite force.
//!
//! # Near-contact model (eccentricity ratio close to 1)
//!
//! Short-bearing theory diverges as (1 - eps^2)^-5/2 at eps = 1, so the response is made finite
//! and continuous everywhere:
//! * the film pressure is evaluated at `eps_eff = min(eps, max_eccentricity_ratio)` along the
//!   actual line of centres with the actual velocities (default limit 0.995). Above the limit the
//!   film force no longer stiffens with position but keeps its full squeeze and whirl damping;
//! * once the eccentricity e exceeds the clearance C (metal contact), a penalty force
//!   `-k_c (e - C)` along the line of centres acts on the inner member, plus Coulomb friction
//!   `-mu_c k_c (e - C) g(v_slip)` along e_t, where v_slip is the tangential speed of the inner
//!   surface relative to the outer surface at the contact point and g(v) = v / sqrt(v^2 + v_reg^2)
//!   is a smooth signum (so the force is continuous in the velocity too);
//! * `FilmResponse::clamped` and `FilmResponse::in_contact` report both regimes.
//!
//! The contact friction torques are placed so that the angular-momentum identity
//! T_inner + T_outer + e F_t = 0 holds for the total (film + contact) response.
//!
//! # Dissipated power
//!
//! `power_loss` is the total mechanical power the film (and a rub) removes from the two members:
//! Couette shear T_c (Omega_in - Omega_out), plus the pressure (Poiseuille) dissipation
//! -C (F_r eps_dot - F_t eps omega_e) = C F* integral of (eps_dot cos T - eps omega_e sin T)^2 / D^3 >= 0,
//! plus the rub friction mu_c k_c (e - C) g(v_slip) v_slip >= 0. Whenever the film is not clamped
//! and the pressure torque is on, it equals -(F . v_rel + T_inner Omega_in + T_outer Omega_out)
//! exactly (the penalty spring is conservative and excluded); a test asserts this.

use super::error::{check, FilmError};
use super::integrals::{booker_j_and_root, booker_j_with_eps_derivative};
use std::f64::consts::{FRAC_PI_2, PI};

/// Below this eccentricity ratio the line of centres is taken along the velocity (physics.md A.4).
const CENTRED_EPS: f64 = 1e-12;
/// Below this eccentricity ratio the Jacobian is evaluated at this ratio (see `force_jacobian`).
const JACOBIAN_MIN_EPS: f64 = 1e-8;

/// Geometry and lubricant of one film. SI units; the clearance is RADIAL.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Film {
    /// Film radius R (the inner member's radius) [m].
    pub radius: f64,
    /// Axial length L [m].
    pub length: f64,
    /// Radial clearance C [m].
    pub clearance: f64,
    /// Dynamic viscosity mu [Pa s].
    pub viscosity: f64,
}

/// Model switches of the film. Not re-checked in the hot path: call `validate` once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmOptions {
    /// Include the pressure term -(e/2) F_t in the friction torques (physics.md B.1). Default on.
    pub pressure_torque: bool,
    /// Largest eccentricity ratio at which the film pressure is evaluated, in (0, 1). Default 0.995.
    pub max_eccentricity_ratio: f64,
    /// Rub penalty stiffness k_c once e > C [N/m]. Default 1e9.
    pub contact_stiffness: f64,
    /// Rub Coulomb friction coefficient mu_c [-]. Default 0.1.
    pub contact_friction: f64,
    /// Slip speed that regularises the friction signum [m/s]. Default 1e-3.
    pub friction_regularisation_speed: f64,
}

impl Default for FilmOptions {
    fn default() -> Self {
        FilmOptions {
            pressure_torque: true,
            max_eccentricity_ratio: 0.995,
            contact_stiffness: 1e9,
            contact_friction: 0.1,
            friction_regularisation_speed: 1e-3,
        }
    }
}

impl FilmOptions {
    pub fn validate(&self) -> Result<(), FilmError> {
        let m = self.max_eccentricity_ratio;
        check(
            "max_eccentricity_ratio",
            m,
            m > 0.0 && m < 1.0,
            "0 < value < 1",
        )?;
        check(
            "contact_stiffness",
            self.contact_stiffness,
            self.contact_stiffness >= 0.0,
            "value >= 0 N/m",
        )?;
        check(
            "contact_friction",
            self.contact_friction,
            self.contact_friction >= 0.0,
            "value >= 0",
        )?;
        let v = self.friction_regularisation_speed;
        check("friction_regularisation_speed", v, v > 0.0, "value > 0 m/s")
    }
}

/// Relative kinematics: inner-member centre relative to the outer-member centre, and both spins.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FilmKinematics {
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    /// Spin of the inner member [rad/s].
    pub omega_inner: f64,
    /// Spin of the outer member [rad/s].
    pub omega_outer: f64,
}

/// Everything one film evaluation produces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FilmResponse {
    /// Force on the inner member, x [N] (the outer member receives -fx).
    pub fx: f64,
    /// Force on the inner member, y [N].
    pub fy: f64,
    /// Radial (line-of-centres) component of the force on the inner member [N]; < 0 restoring.
    pub radial_force: f64,
    /// Tangential component (90 deg ahead of the displacement in the +Omega sense) [N].
    pub tangential_force: f64,
    /// Torque on the inner member about its own centre, +z [N m].
    pub torque_inner: f64,
    /// Torque on the outer member about its own centre, +z [N m].
    pub torque_outer: f64,
    /// Couette torque T_c = 2 pi mu R^3 L (Omega_in - Omega_out) / (C sqrt(1 - eps^2)) [N m].
    pub couette_torque: f64,
    /// Actual eccentricity ratio e / C (may exceed 1 in contact) [-].
    pub eccentricity_ratio: f64,
    /// Minimum film thickness max(C - e, 0) [m].
    pub min_thickness: f64,
    /// Rub penetration max(e - C, 0) [m].
    pub penetration: f64,
    /// Total dissipated power (see module docs) [W].
    pub power_loss: f64,
    /// Pressure evaluated at the eccentricity limit (eps > max_eccentricity_ratio).
    pub clamped: bool,
    /// Metal contact (e > C): the penalty force is active.
    pub in_contact: bool,
}

/// Polar description of the relative state.
#[derive(Clone, Copy)]
struct Polar {
    e: f64,
    cos: f64,
    sin: f64,
    /// Radial and tangential relative velocity.
    vr: f64,
    vt: f64,
    eps: f64,
    eps_eff: f64,
    clamped: bool,
}

#[inline(always)]
fn polar(k: &FilmKinematics, inv_c: f64, eps_max: f64) -> Polar {
    let e = (k.x * k.x + k.y * k.y).sqrt();
    let eps = e * inv_c;
    let (cos, sin) = if eps >= CENTRED_EPS {
        let inv_e = 1.0 / e;
        (k.x * inv_e, k.y * inv_e)
    } else {
        // Centred: the force is continuous, take e_r along the velocity.
        let v = (k.vx * k.vx + k.vy * k.vy).sqrt();
        if v > 0.0 {
            (k.vx / v, k.vy / v)
        } else {
            (1.0, 0.0)
        }
    };
    let vr = k.vx * cos + k.vy * sin;
    let vt = -k.vx * sin + k.vy * cos;
    let clamped = eps > eps_max;
    let eps_eff = if clamped { eps_max } else { eps };
    Polar {
        e,
        cos,
        sin,
        vr,
        vt,
        eps,
        eps_eff,
        clamped,
    }
}

/// The film rates (a, b) = (eps_dot, eps omega_e), omega_e = wbar - phi_dot (eps phi_dot = v_t / C).
#[inline(always)]
fn film_rates(k: &FilmKinematics, p: &Polar, inv_c: f64) -> (f64, f64) {
    let wbar = 0.5 * (k.omega_inner + k.omega_outer);
    (p.vr * inv_c, p.eps_eff * wbar - p.vt * inv_c)
}

/// The film's constants for one evaluation, with one division: 1 / C, the force scale
/// mu R L^3 / C^2 and the Couette coefficient 2 pi mu R^3 L / C.
#[derive(Clone, Copy)]
struct Constants {
    inv_c: f64,
    scale: f64,
    couette: f64,
}

/// Sine and cosine of the pi-film's leading edge theta1 = pi/2 - atan2(b, a) (physics.md A.4),
/// a = eps_dot, b = eps omega_e: (a, b) / |(a, b)|, and theta1 = pi/2 when both vanish.
#[inline(always)]
fn film_start(a: f64, b: f64) -> (f64, f64) {
    let rho = (a * a + b * b).sqrt();
    if rho > 0.0 {
        let inv = 1.0 / rho;
        (a * inv, b * inv)
    } else {
        (1.0, 0.0)
    }
}

impl Film {
    /// A validated film.
    pub fn new(
        radius: f64,
        length: f64,
        clearance: f64,
        viscosity: f64,
    ) -> Result<Film, FilmError> {
        let f = Film {
            radius,
            length,
            clearance,
            viscosity,
        };
        f.validate()?;
        Ok(f)
    }

    pub fn validate(&self) -> Result<(), FilmError> {
        check("radius", self.radius, self.radius > 0.0, "value > 0 m")?;
        check("length", self.length, self.length > 0.0, "value > 0 m")?;
        check(
            "clearance",
            self.clearance,
            self.clearance > 0.0,
            "value > 0 m (radial)",
        )?;
        check(
            "viscosity",
            self.viscosity,
            self.viscosity > 0.0,
            "value > 0 Pa s",
        )
    }

    /// Force scale F* / omega = mu R L^3 / C^2 of (A5) [N s].
    #[inline(always)]
    pub fn force_scale(&self) -> f64 {
        self.viscosity * self.radius * self.length.powi(3) / (self.clearance * self.clearance)
    }

    /// Centred-film damping c0 = (pi/2) mu R L^3 / C^3 [N s/m] (physics.md C.1).
    #[inline(always)]
    pub fn centred_damping(&self) -> f64 {
        FRAC_PI_2 * self.force_scale() / self.clearance
    }

    /// Couette torque coefficient 2 pi mu R^3 L / C (multiply by dOmega / sqrt(1 - eps^2)) [N m s].
    #[inline(always)]
    pub fn couette_coefficient(&self) -> f64 {
        2.0 * PI * self.viscosity * self.radius.powi(3) * self.length / self.clearance
    }

    /// Forces, torques, power and contact state at one relative state.
    #[inline]
    pub fn response(&self, k: &FilmKinematics, opts: &FilmOptions) -> FilmResponse {
        let cst = self.constants();
        let p = polar(k, cst.inv_c, opts.max_eccentricity_ratio);
        let (a, b) = film_rates(k, &p, cst.inv_c);
        let (j, root) = if a == 0.0 && b == 0.0 {
            ([0.0; 3], ((1.0 - p.eps_eff) * (1.0 + p.eps_eff)).sqrt())
        } else {
            let (st1, ct1) = film_start(a, b);
            booker_j_and_root(p.eps_eff, st1, ct1)
        };
        self.assemble(k, opts, &cst, &p, (a, b), j, root)
    }

    #[inline(always)]
    fn constants(&self) -> Constants {
        let inv_c = 1.0 / self.clearance;
        let mu_r = self.viscosity * self.radius;
        Constants {
            inv_c,
            scale: mu_r * self.length.powi(3) * inv_c * inv_c,
            couette: 2.0 * PI * mu_r * self.radius * self.radius * self.length * inv_c,
        }
    }

    /// The response from the polar state, the film rates (a, b) = (eps_dot, eps omega_e), the
    /// J integrals at theta1 and sqrt(1 - eps^2): shared by `response` and
    /// `response_with_jacobian`, so both give the same bits.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn assemble(
        &self,
        k: &FilmKinematics,
        opts: &FilmOptions,
        cst: &Constants,
        p: &Polar,
        (a, b): (f64, f64),
        [j20, j11, j02]: [f64; 3],
        root: f64,
    ) -> FilmResponse {
        let c = self.clearance;
        let scale = cst.scale;
        let (fr_film, ft_film) = if a == 0.0 && b == 0.0 {
            (0.0, 0.0)
        } else {
            (-scale * (a * j02 - b * j11), -scale * (a * j11 - b * j20))
        };

        let d_omega = k.omega_inner - k.omega_outer;
        let couette = cst.couette * d_omega / root;
        let pressure_torque = if opts.pressure_torque {
            0.5 * p.e * ft_film
        } else {
            0.0
        };
        let mut torque_inner = -couette - pressure_torque;
        let mut torque_outer = couette - pressure_torque;
        // Film dissipation: Couette shear plus pressure flow (>= 0 by construction).
        let mut power = couette * d_omega - c * (fr_film * a - ft_film * b);

        let mut fr = fr_film;
        let mut ft = ft_film;
        let in_contact = p.e > c;
        if in_contact {
            let delta = p.e - c;
            let normal = opts.contact_stiffness * delta;
            let slip = p.vt + k.omega_inner * self.radius - k.omega_outer * (self.radius + p.e);
            // sqrt rather than hypot: hypot pulls in a GLIBC_2.35 symbol and raises the FMU's glibc floor.
            let g = slip
                / (slip * slip
                    + opts.friction_regularisation_speed * opts.friction_regularisation_speed)
                    .sqrt();
            let friction = -opts.contact_friction * normal * g;
            fr -= normal;
            ft += friction;
            // Friction acts at the contact point: radius R from the inner centre, R + e from the outer.
            torque_inner += self.radius * friction;
            torque_outer -= (self.radius + p.e) * friction;
            power -= friction * slip;
        }

        FilmResponse {
            fx: fr * p.cos - ft * p.sin,
            fy: fr * p.sin + ft * p.cos,
            radial_force: fr,
            tangential_force: ft,
            torque_inner,
            torque_outer,
            couette_torque: couette,
            eccentricity_ratio: p.eps,
            min_thickness: (c - p.e).max(0.0),
            penetration: (p.e - c).max(0.0),
            power_loss: power,
            clamped: p.clamped,
            in_contact,
        }
    }

    /// Analytic Jacobian of (Fx, Fy) on the inner member with respect to the relative state
    /// (x, y, vx, vy): rows (Fx, Fy), columns (x, y, vx, vy). Linear coefficients follow as
    /// K = -dF/dq, C = -dF/dq'. See `full_jacobian` for the derivation and its limits.
    #[inline]
    pub fn force_jacobian(&self, k: &FilmKinematics, opts: &FilmOptions) -> [[f64; 4]; 2] {
        let j = self.full_jacobian(k, opts);
        [
            [j[0][0], j[0][1], j[0][2], j[0][3]],
            [j[1][0], j[1][1], j[1][2], j[1][3]],
        ]
    }

    /// Analytic Jacobian of (Fx, Fy, torque_inner, torque_outer) with respect to
    /// (x, y, vx, vy, omega_inner, omega_outer): `J[row][col]`.
    ///
    /// Derived by the chain rule through e, phi, eps_dot, eps omega_e and the J integrals (their
    /// eps-derivative at fixed theta1 is exact, by dual numbers through (A6)); the moving boundary
    /// of the pi-film contributes nothing at first order because the pressure vanishes there. It
    /// includes the eccentricity clamp (d eps_eff / d e = 0 above the limit) and the rub contact.
    /// Below eps = 1e-8 (where the 1/e of the polar chain rule would cost accuracy) it is
    /// evaluated at eps = 1e-8 along the same direction; the error is O(1e-8) relative. The force
    /// is not differentiable where eps_dot = eps omega_e = 0 (the film flips halves); there the
    /// derivative of the limit from eps_dot > 0 is returned.
    pub fn full_jacobian(&self, k: &FilmKinematics, opts: &FilmOptions) -> [[f64; 6]; 4] {
        self.response_with_jacobian(k, opts).1
    }

    /// `response` and `full_jacobian` at one relative state, in one evaluation: they share the
    /// polar state and the J integrals (one arctangent instead of two). The parts are bit for
    /// bit those of the two separate calls.
    pub fn response_with_jacobian(
        &self,
        k: &FilmKinematics,
        opts: &FilmOptions,
    ) -> (FilmResponse, [[f64; 6]; 4]) {
        let c = self.clearance;
        let r = self.radius;
        let mut kk = *k;
        let e = (k.x * k.x + k.y * k.y).sqrt();
        let moved = e < JACOBIAN_MIN_EPS * c;
        if moved {
            let (cx, sx) = if e > 0.0 {
                (k.x / e, k.y / e)
            } else {
                let v = (k.vx * k.vx + k.vy * k.vy).sqrt();
                if v > 0.0 {
                    (k.vx / v, k.vy / v)
                } else {
                    (1.0, 0.0)
                }
            };
            kk.x = JACOBIAN_MIN_EPS * c * cx;
            kk.y = JACOBIAN_MIN_EPS * c * sx;
        }
        let cst = self.constants();
        let p = polar(&kk, cst.inv_c, opts.max_eccentricity_ratio);
        let wbar = 0.5 * (kk.omega_inner + kk.omega_outer);
        let scale = cst.scale;
        let (a, b) = film_rates(&kk, &p, cst.inv_c);
        let (st1, ct1) = film_start(a, b);
        let (j, [dj20, dj11, dj02], sq) = booker_j_with_eps_derivative(p.eps_eff, st1, ct1);
        // The values of the dual evaluation are those of the plain one (same operations).
        let response = if moved {
            self.response(k, opts)
        } else {
            self.assemble(k, opts, &cst, &p, (a, b), j, sq)
        };
        let [j20, j11, j02] = j;

        // Film: F_r(eps_eff, a, b), F_t(eps_eff, a, b). Polar partials are stored as
        // [e, phi, vx, vy, omega_inner, omega_outer].
        let fr_film = -scale * (a * j02 - b * j11);
        let ft_film = -scale * (a * j11 - b * j20);
        let fr_eps = -scale * (a * dj02 - b * dj11);
        let ft_eps = -scale * (a * dj11 - b * dj20);
        let (fr_a, fr_b) = (-scale * j02, scale * j11);
        let (ft_a, ft_b) = (-scale * j11, scale * j20);
        let inv_c = cst.inv_c;
        let deps_de = if p.clamped { 0.0 } else { inv_c };
        // Partials of (a, b): e -> (0, wbar deps/de); phi -> (vt/C, vr/C);
        // vx -> (cos/C, sin/C); vy -> (sin/C, -cos/C); each spin -> (0, eps_eff/2).
        let partials = |f_eps: f64, f_a: f64, f_b: f64| -> [f64; 6] {
            [
                (f_eps + f_b * wbar) * deps_de,
                (f_a * p.vt + f_b * p.vr) * inv_c,
                (f_a * p.cos + f_b * p.sin) * inv_c,
                (f_a * p.sin - f_b * p.cos) * inv_c,
                0.5 * f_b * p.eps_eff,
                0.5 * f_b * p.eps_eff,
            ]
        };
        let mut fr_d = partials(fr_eps, fr_a, fr_b);
        let ft_film_d = partials(ft_eps, ft_a, ft_b);
        let mut ft_d = ft_film_d;
        let mut fr = fr_film;
        let mut ft = ft_film;

        // Contact friction and its partials.
        let mut fric = 0.0;
        let mut fric_d = [0.0; 6];
        if p.e > c {
            let delta = p.e - c;
            let kc = opts.contact_stiffness;
            let mu = opts.contact_friction;
            let vreg = opts.friction_regularisation_speed;
            let slip = p.vt + kk.omega_inner * r - kk.omega_outer * (r + p.e);
            let h = (slip * slip + vreg * vreg).sqrt();
            let g = slip / h;
            let dg = vreg * vreg / (h * h * h);
            fric = -mu * kc * delta * g;
            // slip partials: e -> -omega_outer, phi -> -vr, vx -> -sin, vy -> cos,
            // omega_inner -> R, omega_outer -> -(R + e).
            let q = -mu * kc * delta * dg;
            fric_d = [
                -mu * kc * g - q * kk.omega_outer,
                -q * p.vr,
                -q * p.sin,
                q * p.cos,
                q * r,
                -q * (r + p.e),
            ];
            fr -= kc * delta;
            fr_d[0] -= kc;
            ft += fric;
            for i in 0..6 {
                ft_d[i] += fric_d[i];
            }
        }

        // Torques (B1) and contact friction moments, polar partials.
        let coeff = cst.couette / sq;
        let couette = coeff * (kk.omega_inner - kk.omega_outer);
        let mut tc_d = [0.0; 6];
        tc_d[0] = couette * p.eps_eff / (sq * sq) * deps_de;
        tc_d[4] = coeff;
        tc_d[5] = -coeff;
        let pt = if opts.pressure_torque { 0.5 } else { 0.0 };
        let mut ti_d = [0.0; 6];
        let mut to_d = [0.0; 6];
        for i in 0..6 {
            let press = pt * p.e * ft_film_d[i];
            ti_d[i] = -tc_d[i] - press + r * fric_d[i];
            to_d[i] = tc_d[i] - press - (r + p.e) * fric_d[i];
        }
        ti_d[0] -= pt * ft_film;
        to_d[0] -= pt * ft_film + fric;

        // To Cartesian: d/dx = cos d/de - sin/e d/dphi, d/dy = sin d/de + cos/e d/dphi.
        let (cs, sn) = (p.cos, p.sin);
        let inv_e = 1.0 / p.e;
        let fx = fr * cs - ft * sn;
        let fy = fr * sn + ft * cs;
        let mut fx_d = [0.0; 6];
        let mut fy_d = [0.0; 6];
        for i in 0..6 {
            fx_d[i] = fr_d[i] * cs - ft_d[i] * sn;
            fy_d[i] = fr_d[i] * sn + ft_d[i] * cs;
        }
        // The rotation itself depends on phi.
        fx_d[1] -= fy;
        fy_d[1] += fx;
        let cart = |d: &[f64; 6]| -> [f64; 6] {
            [
                d[0] * cs - d[1] * sn * inv_e,
                d[0] * sn + d[1] * cs * inv_e,
                d[2],
                d[3],
                d[4],
                d[5],
            ]
        };
        (
            response,
            [cart(&fx_d), cart(&fy_d), cart(&ti_d), cart(&to_d)],
        )
    }
}

#[cfg(test)]
mod fused_tests {
    use super::*;

    /// The fused evaluation returns exactly (to the bit, signed zeros included) what the
    /// separate `response` and `full_jacobian` calls return: the integrator mixes both paths.
    #[test]
    fn response_with_jacobian_is_bit_for_bit_the_separate_calls() {
        let film = Film::new(0.005, 0.004, 20e-6, 0.01).unwrap();
        let opts = FilmOptions::default();
        let c = film.clearance;
        let states = [
            // General, squeezing, whirling backwards, clamped, in contact, centred, tiny e,
            // the degenerate a = b = 0 point.
            (0.3, -0.2, 0.01, 0.02, 9000.0, 2000.0),
            (0.0, 0.7, -0.05, 0.0, 9000.0, 0.0),
            (-0.5, 0.1, 0.0, -0.3, 2000.0, 9000.0),
            (0.99, 0.05, 0.0, 0.0, 9000.0, 3000.0),
            (1.02, 0.0, 0.001, 0.02, 9000.0, 3000.0),
            (0.0, 0.0, 0.0, 0.0, 9000.0, 1000.0),
            (3e-10, 0.0, 0.0, 0.0, 9000.0, 1000.0),
            (0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
        ];
        for (ex, ey, vx, vy, wi, wo) in states {
            let k = FilmKinematics {
                x: ex * c,
                y: ey * c,
                vx: vx * c * 9000.0,
                vy: vy * c * 9000.0,
                omega_inner: wi,
                omega_outer: wo,
            };
            let (res, jac) = film.response_with_jacobian(&k, &opts);
            assert_eq!(
                format!("{res:?}"),
                format!("{:?}", film.response(&k, &opts)),
                "{k:?}"
            );
            let separate = film.full_jacobian(&k, &opts);
            assert_eq!(format!("{jac:?}"), format!("{separate:?}"), "{k:?}");
        }
    }
}

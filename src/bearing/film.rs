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
#[cfg(test)]
use super::lanes::Lanes;
use super::lanes::Plain;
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
            contact_stiffness: crate::model::DEFAULT_CONTACT_STIFFNESS,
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

/// Relative kinematics in lanes (`FilmKinematics` of each lane).
#[derive(Clone, Copy)]
struct Kinematics<P> {
    x: P,
    y: P,
    vx: P,
    vy: P,
    omega_inner: P,
    omega_outer: P,
}

impl<P: Plain> Kinematics<P> {
    #[inline(always)]
    fn gather(k: &[FilmKinematics]) -> Self {
        Kinematics {
            x: P::gather(|i| k[i].x),
            y: P::gather(|i| k[i].y),
            vx: P::gather(|i| k[i].vx),
            vy: P::gather(|i| k[i].vy),
            omega_inner: P::gather(|i| k[i].omega_inner),
            omega_outer: P::gather(|i| k[i].omega_outer),
        }
    }
}

/// Polar description of the relative state.
#[derive(Clone, Copy)]
struct Polar<P: Plain> {
    e: P,
    inv_e: P,
    cos: P,
    sin: P,
    /// Radial and tangential relative velocity.
    vr: P,
    vt: P,
    eps: P,
    eps_eff: P,
    clamped: P::Mask,
}

#[inline(always)]
fn polar<P: Plain>(k: &Kinematics<P>, inv_c: P, eps_max: f64) -> Polar<P> {
    let e = (k.x * k.x + k.y * k.y).sqrt();
    let eps = e * inv_c;
    let inv_e = P::splat(1.0) / e;
    let (mut cos, mut sin) = (k.x * inv_e, k.y * inv_e);
    let centred = eps.lt(P::splat(CENTRED_EPS));
    if P::any(centred) {
        // Centred: the force is continuous, take e_r along the velocity.
        let (vc, vs) = direction(k.vx, k.vy);
        cos = P::select(centred, vc, cos);
        sin = P::select(centred, vs, sin);
    }
    let vr = k.vx * cos + k.vy * sin;
    let vt = -k.vx * sin + k.vy * cos;
    let clamped = eps.gt(P::splat(eps_max));
    let eps_eff = P::select(clamped, P::splat(eps_max), eps);
    Polar {
        e,
        inv_e,
        cos,
        sin,
        vr,
        vt,
        eps,
        eps_eff,
        clamped,
    }
}

/// Unit vector along (x, y), (1, 0) for the zero vector.
#[inline(always)]
fn direction<P: Plain>(x: P, y: P) -> (P, P) {
    let v = (x * x + y * y).sqrt();
    let moving = v.gt(P::splat(0.0));
    let inv = P::splat(1.0) / v;
    (
        P::select(moving, x * inv, P::splat(1.0)),
        P::select(moving, y * inv, P::splat(0.0)),
    )
}

/// The film rates (a, b) = (eps_dot, eps omega_e), omega_e = wbar - phi_dot (eps phi_dot = v_t / C).
#[inline(always)]
fn film_rates<P: Plain>(k: &Kinematics<P>, p: &Polar<P>, inv_c: P) -> (P, P) {
    let wbar = P::splat(0.5) * (k.omega_inner + k.omega_outer);
    (p.vr * inv_c, p.eps_eff * wbar - p.vt * inv_c)
}

/// The films' geometry and constants, with one division: 1 / C, the force scale
/// mu R L^3 / C^2 and the Couette coefficient 2 pi mu R^3 L / C.
#[derive(Clone, Copy)]
struct Constants<P> {
    radius: P,
    clearance: P,
    inv_c: P,
    scale: P,
    couette: P,
}

impl<P: Plain> Constants<P> {
    #[inline(always)]
    fn gather(films: &[&Film]) -> Self {
        let radius = P::gather(|i| films[i].radius);
        let length = P::gather(|i| films[i].length);
        let clearance = P::gather(|i| films[i].clearance);
        let mu_r = P::gather(|i| films[i].viscosity) * radius;
        let inv_c = P::splat(1.0) / clearance;
        Constants {
            radius,
            clearance,
            inv_c,
            scale: mu_r * (length * length * length) * inv_c * inv_c,
            couette: P::splat(2.0 * PI) * mu_r * radius * radius * length * inv_c,
        }
    }
}

/// Sine and cosine of the pi-film's leading edge theta1 = pi/2 - atan2(b, a) (physics.md A.4),
/// a = eps_dot, b = eps omega_e: (a, b) / |(a, b)|, and theta1 = pi/2 when both vanish.
#[inline(always)]
fn film_start<P: Plain>(a: P, b: P) -> (P, P) {
    direction(a, b)
}

/// `FilmResponse` in lanes.
#[derive(Clone, Copy)]
pub(crate) struct Response<P: Plain> {
    fx: P,
    fy: P,
    radial_force: P,
    tangential_force: P,
    torque_inner: P,
    torque_outer: P,
    couette_torque: P,
    eccentricity_ratio: P,
    min_thickness: P,
    penetration: P,
    power_loss: P,
    clamped: P::Mask,
    in_contact: P::Mask,
}

impl<P: Plain> Response<P> {
    #[inline(always)]
    pub(crate) fn lane(&self, i: usize) -> FilmResponse {
        FilmResponse {
            fx: self.fx.lane(i),
            fy: self.fy.lane(i),
            radial_force: self.radial_force.lane(i),
            tangential_force: self.tangential_force.lane(i),
            torque_inner: self.torque_inner.lane(i),
            torque_outer: self.torque_outer.lane(i),
            couette_torque: self.couette_torque.lane(i),
            eccentricity_ratio: self.eccentricity_ratio.lane(i),
            min_thickness: self.min_thickness.lane(i),
            penetration: self.penetration.lane(i),
            power_loss: self.power_loss.lane(i),
            clamped: P::mask_lane(self.clamped, i),
            in_contact: P::mask_lane(self.in_contact, i),
        }
    }

    /// Lane by lane: `a` where `m`, else `b`.
    #[inline(always)]
    fn select(m: P::Mask, a: &Self, b: &Self) -> Self {
        Response {
            fx: P::select(m, a.fx, b.fx),
            fy: P::select(m, a.fy, b.fy),
            radial_force: P::select(m, a.radial_force, b.radial_force),
            tangential_force: P::select(m, a.tangential_force, b.tangential_force),
            torque_inner: P::select(m, a.torque_inner, b.torque_inner),
            torque_outer: P::select(m, a.torque_outer, b.torque_outer),
            couette_torque: P::select(m, a.couette_torque, b.couette_torque),
            eccentricity_ratio: P::select(m, a.eccentricity_ratio, b.eccentricity_ratio),
            min_thickness: P::select(m, a.min_thickness, b.min_thickness),
            penetration: P::select(m, a.penetration, b.penetration),
            power_loss: P::select(m, a.power_loss, b.power_loss),
            clamped: P::select_mask(m, a.clamped, b.clamped),
            in_contact: P::select_mask(m, a.in_contact, b.in_contact),
        }
    }
}

/// max(v, 0) by a comparison (the same in every lane type).
#[inline(always)]
fn positive_part<P: Plain>(v: P) -> P {
    let zero = P::splat(0.0);
    P::select(v.gt(zero), v, zero)
}

/// The response of films in lanes (physics.md A.4-A.5, B.1, the module's contact model).
#[inline(always)]
fn respond<P: Plain>(cst: &Constants<P>, k: &Kinematics<P>, opts: &FilmOptions) -> Response<P> {
    let p = polar(k, cst.inv_c, opts.max_eccentricity_ratio);
    let (a, b) = film_rates(k, &p, cst.inv_c);
    let (st1, ct1) = film_start(a, b);
    let (j, _, inv_root) = booker_j_and_root(p.eps_eff, st1, ct1);
    assemble(k, opts, cst, &p, (a, b), j, inv_root)
}

/// The response from the polar state, the film rates (a, b) = (eps_dot, eps omega_e), the
/// J integrals at theta1 and 1 / sqrt(1 - eps^2): shared by the plain and the Jacobian
/// evaluations, so both give the same bits.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn assemble<P: Plain>(
    k: &Kinematics<P>,
    opts: &FilmOptions,
    cst: &Constants<P>,
    p: &Polar<P>,
    (a, b): (P, P),
    [j20, j11, j02]: [P; 3],
    inv_root: P,
) -> Response<P> {
    let zero = P::splat(0.0);
    let c = cst.clearance;
    let scale = cst.scale;
    // a = b = 0: no film force (the pi-film has no preferred half).
    let no_rates = P::and(a.eq(zero), b.eq(zero));
    let fr_film = P::select(no_rates, zero, -scale * (a * j02 - b * j11));
    let ft_film = P::select(no_rates, zero, -scale * (a * j11 - b * j20));

    let d_omega = k.omega_inner - k.omega_outer;
    let couette = cst.couette * d_omega * inv_root;
    let pressure_torque = if opts.pressure_torque {
        P::splat(0.5) * p.e * ft_film
    } else {
        zero
    };
    let mut torque_inner = -couette - pressure_torque;
    let mut torque_outer = couette - pressure_torque;
    // Film dissipation: Couette shear plus pressure flow (>= 0 by construction).
    let mut power = couette * d_omega - c * (fr_film * a - ft_film * b);

    let mut fr = fr_film;
    let mut ft = ft_film;
    let in_contact = p.e.gt(c);
    if P::any(in_contact) {
        let r = cst.radius;
        let delta = p.e - c;
        let normal = P::splat(opts.contact_stiffness) * delta;
        let slip = p.vt + k.omega_inner * r - k.omega_outer * (r + p.e);
        let vreg = opts.friction_regularisation_speed;
        let g = slip / (slip * slip + P::splat(vreg * vreg)).sqrt();
        let friction = P::splat(-opts.contact_friction) * normal * g;
        fr = P::select(in_contact, fr - normal, fr);
        ft = P::select(in_contact, ft + friction, ft);
        // Friction acts at the contact point: radius R from the inner centre, R + e from the outer.
        torque_inner = P::select(in_contact, torque_inner + r * friction, torque_inner);
        torque_outer = P::select(
            in_contact,
            torque_outer - (r + p.e) * friction,
            torque_outer,
        );
        power = P::select(in_contact, power - friction * slip, power);
    }

    Response {
        fx: fr * p.cos - ft * p.sin,
        fy: fr * p.sin + ft * p.cos,
        radial_force: fr,
        tangential_force: ft,
        torque_inner,
        torque_outer,
        couette_torque: couette,
        eccentricity_ratio: p.eps,
        min_thickness: positive_part(c - p.e),
        penetration: positive_part(p.e - c),
        power_loss: power,
        clamped: p.clamped,
        in_contact,
    }
}

/// Response and full Jacobian of films in lanes (see `Film::full_jacobian`).
#[inline(always)]
fn respond_with_jacobian<P: Plain>(
    cst: &Constants<P>,
    k: &Kinematics<P>,
    opts: &FilmOptions,
) -> (Response<P>, [[P; 6]; 4]) {
    let zero = P::splat(0.0);
    let c = cst.clearance;
    let r = cst.radius;
    let mut kk = *k;
    let e = (k.x * k.x + k.y * k.y).sqrt();
    let min_e = P::splat(JACOBIAN_MIN_EPS) * c;
    let moved = e.lt(min_e);
    if P::any(moved) {
        // Along the displacement, or the velocity when centred exactly.
        let (vc, vs) = direction(k.vx, k.vy);
        let off = e.gt(zero);
        let cx = P::select(off, k.x / e, vc);
        let sx = P::select(off, k.y / e, vs);
        kk.x = P::select(moved, min_e * cx, k.x);
        kk.y = P::select(moved, min_e * sx, k.y);
    }
    let p = polar(&kk, cst.inv_c, opts.max_eccentricity_ratio);
    let wbar = P::splat(0.5) * (kk.omega_inner + kk.omega_outer);
    let scale = cst.scale;
    let (a, b) = film_rates(&kk, &p, cst.inv_c);
    let (st1, ct1) = film_start(a, b);
    let (j, [dj20, dj11, dj02], _, inv_sq) = booker_j_with_eps_derivative(p.eps_eff, st1, ct1);
    // The values of the dual evaluation are those of the plain one (same operations).
    let mut response = assemble(&kk, opts, cst, &p, (a, b), j, inv_sq);
    if P::any(moved) {
        response = Response::select(moved, &respond(cst, k, opts), &response);
    }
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
    let deps_de = P::select(p.clamped, zero, inv_c);
    // Partials of (a, b): e -> (0, wbar deps/de); phi -> (vt/C, vr/C);
    // vx -> (cos/C, sin/C); vy -> (sin/C, -cos/C); each spin -> (0, eps_eff/2).
    let chain = (wbar, deps_de, inv_c);
    let mut fr_d = polar_partials(&p, chain, fr_eps, fr_a, fr_b);
    let ft_film_d = polar_partials(&p, chain, ft_eps, ft_a, ft_b);
    let mut ft_d = ft_film_d;
    let mut fr = fr_film;
    let mut ft = ft_film;

    // Contact friction and its partials.
    let mut fric = zero;
    let mut fric_d = [zero; 6];
    let in_contact = p.e.gt(c);
    if P::any(in_contact) {
        let delta = p.e - c;
        let kc = P::splat(opts.contact_stiffness);
        let mu = P::splat(opts.contact_friction);
        let vreg = P::splat(opts.friction_regularisation_speed);
        let slip = p.vt + kk.omega_inner * r - kk.omega_outer * (r + p.e);
        let h = (slip * slip + vreg * vreg).sqrt();
        let g = slip / h;
        let dg = vreg * vreg / (h * h * h);
        fric = P::select(in_contact, -mu * kc * delta * g, zero);
        // slip partials: e -> -omega_outer, phi -> -vr, vx -> -sin, vy -> cos,
        // omega_inner -> R, omega_outer -> -(R + e).
        let q = -mu * kc * delta * dg;
        let contact_d = [
            -mu * kc * g - q * kk.omega_outer,
            -q * p.vr,
            -q * p.sin,
            q * p.cos,
            q * r,
            -q * (r + p.e),
        ];
        fr = P::select(in_contact, fr - kc * delta, fr);
        fr_d[0] = P::select(in_contact, fr_d[0] - kc, fr_d[0]);
        ft = P::select(in_contact, ft + fric, ft);
        for i in 0..6 {
            fric_d[i] = P::select(in_contact, contact_d[i], zero);
            ft_d[i] = P::select(in_contact, ft_d[i] + fric_d[i], ft_d[i]);
        }
    }

    // Torques (B1) and contact friction moments, polar partials.
    let coeff = cst.couette * inv_sq;
    let couette = coeff * (kk.omega_inner - kk.omega_outer);
    let mut tc_d = [zero; 6];
    tc_d[0] = couette * p.eps_eff * (inv_sq * inv_sq) * deps_de;
    tc_d[4] = coeff;
    tc_d[5] = -coeff;
    let pt = P::splat(if opts.pressure_torque { 0.5 } else { 0.0 });
    let mut ti_d = [zero; 6];
    let mut to_d = [zero; 6];
    for i in 0..6 {
        let press = pt * p.e * ft_film_d[i];
        ti_d[i] = -tc_d[i] - press + r * fric_d[i];
        to_d[i] = tc_d[i] - press - (r + p.e) * fric_d[i];
    }
    ti_d[0] = ti_d[0] - pt * ft_film;
    to_d[0] = to_d[0] - (pt * ft_film + fric);

    // To Cartesian: d/dx = cos d/de - sin/e d/dphi, d/dy = sin d/de + cos/e d/dphi.
    let (cs, sn) = (p.cos, p.sin);
    let inv_e = p.inv_e;
    let fx = fr * cs - ft * sn;
    let fy = fr * sn + ft * cs;
    let mut fx_d = [zero; 6];
    let mut fy_d = [zero; 6];
    for i in 0..6 {
        fx_d[i] = fr_d[i] * cs - ft_d[i] * sn;
        fy_d[i] = fr_d[i] * sn + ft_d[i] * cs;
    }
    // The rotation itself depends on phi.
    fx_d[1] = fx_d[1] - fy;
    fy_d[1] = fy_d[1] + fx;
    (
        response,
        [
            cartesian(&fx_d, cs, sn, inv_e),
            cartesian(&fy_d, cs, sn, inv_e),
            cartesian(&ti_d, cs, sn, inv_e),
            cartesian(&to_d, cs, sn, inv_e),
        ],
    )
}

// The kernel's helpers are functions, not closures: a closure the compiler does not inline is
// compiled without the caller's AVX, and its vector operations would become calls.

/// Polar partials [e, phi, vx, vy, omega_inner, omega_outer] of a film force component from
/// its partials by eps, a and b: a and b move with e (b = eps wbar - vt / C), phi, the
/// velocities and the spins; `chain` = (wbar, d eps_eff / d e, 1 / C).
#[inline(always)]
fn polar_partials<P: Plain>(
    p: &Polar<P>,
    (wbar, deps_de, inv_c): (P, P, P),
    f_eps: P,
    f_a: P,
    f_b: P,
) -> [P; 6] {
    let half = P::splat(0.5);
    [
        (f_eps + f_b * wbar) * deps_de,
        (f_a * p.vt + f_b * p.vr) * inv_c,
        (f_a * p.cos + f_b * p.sin) * inv_c,
        (f_a * p.sin - f_b * p.cos) * inv_c,
        half * f_b * p.eps_eff,
        half * f_b * p.eps_eff,
    ]
}

/// Polar partials to Cartesian: d/dx = cos d/de - sin/e d/dphi, d/dy = sin d/de + cos/e d/dphi.
#[inline(always)]
fn cartesian<P: Plain>(d: &[P; 6], cs: P, sn: P, inv_e: P) -> [P; 6] {
    [
        d[0] * cs - d[1] * sn * inv_e,
        d[0] * sn + d[1] * cs * inv_e,
        d[2],
        d[3],
        d[4],
        d[5],
    ]
}

/// Lane i of a lane Jacobian.
#[inline(always)]
pub(crate) fn jacobian_lane<P: Plain>(j: &[[P; 6]; 4], i: usize) -> [[f64; 6]; 4] {
    let mut out = [[0.0; 6]; 4];
    for (o, row) in out.iter_mut().zip(j) {
        for (v, x) in o.iter_mut().zip(row) {
            *v = x.lane(i);
        }
    }
    out
}

/// `Film::response` of several films at once, one per lane of `P` (`Lanes<N>`, or `Avx4` in
/// AVX code): lane i is bit for bit `films[i].response(&k[i], opts)` (`Response::lane`).
#[inline(always)]
pub(crate) fn responses<P: Plain>(
    films: &[&Film],
    k: &[FilmKinematics],
    opts: &FilmOptions,
) -> Response<P> {
    respond(&Constants::gather(films), &Kinematics::gather(k), opts)
}

/// `Film::response_with_jacobian` of several films at once, one per lane (bit for bit per
/// lane; `jacobian_lane` takes one film's Jacobian out).
#[inline(always)]
pub(crate) fn responses_with_jacobians<P: Plain>(
    films: &[&Film],
    k: &[FilmKinematics],
    opts: &FilmOptions,
) -> (Response<P>, [[P; 6]; 4]) {
    respond_with_jacobian(&Constants::gather(films), &Kinematics::gather(k), opts)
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
        respond::<f64>(
            &Constants::gather(&[self]),
            &Kinematics::gather(std::slice::from_ref(k)),
            opts,
        )
        .lane(0)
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
        let (res, jac) = respond_with_jacobian::<f64>(
            &Constants::gather(&[self]),
            &Kinematics::gather(std::slice::from_ref(k)),
            opts,
        );
        (res.lane(0), jac)
    }
}

#[cfg(test)]
mod fused_tests {
    use super::*;

    /// A relative state from (x/C, y/C, vx/(C w0), vy/(C w0), omega_inner, omega_outer),
    /// w0 = 9000 rad/s.
    fn kinematics(
        f: &Film,
        (ex, ey, vx, vy, wi, wo): (f64, f64, f64, f64, f64, f64),
    ) -> FilmKinematics {
        let c = f.clearance;
        FilmKinematics {
            x: ex * c,
            y: ey * c,
            vx: vx * c * 9000.0,
            vy: vy * c * 9000.0,
            omega_inner: wi,
            omega_outer: wo,
        }
    }

    /// The fused evaluation returns exactly (to the bit, signed zeros included) what the
    /// separate `response` and `full_jacobian` calls return: the integrator mixes both paths.
    #[test]
    fn response_with_jacobian_is_bit_for_bit_the_separate_calls() {
        let film = Film::new(0.005, 0.004, 20e-6, 0.01).unwrap();
        let opts = FilmOptions::default();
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
        for state in states {
            let k = kinematics(&film, state);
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

    /// The four films evaluated in one AVX register per quantity (`Avx4`), as the floating
    /// bushes' pair evaluation does.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn in_avx_registers(
        films: &[&Film],
        k: &[FilmKinematics],
        opts: &FilmOptions,
    ) -> Vec<(FilmResponse, [[f64; 6]; 4])> {
        use super::super::lanes::Avx4;
        let (res, jac) = responses_with_jacobians::<Avx4>(films, k, opts);
        (0..4)
            .map(|i| (res.lane(i), jacobian_lane(&jac, i)))
            .collect()
    }

    /// Films in lanes give, lane by lane, exactly the single-film evaluation, also when the
    /// lanes mix regular states with the rare cases (contact, centred, clamped, tiny e, no
    /// rates), and with different films in the lanes.
    #[test]
    fn lanes_are_bit_for_bit_the_single_film() {
        let films = [
            Film::new(0.005, 0.004, 20e-6, 0.01).unwrap(),
            Film::new(0.007, 0.006, 50e-6, 0.02).unwrap(),
            Film::new(0.004, 0.003, 15e-6, 0.005).unwrap(),
            Film::new(0.006, 0.002, 30e-6, 0.03).unwrap(),
        ];
        for pressure_torque in [true, false] {
            let opts = FilmOptions {
                pressure_torque,
                ..FilmOptions::default()
            };
            let states = [
                (0.3, -0.2, 0.01, 0.02, 9000.0, 2000.0),
                (1.02, 0.0, 0.001, 0.02, 9000.0, 3000.0),
                (0.0, 0.0, 0.0, 0.0, 9000.0, 1000.0),
                (0.99, 0.05, 0.0, 0.0, 9000.0, 3000.0),
                (3e-10, 0.0, 0.0, 0.0, 9000.0, 1000.0),
                (0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
                (-0.5, 0.1, 0.0, -0.3, 2000.0, 9000.0),
                (0.0, 0.0, 0.02, -0.01, 9000.0, 0.0),
            ];
            // Every state in every lane position, against every other state.
            for a in 0..states.len() {
                for b in 0..states.len() {
                    let picks = [a, b, (a + b) % states.len(), (a + 3 * b + 1) % states.len()];
                    let ks: [FilmKinematics; 4] =
                        std::array::from_fn(|i| kinematics(&films[i], states[picks[i]]));
                    let four = [&films[0], &films[1], &films[2], &films[3]];
                    let (lanes, jac) = responses_with_jacobians::<Lanes<4>>(&four, &ks, &opts);
                    let plain = responses::<Lanes<4>>(&four, &ks, &opts);
                    #[cfg(target_arch = "x86_64")]
                    let avx = super::super::lanes::wide_lanes_available().then(|| {
                        // SAFETY: AVX is available (checked just above).
                        unsafe { in_avx_registers(&four, &ks, &opts) }
                    });
                    for i in 0..4 {
                        let single = films[i].response_with_jacobian(&ks[i], &opts);
                        let lane = (lanes.lane(i), jacobian_lane(&jac, i));
                        assert_eq!(format!("{lane:?}"), format!("{single:?}"), "{:?}", ks[i]);
                        #[cfg(target_arch = "x86_64")]
                        if let Some(avx) = &avx {
                            assert_eq!(format!("{:?}", avx[i]), format!("{single:?}"));
                        }
                        assert_eq!(
                            format!("{:?}", plain.lane(i)),
                            format!("{:?}", films[i].response(&ks[i], &opts))
                        );
                    }
                }
            }
        }
    }
}

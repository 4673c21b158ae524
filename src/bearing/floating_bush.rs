//! Floating-bush (full-floating ring) bearing element: two short pi-films in series through a
//! ring that translates and spins (physics.md A.5, B.2, B.3, C.2).
//!
//! * Inner film: journal (spin Omega_j) to ring bore (spin Omega_r), radius R_i = journal
//!   diameter / 2, relative state journal - ring.
//! * Outer film: ring outside (spin Omega_r) to the fixed housing, radius R_o = ring outer
//!   diameter / 2, relative state ring - housing.
//! * Seized ring (welded to the journal): the bearing is a plain journal bearing with the outer
//!   film (Omega_sleeve = 0, journal spin = shaft speed); the ring has no degrees of freedom and its
//!   mass moves with the journal (`seized_extra_mass`).

use super::coefficients::{static_operating_point, StaticOperatingPoint};
use super::error::{check, BearingError};
use super::film::{self, Film, FilmKinematics, FilmOptions, FilmResponse};
use super::lanes::{self, Lanes, Plain};
use crate::model::{FloatingBush, RingSpeed};

/// Translational state of a body centre (journal node or ring) in the fixed frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyState {
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
}

/// How the ring speed is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RingSpeedMode {
    /// Omega_r = ratio * Omega_j.
    Ratio(f64),
    /// Omega_r is a degree of freedom driven by the film torques (B2).
    TorqueBalance,
}

/// The floating-bush bearing element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloatingBushBearing {
    pub inner: Film,
    pub outer: Film,
    /// Ring mass [kg].
    pub ring_mass: f64,
    /// Ring polar moment of inertia [kg m^2].
    pub ring_polar_inertia: f64,
    pub ring_speed: RingSpeedMode,
    pub seized: bool,
}

/// Everything one evaluation of the element produces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BushResponse {
    /// Film force on the journal (x, y) [N].
    pub journal_force: [f64; 2],
    /// Net film force on the ring, -F_inner + F_outer, without gravity [N]. Zero when seized.
    pub ring_force: [f64; 2],
    /// Force the housing receives, -F_outer (x, y) [N].
    pub housing_force: [f64; 2],
    /// Film torque on the shaft about its axis [N m] (drag: negative for positive spin).
    pub journal_torque: f64,
    /// Net film torque on the ring about its centre, the right-hand side of (B2) [N m].
    pub ring_torque: f64,
    /// Total dissipated power of both films [W].
    pub power_loss: f64,
    /// Inner film response (all zero when seized).
    pub inner: FilmResponse,
    /// Outer film response.
    pub outer: FilmResponse,
}

/// Static equilibrium of one bush under a journal load along -y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BushEquilibrium {
    /// Ring speed [rad/s] (= shaft speed when seized).
    pub ring_speed: f64,
    /// Omega_r / Omega_j.
    pub ring_speed_ratio: f64,
    /// Journal centre relative to the housing [m].
    pub journal: [f64; 2],
    /// Ring centre relative to the housing [m].
    pub ring: [f64; 2],
    /// Inner film operating point (None when seized).
    pub inner: Option<StaticOperatingPoint>,
    /// Outer film operating point.
    pub outer: StaticOperatingPoint,
    /// Net ring torque at the solution [N m].
    pub ring_torque_residual: f64,
}

impl FloatingBushBearing {
    /// Build from the model data (radial clearances, R_i = journal_diameter/2, R_o = ring_outer_diameter/2).
    pub fn from_model(fb: &FloatingBush) -> Result<FloatingBushBearing, BearingError> {
        let inner = Film::new(
            0.5 * fb.journal_diameter,
            fb.inner_length,
            fb.inner_clearance,
            fb.inner_viscosity,
        )?;
        let outer = Film::new(
            0.5 * fb.ring_outer_diameter,
            fb.outer_length,
            fb.outer_clearance,
            fb.outer_viscosity,
        )?;
        check(
            "ring_mass",
            fb.ring_mass,
            fb.ring_mass > 0.0,
            "value > 0 kg",
        )?;
        check(
            "ring_polar_inertia",
            fb.ring_polar_inertia,
            fb.ring_polar_inertia > 0.0,
            "value > 0 kg m^2",
        )?;
        let ring_speed = match fb.ring_speed {
            RingSpeed::Ratio(r) => {
                check(
                    "ring_speed ratio",
                    r,
                    (0.0..=1.0).contains(&r),
                    "0 <= ratio <= 1",
                )?;
                RingSpeedMode::Ratio(r)
            }
            RingSpeed::TorqueBalance => RingSpeedMode::TorqueBalance,
        };
        Ok(FloatingBushBearing {
            inner,
            outer,
            ring_mass: fb.ring_mass,
            ring_polar_inertia: fb.ring_polar_inertia,
            ring_speed,
            seized: fb.seized,
        })
    }

    /// Mass to add to the journal node (x and y) because a seized ring moves with it [kg].
    pub fn seized_extra_mass(&self) -> f64 {
        if self.seized {
            self.ring_mass
        } else {
            0.0
        }
    }

    /// Whether the ring has its own translational (and, in torque-balance mode, spin) DOFs.
    pub fn has_ring_dofs(&self) -> bool {
        !self.seized
    }

    /// Concentric ring speed ratio (B3): 1 / (1 + (mu_o/mu_i)(L_o/L_i)(R_o/R_i)^3 (C_i/C_o)).
    pub fn concentric_ring_speed_ratio(&self) -> f64 {
        let (i, o) = (&self.inner, &self.outer);
        1.0 / (1.0
            + (o.viscosity / i.viscosity)
                * (o.length / i.length)
                * (o.radius / i.radius).powi(3)
                * (i.clearance / o.clearance))
    }

    /// Ring speed in prescribed-ratio mode (None in torque-balance mode); shaft speed when seized.
    pub fn prescribed_ring_speed(&self, shaft_speed: f64) -> Option<f64> {
        if self.seized {
            return Some(shaft_speed);
        }
        match self.ring_speed {
            RingSpeedMode::Ratio(r) => Some(r * shaft_speed),
            RingSpeedMode::TorqueBalance => None,
        }
    }

    #[inline(always)]
    fn inner_kinematics(
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
    ) -> FilmKinematics {
        FilmKinematics {
            x: journal.x - ring.x,
            y: journal.y - ring.y,
            vx: journal.vx - ring.vx,
            vy: journal.vy - ring.vy,
            omega_inner: shaft_speed,
            omega_outer: ring_speed,
        }
    }

    #[inline(always)]
    fn outer_kinematics(body: &BodyState, spin: f64) -> FilmKinematics {
        FilmKinematics {
            x: body.x,
            y: body.y,
            vx: body.vx,
            vy: body.vy,
            omega_inner: spin,
            omega_outer: 0.0,
        }
    }

    /// Forces, torques and film responses. `journal` and `ring` are relative to the fixed housing.
    /// When seized, `ring` and `ring_speed` are ignored.
    #[inline]
    pub fn response(
        &self,
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
        opts: &FilmOptions,
    ) -> BushResponse {
        if self.seized {
            let o = self
                .outer
                .response(&Self::outer_kinematics(journal, shaft_speed), opts);
            return Self::seized_response(o);
        }
        let k = Self::film_kinematics(journal, ring, shaft_speed, ring_speed);
        let res = film::responses::<Lanes<2>>(&[&self.inner, &self.outer], &k, opts);
        Self::bush_response(res.lane(0), res.lane(1))
    }

    /// `response` and `full_jacobian` in one evaluation of each film (bit for bit the same).
    #[inline]
    pub fn response_with_jacobian(
        &self,
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
        opts: &FilmOptions,
    ) -> (BushResponse, [[f64; 9]; 6]) {
        if self.seized {
            let (o, jo) = self
                .outer
                .response_with_jacobian(&Self::outer_kinematics(journal, shaft_speed), opts);
            return (Self::seized_response(o), Self::seized_jacobian(&jo));
        }
        let k = Self::film_kinematics(journal, ring, shaft_speed, ring_speed);
        let (res, j) =
            film::responses_with_jacobians::<Lanes<2>>(&[&self.inner, &self.outer], &k, opts);
        let mut out = [[0.0; 9]; 6];
        Self::bush_jacobian_into(
            &film::jacobian_lane(&j, 0),
            &film::jacobian_lane(&j, 1),
            &mut out,
        );
        (Self::bush_response(res.lane(0), res.lane(1)), out)
    }

    /// `response` of two bushes at once: four films in four SIMD lanes. Each result is bit for
    /// bit that bush's own `response`. `states[i]` = (journal, ring, shaft speed, ring speed).
    pub fn response_pair(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
    ) -> [BushResponse; 2] {
        if bushes[0].seized || bushes[1].seized {
            return std::array::from_fn(|i| {
                let (j, r, w, wr) = states[i];
                bushes[i].response(j, r, w, wr, opts)
            });
        }
        #[cfg(target_arch = "x86_64")]
        if lanes::wide_lanes_available() {
            // SAFETY: the CPU supports AVX (checked at run time just above).
            return unsafe { Self::response_pair_avx(bushes, states, opts) };
        }
        Self::response_pair_lanes::<Lanes<4>>(bushes, states, opts)
    }

    /// `response_with_jacobian` of two bushes at once (four films in four SIMD lanes, each
    /// result bit for bit that bush's own); the Jacobians go to `jac`.
    pub fn response_with_jacobian_pair(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
        jac: [&mut [[f64; 9]; 6]; 2],
    ) -> [BushResponse; 2] {
        if bushes[0].seized || bushes[1].seized {
            let [j0, j1] = jac;
            let (r0, a) = bushes[0].response_with_jacobian(
                states[0].0,
                states[0].1,
                states[0].2,
                states[0].3,
                opts,
            );
            let (r1, b) = bushes[1].response_with_jacobian(
                states[1].0,
                states[1].1,
                states[1].2,
                states[1].3,
                opts,
            );
            (*j0, *j1) = (a, b);
            return [r0, r1];
        }
        #[cfg(target_arch = "x86_64")]
        if lanes::wide_lanes_available() {
            // SAFETY: the CPU supports AVX (checked at run time just above).
            return unsafe { Self::response_with_jacobian_pair_avx(bushes, states, opts, jac) };
        }
        Self::response_with_jacobian_pair_lanes::<Lanes<4>>(bushes, states, opts, jac)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn response_pair_avx(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
    ) -> [BushResponse; 2] {
        Self::response_pair_lanes::<lanes::Avx4>(bushes, states, opts)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn response_with_jacobian_pair_avx(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
        jac: [&mut [[f64; 9]; 6]; 2],
    ) -> [BushResponse; 2] {
        Self::response_with_jacobian_pair_lanes::<lanes::Avx4>(bushes, states, opts, jac)
    }

    #[inline(always)]
    fn response_pair_lanes<P: Plain>(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
    ) -> [BushResponse; 2] {
        let res = film::responses::<P>(
            &Self::films_of_pair(bushes),
            &Self::kinematics_of_pair(states),
            opts,
        );
        [
            Self::bush_response(res.lane(0), res.lane(1)),
            Self::bush_response(res.lane(2), res.lane(3)),
        ]
    }

    #[inline(always)]
    fn response_with_jacobian_pair_lanes<P: Plain>(
        bushes: [&Self; 2],
        states: [(&BodyState, &BodyState, f64, f64); 2],
        opts: &FilmOptions,
        jac: [&mut [[f64; 9]; 6]; 2],
    ) -> [BushResponse; 2] {
        let (res, j) = film::responses_with_jacobians::<P>(
            &Self::films_of_pair(bushes),
            &Self::kinematics_of_pair(states),
            opts,
        );
        let [j0, j1] = jac;
        Self::bush_jacobian_into(&film::jacobian_lane(&j, 0), &film::jacobian_lane(&j, 1), j0);
        Self::bush_jacobian_into(&film::jacobian_lane(&j, 2), &film::jacobian_lane(&j, 3), j1);
        [
            Self::bush_response(res.lane(0), res.lane(1)),
            Self::bush_response(res.lane(2), res.lane(3)),
        ]
    }

    #[inline(always)]
    fn films_of_pair(b: [&Self; 2]) -> [&Film; 4] {
        [&b[0].inner, &b[0].outer, &b[1].inner, &b[1].outer]
    }

    #[inline(always)]
    fn kinematics_of_pair(states: [(&BodyState, &BodyState, f64, f64); 2]) -> [FilmKinematics; 4] {
        let [(j0, r0, w0, wr0), (j1, r1, w1, wr1)] = states;
        let [a, b] = Self::film_kinematics(j0, r0, w0, wr0);
        let [c, d] = Self::film_kinematics(j1, r1, w1, wr1);
        [a, b, c, d]
    }

    /// The relative states of the inner and the outer film: both are evaluated at once, in
    /// two SIMD lanes.
    #[inline(always)]
    fn film_kinematics(
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
    ) -> [FilmKinematics; 2] {
        [
            Self::inner_kinematics(journal, ring, shaft_speed, ring_speed),
            Self::outer_kinematics(ring, ring_speed),
        ]
    }

    /// A seized ring: the outer film alone carries the journal.
    fn seized_response(o: FilmResponse) -> BushResponse {
        BushResponse {
            journal_force: [o.fx, o.fy],
            ring_force: [0.0, 0.0],
            housing_force: [-o.fx, -o.fy],
            journal_torque: o.torque_inner,
            ring_torque: 0.0,
            power_loss: o.power_loss,
            inner: FilmResponse::default(),
            outer: o,
        }
    }

    /// The ring between its two films.
    fn bush_response(i: FilmResponse, o: FilmResponse) -> BushResponse {
        BushResponse {
            journal_force: [i.fx, i.fy],
            ring_force: [o.fx - i.fx, o.fy - i.fy],
            housing_force: [-o.fx, -o.fy],
            journal_torque: i.torque_inner,
            ring_torque: i.torque_outer + o.torque_inner,
            power_loss: i.power_loss + o.power_loss,
            inner: i,
            outer: o,
        }
    }

    /// Jacobian of [F_journal_x, F_journal_y, F_ring_x, F_ring_y] with respect to
    /// [x_j, y_j, vx_j, vy_j, x_r, y_r, vx_r, vy_r] at fixed spins (analytic film Jacobians).
    /// When seized, the ring rows and columns are zero.
    pub fn force_jacobian(
        &self,
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
        opts: &FilmOptions,
    ) -> [[f64; 8]; 4] {
        let mut out = [[0.0; 8]; 4];
        if self.seized {
            let jo = self
                .outer
                .force_jacobian(&Self::outer_kinematics(journal, shaft_speed), opts);
            for r in 0..2 {
                out[r][..4].copy_from_slice(&jo[r]);
            }
            return out;
        }
        let ji = self.inner.force_jacobian(
            &Self::inner_kinematics(journal, ring, shaft_speed, ring_speed),
            opts,
        );
        let jo = self
            .outer
            .force_jacobian(&Self::outer_kinematics(ring, ring_speed), opts);
        for r in 0..2 {
            for c in 0..4 {
                out[r][c] = ji[r][c];
                out[r][c + 4] = -ji[r][c];
                out[r + 2][c] = -ji[r][c];
                out[r + 2][c + 4] = ji[r][c] + jo[r][c];
            }
        }
        out
    }

    /// Full Jacobian for an implicit integrator with the ring spin as a DOF:
    /// rows [F_journal_x, F_journal_y, F_ring_x, F_ring_y, T_ring, T_journal], columns
    /// [x_j, y_j, vx_j, vy_j, x_r, y_r, vx_r, vy_r, Omega_r] (shaft speed is an input).
    /// When seized, only the journal rows/columns (and T_journal) are non-zero.
    pub fn full_jacobian(
        &self,
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        ring_speed: f64,
        opts: &FilmOptions,
    ) -> [[f64; 9]; 6] {
        self.response_with_jacobian(journal, ring, shaft_speed, ring_speed, opts)
            .1
    }

    /// `full_jacobian` of a seized ring from the outer film's Jacobian.
    fn seized_jacobian(jo: &[[f64; 6]; 4]) -> [[f64; 9]; 6] {
        let mut out = [[0.0; 9]; 6];
        for c in 0..4 {
            out[0][c] = jo[0][c];
            out[1][c] = jo[1][c];
            out[5][c] = jo[2][c];
        }
        out
    }

    /// `full_jacobian` from the inner film's Jacobian (rows [Fx, Fy, T_on_journal, T_on_ring];
    /// columns relative state, Omega_j, Omega_r) and the outer film's (rows [Fx, Fy, T_on_ring,
    /// T_on_housing]; columns ring state, Omega_r, 0).
    #[inline(always)]
    fn bush_jacobian_into(ji: &[[f64; 6]; 4], jo: &[[f64; 6]; 4], out: &mut [[f64; 9]; 6]) {
        *out = [[0.0; 9]; 6];
        for c in 0..4 {
            for r in 0..2 {
                out[r][c] = ji[r][c];
                out[r][c + 4] = -ji[r][c];
                out[r + 2][c] = -ji[r][c];
                out[r + 2][c + 4] = ji[r][c] + jo[r][c];
            }
            out[4][c] = ji[3][c];
            out[4][c + 4] = -ji[3][c] + jo[2][c];
            out[5][c] = ji[2][c];
            out[5][c + 4] = -ji[2][c];
        }
        for r in 0..2 {
            out[r][8] = ji[r][5];
            out[r + 2][8] = jo[r][4] - ji[r][5];
        }
        out[4][8] = ji[3][5] + jo[2][4];
        out[5][8] = ji[2][5];
    }

    /// Steady ring speed at fixed positions: the root of the net ring torque (B2) for
    /// 0 < Omega_r < Omega_j (bisection, the torque falls monotonically through the bracket).
    pub fn balanced_ring_speed(
        &self,
        journal: &BodyState,
        ring: &BodyState,
        shaft_speed: f64,
        opts: &FilmOptions,
    ) -> Result<f64, BearingError> {
        check(
            "shaft_speed",
            shaft_speed,
            shaft_speed != 0.0,
            "non-zero rad/s",
        )?;
        let torque = |wr: f64| {
            self.response(journal, ring, shaft_speed, wr, opts)
                .ring_torque
                * shaft_speed.signum()
        };
        bisect_root(torque, 0.0, shaft_speed, "ring torque balance")
    }

    /// Static equilibrium of the bush under a journal load `load` along -y (and the ring's own
    /// weight `ring_weight` [N], carried by the outer film only). Ring speed per the element's
    /// mode; in torque-balance mode the inner and outer equilibria (closed-form, exact for the short
    /// film) and Omega_r are solved together by a nested solve: for a trial Omega_r both films
    /// are placed at their static positions and the net ring torque is driven to zero.
    pub fn static_equilibrium(
        &self,
        load: f64,
        ring_weight: f64,
        shaft_speed: f64,
        opts: &FilmOptions,
    ) -> Result<BushEquilibrium, BearingError> {
        check("load", load, load > 0.0, "W > 0 N")?;
        check(
            "ring_weight",
            ring_weight,
            ring_weight >= 0.0,
            "value >= 0 N",
        )?;
        check(
            "shaft_speed",
            shaft_speed,
            shaft_speed > 0.0,
            "> 0 rad/s (rotation x -> y)",
        )?;
        if self.seized {
            let outer = static_operating_point(&self.outer, load + ring_weight, shaft_speed, 0.0)?;
            return Ok(BushEquilibrium {
                ring_speed: shaft_speed,
                ring_speed_ratio: 1.0,
                journal: [outer.x, outer.y],
                ring: [outer.x, outer.y],
                inner: None,
                outer,
                ring_torque_residual: 0.0,
            });
        }
        let place =
            |wr: f64| -> Result<(StaticOperatingPoint, StaticOperatingPoint, f64), BearingError> {
                let inner = static_operating_point(&self.inner, load, shaft_speed, wr)?;
                let outer = static_operating_point(&self.outer, load + ring_weight, wr, 0.0)?;
                let ring = BodyState {
                    x: outer.x,
                    y: outer.y,
                    vx: 0.0,
                    vy: 0.0,
                };
                let journal = BodyState {
                    x: outer.x + inner.x,
                    y: outer.y + inner.y,
                    vx: 0.0,
                    vy: 0.0,
                };
                let t = self
                    .response(&journal, &ring, shaft_speed, wr, opts)
                    .ring_torque;
                Ok((inner, outer, t))
            };
        let wr = match self.ring_speed {
            RingSpeedMode::Ratio(r) => {
                check(
                    "ring_speed ratio",
                    r,
                    r > 0.0,
                    "ratio > 0 for a static equilibrium",
                )?;
                r * shaft_speed
            }
            RingSpeedMode::TorqueBalance => {
                // Omega_r -> 0 drives the outer film to eps -> 1; start just above zero.
                let torque = |wr: f64| place(wr).map(|p| p.2).unwrap_or(f64::NAN);
                bisect_root(
                    torque,
                    1e-9 * shaft_speed,
                    shaft_speed,
                    "floating-bush static ring speed",
                )?
            }
        };
        let (inner, outer, t) = place(wr)?;
        Ok(BushEquilibrium {
            ring_speed: wr,
            ring_speed_ratio: wr / shaft_speed,
            journal: [outer.x + inner.x, outer.y + inner.y],
            ring: [outer.x, outer.y],
            inner: Some(inner),
            outer,
            ring_torque_residual: t,
        })
    }
}

/// Root of f on [a, b] where f(a) > 0 > f(b) (or the reverse), bisection to rounding.
fn bisect_root(
    f: impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    what: &'static str,
) -> Result<f64, BearingError> {
    let (fa, fb) = (f(a), f(b));
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return Err(BearingError::NoConvergence {
            what,
            iterations: 0,
            residual: fa,
        });
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    let (mut lo, mut hi) = if fa > 0.0 { (a, b) } else { (b, a) };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid == lo || mid == hi {
            break;
        }
        let fm = f(mid);
        if !fm.is_finite() {
            return Err(BearingError::NoConvergence {
                what,
                iterations: 0,
                residual: fm,
            });
        }
        if fm > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod pair_tests {
    use super::*;

    fn bush(inner_clearance: f64, seized: bool) -> FloatingBushBearing {
        FloatingBushBearing {
            inner: Film::new(0.0053, 0.0053, inner_clearance, 0.008).unwrap(),
            outer: Film::new(0.0071, 0.0076, 50.8e-6, 0.012).unwrap(),
            ring_mass: 0.0046,
            ring_polar_inertia: 1.8e-7,
            ring_speed: RingSpeedMode::TorqueBalance,
            seized,
        }
    }

    fn body(x: f64, y: f64, vx: f64, vy: f64) -> BodyState {
        BodyState { x, y, vx, vy }
    }

    /// Two bushes in four lanes give exactly what each gives alone, also when one film is in
    /// contact and when one bush is seized (which falls back to the single evaluation).
    #[test]
    fn pair_is_bit_for_bit_each_bush_alone() {
        let opts = FilmOptions::default();
        let cases = [
            (bush(25.4e-6, false), bush(20e-6, false), 1e-5),
            (bush(25.4e-6, false), bush(20e-6, false), 5.5e-5),
            (bush(25.4e-6, false), bush(20e-6, true), 1e-5),
        ];
        for (a, b, jx) in cases {
            let j0 = body(jx, -8e-6, 0.03, -0.02);
            let r0 = body(6e-6, -20e-6, 0.01, 0.015);
            let j1 = body(-4e-6, 12e-6, -0.02, 0.01);
            let r1 = body(-10e-6, 9e-6, 0.004, -0.02);
            let states = [(&j0, &r0, 10_000.0, 2_900.0), (&j1, &r1, 10_000.0, 1_500.0)];
            let pair = FloatingBushBearing::response_pair([&a, &b], states, &opts);
            let mut jac = [[[0.0; 9]; 6]; 2];
            let [ja, jb] = &mut jac;
            let with =
                FloatingBushBearing::response_with_jacobian_pair([&a, &b], states, &opts, [ja, jb]);
            for (i, bush) in [&a, &b].into_iter().enumerate() {
                let (j, r, w, wr) = states[i];
                let alone = bush.response(j, r, w, wr, &opts);
                assert_eq!(format!("{:?}", pair[i]), format!("{alone:?}"));
                let (res, jac_alone) = bush.response_with_jacobian(j, r, w, wr, &opts);
                assert_eq!(format!("{:?}", with[i]), format!("{res:?}"));
                assert_eq!(format!("{:?}", jac[i]), format!("{jac_alone:?}"));
            }
        }
    }
}

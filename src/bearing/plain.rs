//! Plain (fixed-sleeve) short journal bearing element built from `model::PlainJournal`.

use super::coefficients::{static_operating_point, StaticOperatingPoint};
use super::error::BearingError;
use super::film::{Film, FilmKinematics, FilmOptions, FilmResponse};
use crate::model::PlainJournal;

/// A plain journal bearing: one short pi-film between the journal and the fixed housing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlainBearing {
    pub film: Film,
}

impl PlainBearing {
    /// Film radius = diameter / 2; the clearance is radial.
    pub fn from_model(p: &PlainJournal) -> Result<PlainBearing, BearingError> {
        let film = Film::new(0.5 * p.diameter, p.length, p.clearance, p.viscosity)?;
        Ok(PlainBearing { film })
    }

    /// Film response for the journal at (x, y, vx, vy) (relative to the fixed housing) spinning
    /// at `shaft_speed`. `fx, fy` act on the journal; the housing receives the opposite force.
    #[inline]
    pub fn response(
        &self,
        x: f64,
        y: f64,
        vx: f64,
        vy: f64,
        shaft_speed: f64,
        opts: &FilmOptions,
    ) -> FilmResponse {
        self.film
            .response(&kinematics(x, y, vx, vy, shaft_speed), opts)
    }

    /// d(Fx, Fy)/d(x, y, vx, vy) of the journal force.
    #[inline]
    pub fn force_jacobian(
        &self,
        x: f64,
        y: f64,
        vx: f64,
        vy: f64,
        shaft_speed: f64,
        opts: &FilmOptions,
    ) -> [[f64; 4]; 2] {
        self.film
            .force_jacobian(&kinematics(x, y, vx, vy, shaft_speed), opts)
    }

    /// Static equilibrium under a load `load` on the journal along -y (closed form, C.2).
    pub fn static_equilibrium(
        &self,
        load: f64,
        shaft_speed: f64,
    ) -> Result<StaticOperatingPoint, BearingError> {
        static_operating_point(&self.film, load, shaft_speed, 0.0)
    }
}

#[inline(always)]
fn kinematics(x: f64, y: f64, vx: f64, vy: f64, shaft_speed: f64) -> FilmKinematics {
    FilmKinematics {
        x,
        y,
        vx,
        vy,
        omega_inner: shaft_speed,
        omega_outer: 0.0,
    }
}

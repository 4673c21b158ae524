//! Campbell diagram: damped modes over a speed list, and the crossings of the whirl-frequency
//! curves with excitation orders (whirl = order * speed), interpolated linearly between speeds.

use super::eigen::{
    damped_modes, damped_modes_reduced, DampedModes, EigenOptions, ModalBasis, ReducedSystem,
    WhirlDirection,
};
use super::linear::LinearSystem;
use super::AnalysisError;

#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// Modes per speed (lowest whirl frequencies).
    pub n_modes: usize,
    /// Solve in the subspace of this many undamped modes (None: full system).
    pub reduction_modes: Option<usize>,
    /// Compute whirl directions (needs eigenvectors).
    pub directions: bool,
    /// Excitation orders for crossings (1.0 = synchronous).
    pub orders: Vec<f64>,
}

impl Default for CampbellOptions {
    fn default() -> Self {
        CampbellOptions {
            n_modes: 8,
            reduction_modes: None,
            directions: true,
            orders: vec![1.0],
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CampbellMode {
    pub whirl_rad_s: f64,
    pub log_dec: f64,
    pub damping_ratio: f64,
    pub direction: WhirlDirection,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CampbellPoint {
    pub speed_rad_s: f64,
    /// Ascending whirl frequency.
    pub modes: Vec<CampbellMode>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    pub order: f64,
    /// Index of the whirl curve (sorted by frequency at each speed).
    pub mode_index: usize,
    /// Interpolated speed where whirl = order * speed [rad/s].
    pub speed_rad_s: f64,
    pub whirl_rad_s: f64,
    /// Log decrement interpolated at the crossing.
    pub log_dec: f64,
    /// Direction at the nearer sampled speed.
    pub direction: WhirlDirection,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Campbell {
    pub points: Vec<CampbellPoint>,
    pub crossings: Vec<Crossing>,
}

/// The Campbell point of one speed's damped modes.
pub(super) fn summarise(m: &DampedModes) -> CampbellPoint {
    CampbellPoint {
        speed_rad_s: m.speed_rad_s,
        modes: m
            .modes
            .iter()
            .map(|d| CampbellMode {
                whirl_rad_s: d.whirl_rad_s,
                log_dec: d.log_dec,
                damping_ratio: d.damping_ratio,
                direction: d.direction,
            })
            .collect(),
    }
}

/// Campbell diagram of a system with speed-independent coefficients (only the gyroscopic term
/// changes with speed).
pub fn campbell(
    sys: &LinearSystem,
    speeds: &[f64],
    opts: &CampbellOptions,
) -> Result<Campbell, AnalysisError> {
    let reduced = match opts.reduction_modes {
        Some(m) => Some(ReducedSystem::new(sys, &ModalBasis::new(sys, m)?)),
        None => None,
    };
    let eo = EigenOptions {
        n_modes: opts.n_modes,
        shapes: opts.directions,
    };
    let mut points = Vec::with_capacity(speeds.len());
    for &w in speeds {
        let dm = match &reduced {
            Some(r) => r.damped_modes(sys, w, eo)?,
            None => damped_modes(sys, w, eo)?,
        };
        points.push(summarise(&dm));
    }
    Ok(Campbell {
        crossings: crossings(&points, &opts.orders),
        points,
    })
}

/// Campbell diagram where the system itself depends on speed (e.g. tabulated bearings): `system_at`
/// builds the linear system at each speed.
pub fn campbell_with<F>(
    mut system_at: F,
    speeds: &[f64],
    opts: &CampbellOptions,
) -> Result<Campbell, AnalysisError>
where
    F: FnMut(f64) -> Result<LinearSystem, AnalysisError>,
{
    let eo = EigenOptions {
        n_modes: opts.n_modes,
        shapes: opts.directions,
    };
    let mut points = Vec::with_capacity(speeds.len());
    for &w in speeds {
        let sys = system_at(w)?;
        let dm = match opts.reduction_modes {
            Some(m) => damped_modes_reduced(&sys, &ModalBasis::new(&sys, m)?, w, eo)?,
            None => damped_modes(&sys, w, eo)?,
        };
        points.push(summarise(&dm));
    }
    Ok(Campbell {
        crossings: crossings(&points, &opts.orders),
        points,
    })
}

/// Sign changes of whirl_k(speed) - order * speed between consecutive speeds. Curves are the
/// frequency-sorted modes; the set of crossing points is the same as for tracked modes.
pub fn crossings(points: &[CampbellPoint], orders: &[f64]) -> Vec<Crossing> {
    let mut out = Vec::new();
    for &order in orders {
        for w in points.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let n = a.modes.len().min(b.modes.len());
            for k in 0..n {
                let ga = a.modes[k].whirl_rad_s - order * a.speed_rad_s;
                let gb = b.modes[k].whirl_rad_s - order * b.speed_rad_s;
                if ga == 0.0 || (ga > 0.0) != (gb > 0.0) && gb != 0.0 {
                    let t = if ga == gb { 0.0 } else { ga / (ga - gb) };
                    let speed = a.speed_rad_s + t * (b.speed_rad_s - a.speed_rad_s);
                    let near = if t < 0.5 { &a.modes[k] } else { &b.modes[k] };
                    out.push(Crossing {
                        order,
                        mode_index: k,
                        speed_rad_s: speed,
                        whirl_rad_s: order * speed,
                        log_dec: a.modes[k].log_dec + t * (b.modes[k].log_dec - a.modes[k].log_dec),
                        direction: near.direction,
                    });
                }
            }
        }
    }
    out.sort_by(|x, y| {
        x.speed_rad_s
            .partial_cmp(&y.speed_rad_s)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    out
}

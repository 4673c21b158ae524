//! Stability map: damped modes of the rotor linearised about its static equilibrium at every
//! speed of a sweep (floating bushes with their rings as DOFs), the least stable mode per speed,
//! and the speeds where the rotor loses (or regains) linear stability.

use super::campbell::{campbell_with, CampbellMode, CampbellOptions};
use super::eigen::{damped_modes, damped_modes_reduced, DampedModes, EigenOptions, ModalBasis};
use super::equilibrium::{EquilibriumOptions, RotorEquilibrium};
use super::film_sweep::FilmSweepModel;
use super::linearise::{all_bearings_linear, linear_system_of_model};
use super::AnalysisError;
use crate::fe::Rotor;
use crate::model::RotorModel;

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityOptions {
    /// Modes per speed (lowest whirl frequencies).
    pub n_modes: usize,
    /// Reduced solve: with fluid films, a Craig-Bampton basis of the journals and this many
    /// fixed-interface shaft modes (see `FilmSweepModel`); with linear bearings only, this many
    /// undamped modes. None: full order.
    pub reduction_modes: Option<usize>,
    pub equilibrium: EquilibriumOptions,
}

impl Default for StabilityOptions {
    fn default() -> Self {
        StabilityOptions {
            n_modes: 8,
            reduction_modes: None,
            equilibrium: EquilibriumOptions::default(),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityPoint {
    pub speed_rad_s: f64,
    /// Ascending whirl frequency.
    pub modes: Vec<CampbellMode>,
    /// Index into `modes` of the smallest log decrement.
    pub least_stable: Option<usize>,
    /// Ring speed ratio of every free floating bush at the equilibrium (name, ratio).
    pub ring_speed_ratios: Vec<(String, f64)>,
}

impl StabilityPoint {
    pub fn min_log_dec(&self) -> Option<f64> {
        self.least_stable.map(|i| self.modes[i].log_dec)
    }
}

/// Where the smallest log decrement changes sign between two sampled speeds: by linear
/// interpolation (`stability_transitions`), refined by bisection on the map's own model
/// (`stability_map`, to `TRANSITION_TOLERANCE` of the speed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityTransition {
    pub speed_rad_s: f64,
    /// true: stable below, unstable above (onset); false: unstable below, stable above.
    pub onset: bool,
    /// Whirl frequency of the least stable mode there [rad/s] (at the nearer sampled speed before
    /// refinement, at the last bisection point after it).
    pub whirl_rad_s: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    pub points: Vec<StabilityPoint>,
    pub transitions: Vec<StabilityTransition>,
}

impl StabilityMap {
    /// Lowest speed of the sweep at which the rotor is linearly unstable: the first onset, or the
    /// first sampled speed if the rotor is already unstable there. None: stable throughout.
    pub fn onset_speed(&self) -> Option<f64> {
        let first = self.points.first()?;
        if first.min_log_dec().is_some_and(|d| d < 0.0) {
            return Some(first.speed_rad_s);
        }
        self.transitions
            .iter()
            .find(|t| t.onset)
            .map(|t| t.speed_rad_s)
    }
}

/// Relative width of the speed bracket a stability transition is bisected down to.
pub const TRANSITION_TOLERANCE: f64 = 1e-5;

/// Sign changes of the smallest log decrement between consecutive points, by linear
/// interpolation between them.
pub fn stability_transitions(points: &[StabilityPoint]) -> Vec<StabilityTransition> {
    let mut out = vec![];
    for w in points.windows(2) {
        let (Some(a), Some(b)) = (w[0].min_log_dec(), w[1].min_log_dec()) else {
            continue;
        };
        let onset = a >= 0.0 && b < 0.0;
        let recovery = a < 0.0 && b >= 0.0;
        if !(onset || recovery) {
            continue;
        }
        let t = if a != b { a / (a - b) } else { 0.5 };
        let near = if t < 0.5 { &w[0] } else { &w[1] };
        let whirl = near.least_stable.map_or(0.0, |i| near.modes[i].whirl_rad_s);
        out.push(StabilityTransition {
            speed_rad_s: w[0].speed_rad_s + t * (w[1].speed_rad_s - w[0].speed_rad_s),
            onset,
            whirl_rad_s: whirl,
        });
    }
    out
}

/// Stability map of `model` over `speeds` [rad/s] (every speed > 0 for fluid-film bearings).
pub fn stability_map(
    rotor: &Rotor,
    model: &RotorModel,
    speeds: &[f64],
    opts: &StabilityOptions,
) -> Result<StabilityMap, AnalysisError> {
    let ratio_list = |eq: &RotorEquilibrium| -> Vec<(String, f64)> {
        eq.bearings
            .iter()
            .filter_map(|b| b.ring_speed_ratio.map(|r| (b.name.clone(), r)))
            .collect()
    };
    let campbell_opts = CampbellOptions {
        n_modes: opts.n_modes,
        reduction_modes: opts.reduction_modes,
        directions: true,
        orders: vec![],
    };
    // Fluid films in a Craig-Bampton basis with the journals physical (exact coupling).
    let sweep = match opts.reduction_modes {
        Some(m) if !all_bearings_linear(model) => Some(FilmSweepModel::new(rotor, model, m)?),
        _ => None,
    };
    let (campbell, ratios) = match &sweep {
        Some(sweep) => {
            let (c, eqs) = sweep.campbell(speeds, &opts.equilibrium, &campbell_opts)?;
            (c, eqs.iter().map(ratio_list).collect::<Vec<_>>())
        }
        None => {
            let mut ratios: Vec<Vec<(String, f64)>> = Vec::with_capacity(speeds.len());
            let c = campbell_with(
                |w| {
                    let (sys, eq) = linear_system_of_model(rotor, model, w, &opts.equilibrium)?;
                    ratios.push(eq.as_ref().map(ratio_list).unwrap_or_default());
                    Ok(sys)
                },
                speeds,
                &campbell_opts,
            )?;
            (c, ratios)
        }
    };
    let points: Vec<StabilityPoint> = campbell
        .points
        .into_iter()
        .zip(ratios)
        .map(|(p, r)| {
            let least_stable = p
                .modes
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.log_dec.total_cmp(&b.1.log_dec))
                .map(|(i, _)| i);
            StabilityPoint {
                speed_rad_s: p.speed_rad_s,
                modes: p.modes,
                least_stable,
                ring_speed_ratios: r,
            }
        })
        .collect();
    // The modes at any speed, as the map computed them at its points.
    let eo = EigenOptions {
        n_modes: opts.n_modes,
        shapes: true,
    };
    let modes_at = |w: f64| -> Result<DampedModes, AnalysisError> {
        match &sweep {
            Some(sweep) => Ok(sweep.modes_at(w, &opts.equilibrium, eo)?.0),
            None => {
                let (sys, _) = linear_system_of_model(rotor, model, w, &opts.equilibrium)?;
                match opts.reduction_modes {
                    Some(m) => damped_modes_reduced(&sys, &ModalBasis::new(&sys, m)?, w, eo),
                    None => damped_modes(&sys, w, eo),
                }
            }
        }
    };
    let mut transitions = stability_transitions(&points);
    for (t, w) in transitions.iter_mut().zip(bracket_pairs(&points)) {
        *t = bisect_transition(&modes_at, w, *t)?;
    }
    Ok(StabilityMap {
        transitions,
        points,
    })
}

/// The (speed, least log dec) pairs around each sign change, in the order of
/// `stability_transitions`.
fn bracket_pairs(points: &[StabilityPoint]) -> Vec<[(f64, f64); 2]> {
    points
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0].min_log_dec()?, w[1].min_log_dec()?);
            ((a >= 0.0) != (b >= 0.0)).then_some([(w[0].speed_rad_s, a), (w[1].speed_rad_s, b)])
        })
        .collect()
}

/// Least log dec and the whirl of that mode.
fn least_stable(dm: &DampedModes) -> Option<(f64, f64)> {
    dm.modes
        .iter()
        .min_by(|a, b| a.log_dec.total_cmp(&b.log_dec))
        .map(|m| (m.log_dec, m.whirl_rad_s))
}

/// Bisect the bracket [lo, hi] of a sign change of the least log dec to
/// `TRANSITION_TOLERANCE`, then interpolate linearly inside the last bracket.
fn bisect_transition(
    modes_at: &dyn Fn(f64) -> Result<DampedModes, AnalysisError>,
    [(mut lo, mut a), (mut hi, mut b)]: [(f64, f64); 2],
    coarse: StabilityTransition,
) -> Result<StabilityTransition, AnalysisError> {
    let mut whirl = coarse.whirl_rad_s;
    while hi - lo > TRANSITION_TOLERANCE * hi {
        let mid = 0.5 * (lo + hi);
        let Some((d, wd)) = least_stable(&modes_at(mid)?) else {
            break;
        };
        whirl = wd;
        if (d >= 0.0) == (a >= 0.0) {
            (lo, a) = (mid, d);
        } else {
            (hi, b) = (mid, d);
        }
    }
    let t = if a != b { a / (a - b) } else { 0.5 };
    Ok(StabilityTransition {
        speed_rad_s: lo + t * (hi - lo),
        whirl_rad_s: whirl,
        ..coarse
    })
}

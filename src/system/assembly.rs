//! The machine as every analysis sees it, assembled once from the model and its FE rotor: the
//! supports (one bearing element each, seized rings folded onto their journals), the Alford
//! cross-coupling, the unbalances, rubs and probes, each at its shaft station.
//!
//! The transient system, the static equilibrium, its linearisation, the film sweep and the
//! harmonic-balance unbalance response all start from an [`Assembly`]; each only lays out its own
//! unknowns ([`Assembly::place_rings`]).

use faer::Mat;
use serde::Serialize;

use super::SystemError;
use crate::bearing::{Film, FloatingBushBearing, LinearTable, RingSpeedMode};
use crate::fe::{Dof, Rotor, StationItem, StationUnbalance};
use crate::model::{AlfordLaw, BearingKind, RotorModel};

/// What a bearing is, as far as the analyses are concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SupportKind {
    FloatingBush,
    /// Ring welded to the journal: a plain bearing with the outer film.
    SeizedBush,
    PlainJournal,
    Linear,
}

/// The bearing element of a support.
#[derive(Debug, Clone, PartialEq)]
pub enum SupportElement {
    /// Free ring between the inner (journal-ring) and outer (ring-housing) films. `ring` is the
    /// index of the ring x among the unknowns of the analysis (y follows), `spin` that of the
    /// ring spin in torque-balance mode (see [`Assembly::place_rings`]).
    FloatingBush {
        bush: FloatingBushBearing,
        ring: usize,
        spin: Option<usize>,
    },
    /// One film between the journal (spinning with the shaft) and the fixed housing: a plain
    /// journal, or the outer film of a seized bush.
    Film(Film),
    /// Tabulated linear coefficients against speed.
    Linear(LinearTable),
}

/// One bearing at its station.
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    pub name: String,
    pub station: usize,
    pub kind: SupportKind,
    pub element: SupportElement,
    /// Mass that moves with the journal: a seized ring's [kg] (else 0).
    pub journal_mass: f64,
}

impl Support {
    /// Unknown index of the free ring's x (y follows).
    pub fn ring(&self) -> Option<usize> {
        match &self.element {
            SupportElement::FloatingBush { ring, .. } => Some(*ring),
            _ => None,
        }
    }

    /// Unknown index of the ring spin (torque-balance mode).
    pub fn spin(&self) -> Option<usize> {
        match &self.element {
            SupportElement::FloatingBush { spin, .. } => *spin,
            _ => None,
        }
    }

    /// Mass of the free ring [kg] (0 without one).
    pub fn ring_mass(&self) -> f64 {
        match &self.element {
            SupportElement::FloatingBush { bush, .. } => bush.ring_mass,
            _ => 0.0,
        }
    }

    /// The floating bush of a free ring.
    pub fn bush(&self) -> Option<&FloatingBushBearing> {
        match &self.element {
            SupportElement::FloatingBush { bush, .. } => Some(bush),
            _ => None,
        }
    }
}

/// Alford (aerodynamic) cross-coupling at a station: the force on the rotor is -K q with
/// K = [[0, k], [-k, 0]] on (x, y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlfordCoupling {
    pub station: usize,
    /// Cross-coupled stiffness of the model [N/m] against speed.
    pub law: AlfordLaw,
    /// Whether the static equilibrium carries the coupling's force (else it acts on the motion
    /// about that equilibrium only: the linearised analyses and the transient's perturbation).
    pub acts_on_static_offset: bool,
}

impl AlfordCoupling {
    /// Cross-coupled stiffness at shaft speed `speed` [rad/s].
    #[inline]
    pub fn stiffness(&self, speed: f64) -> f64 {
        self.law.stiffness(speed)
    }
}

/// A rotor-to-housing rub at a station.
#[derive(Debug, Clone, PartialEq)]
pub struct StationRub {
    pub name: String,
    pub station: usize,
    /// Radial clearance [m].
    pub clearance: f64,
    /// Rotor radius at the contact [m].
    pub radius: f64,
    /// Penalty stiffness [N/m].
    pub contact_stiffness: f64,
    pub friction_coefficient: f64,
}

/// Where an analysis keeps its ring unknowns: from `base` on, `ring_len` slots per free ring
/// (x, y first), each ring's spin (torque-balance mode) right after its slots, or after all
/// rings with `spins_last`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RingLayout {
    pub base: usize,
    pub ring_len: usize,
    pub spins_last: bool,
}

/// The assembled machine (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// Model name (for messages).
    pub name: String,
    /// In model order; ring and spin indices count from 0 in the layout
    /// `RingLayout { base: 0, ring_len: 2, spins_last: false }`.
    pub supports: Vec<Support>,
    pub alford: Vec<AlfordCoupling>,
    pub unbalances: Vec<StationUnbalance>,
    pub rubs: Vec<StationRub>,
    pub probes: Vec<StationItem>,
}

/// A seized ring moves with its journal: the bush becomes a plain bearing with the outer film,
/// and the ring's mass joins the journal. The only place a seized ring is folded.
fn fold_seized_ring(bush: &FloatingBushBearing) -> (SupportElement, f64) {
    (SupportElement::Film(bush.outer), bush.ring_mass)
}

/// Adds the cross-coupling K = [[0, k], [-k, 0]] on the (x, y) pair starting at `ix` to `m`.
/// The only place the Alford stamp is written.
pub fn stamp_cross_coupling(m: &mut Mat<f64>, ix: usize, k: f64) {
    m[(ix, ix + 1)] += k;
    m[(ix + 1, ix)] -= k;
}

impl Assembly {
    /// The supports, couplings and loads of `model` at the stations of `rotor` (assembled from
    /// the same model). Every bearing element is validated here.
    pub fn new(model: &RotorModel, rotor: &Rotor) -> Result<Assembly, SystemError> {
        let mut supports = Vec::with_capacity(rotor.bearings.len());
        let mut next = 0;
        for sb in &rotor.bearings {
            let mb = model.bearings.get(sb.model_index).ok_or_else(|| {
                SystemError::Model(format!(
                    "bearing '{}': model index {} out of range (model does not match the rotor)",
                    sb.name, sb.model_index
                ))
            })?;
            let bad = |source| SystemError::Bearing {
                name: sb.name.clone(),
                source,
            };
            let (kind, element, journal_mass) = match &mb.kind {
                BearingKind::FloatingBush(fb) => {
                    let bush = FloatingBushBearing::from_model(fb).map_err(bad)?;
                    if bush.seized {
                        let (element, m) = fold_seized_ring(&bush);
                        (SupportKind::SeizedBush, element, m)
                    } else {
                        let ring = next;
                        next += 2;
                        let spin = (bush.ring_speed == RingSpeedMode::TorqueBalance).then(|| {
                            next += 1;
                            ring + 2
                        });
                        let element = SupportElement::FloatingBush { bush, ring, spin };
                        (SupportKind::FloatingBush, element, 0.0)
                    }
                }
                BearingKind::PlainJournal(p) => {
                    let film = Film::new(0.5 * p.diameter, p.length, p.clearance, p.viscosity)
                        .map_err(bad)?;
                    (SupportKind::PlainJournal, SupportElement::Film(film), 0.0)
                }
                BearingKind::Linear(lb) => {
                    let table = LinearTable::from_model(lb).map_err(bad)?;
                    (SupportKind::Linear, SupportElement::Linear(table), 0.0)
                }
            };
            supports.push(Support {
                name: sb.name.clone(),
                station: sb.station,
                kind,
                element,
                journal_mass,
            });
        }
        let alford = rotor
            .alford
            .iter()
            .map(|a| AlfordCoupling {
                station: a.station,
                law: a.law,
                acts_on_static_offset: a.acts_on_static_offset,
            })
            .collect();
        let mut rubs = Vec::with_capacity(model.rubs.len());
        for rb in &model.rubs {
            let station = rotor.station_at(rb.z).ok_or_else(|| {
                SystemError::Model(format!(
                    "rub '{}' at z = {} m is not at a station",
                    rb.name, rb.z
                ))
            })?;
            rubs.push(StationRub {
                name: rb.name.clone(),
                station,
                clearance: rb.clearance,
                radius: rb.radius,
                contact_stiffness: rb.contact_stiffness,
                friction_coefficient: rb.friction_coefficient,
            });
        }
        Ok(Assembly {
            name: model.name.clone(),
            supports,
            alford,
            unbalances: rotor.unbalances.clone(),
            rubs,
            probes: rotor.probes.clone(),
        })
    }

    /// Assemble the FE rotor of `model` and its assembly.
    pub fn of_model(model: &RotorModel) -> Result<(Rotor, Assembly), SystemError> {
        let rotor = Rotor::assemble(model)?;
        let assembly = Assembly::new(model, &rotor)?;
        Ok((rotor, assembly))
    }

    /// The supports with their ring and spin unknowns placed by `layout`, and the first index
    /// after the last ring unknown.
    pub fn place_rings(&self, layout: RingLayout) -> (Vec<Support>, usize) {
        let mut supports = self.supports.clone();
        let mut next = layout.base;
        for s in &mut supports {
            if let SupportElement::FloatingBush { ring, spin, .. } = &mut s.element {
                *ring = next;
                next += layout.ring_len;
                if spin.is_some() && !layout.spins_last {
                    *spin = Some(next);
                    next += 1;
                }
            }
        }
        if layout.spins_last {
            for s in &mut supports {
                if let SupportElement::FloatingBush { spin: Some(i), .. } = &mut s.element {
                    *i = next;
                    next += 1;
                }
            }
        }
        (supports, next)
    }

    /// Adds the Alford cross-coupling at shaft speed `speed` [rad/s] to `k`, a matrix over the
    /// FE DOFs (4 per station, possibly followed by further DOFs).
    pub fn stamp_alford(&self, k: &mut Mat<f64>, speed: f64) {
        for a in &self.alford {
            stamp_cross_coupling(k, 4 * a.station + Dof::X.offset(), a.stiffness(speed));
        }
    }

    /// As [`Assembly::stamp_alford`], only the couplings that act on the static offset: the
    /// stiffness the whole-rotor static equilibrium sees.
    pub fn stamp_static_alford(&self, k: &mut Mat<f64>, speed: f64) {
        for a in self.alford.iter().filter(|a| a.acts_on_static_offset) {
            stamp_cross_coupling(k, 4 * a.station + Dof::X.offset(), a.stiffness(speed));
        }
    }

    /// Whether any coupling changes with speed.
    pub fn alford_depends_on_speed(&self) -> bool {
        self.alford.iter().any(|a| a.law.depends_on_speed())
    }

    /// The Alford cross-coupling alone over `n` FE DOFs at `speed`.
    pub fn alford_matrix(&self, n: usize, speed: f64) -> Mat<f64> {
        let mut k = Mat::<f64>::zeros(n, n);
        self.stamp_alford(&mut k, speed);
        k
    }

    /// `mass` with every seized ring's mass on its journal's x and y.
    pub fn add_journal_masses(&self, mass: &mut Mat<f64>) {
        for s in self.supports.iter().filter(|s| s.journal_mass != 0.0) {
            for d in [Dof::X, Dof::Y] {
                let i = 4 * s.station + d.offset();
                mass[(i, i)] += s.journal_mass;
            }
        }
    }
}

/// Ring speed ratio to start from: the prescribed ratio, or the concentric torque balance.
pub fn starting_ring_speed_ratio(bush: &FloatingBushBearing) -> f64 {
    match bush.ring_speed {
        RingSpeedMode::Ratio(r) => r,
        RingSpeedMode::TorqueBalance => bush.concentric_ring_speed_ratio(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::reference_model;

    #[test]
    fn rings_are_placed_by_layout() {
        let mut model = reference_model();
        for b in &mut model.bearings {
            if let BearingKind::FloatingBush(fb) = &mut b.kind {
                fb.ring_speed = crate::model::RingSpeed::TorqueBalance;
            }
        }
        let (_, a) = Assembly::of_model(&model).unwrap();
        let (s, end) = a.place_rings(RingLayout {
            base: 10,
            ring_len: 4,
            spins_last: false,
        });
        assert_eq!((s[0].ring(), s[0].spin()), (Some(10), Some(14)));
        assert_eq!((s[1].ring(), s[1].spin()), (Some(15), Some(19)));
        assert_eq!(end, 20);
        let (s, end) = a.place_rings(RingLayout {
            base: 0,
            ring_len: 2,
            spins_last: true,
        });
        assert_eq!((s[0].ring(), s[0].spin()), (Some(0), Some(4)));
        assert_eq!((s[1].ring(), s[1].spin()), (Some(2), Some(5)));
        assert_eq!(end, 6);
        assert!(s[0].ring_mass() > 0.0);
    }

    #[test]
    fn a_seized_ring_moves_with_its_journal() {
        let mut model = reference_model();
        let BearingKind::FloatingBush(fb) = &mut model.bearings[0].kind else {
            panic!("the reference turbo has floating bushes")
        };
        fb.seized = true;
        let (m_ring, outer) = (fb.ring_mass, fb.outer_clearance);
        let (rotor, a) = Assembly::of_model(&model).unwrap();
        let s = &a.supports[0];
        assert_eq!(s.kind, SupportKind::SeizedBush);
        assert_eq!(s.journal_mass, m_ring);
        let SupportElement::Film(f) = &s.element else {
            panic!("a seized bush is a film")
        };
        assert_eq!(f.clearance, outer);
        let mut mass = rotor.mass.clone();
        a.add_journal_masses(&mut mass);
        let i = rotor.dof(s.station, Dof::Y);
        assert_eq!(mass[(i, i)], rotor.mass[(i, i)] + m_ring);
    }

    #[test]
    fn alford_stamp_is_skew() {
        let mut model = reference_model();
        model.alford = vec![crate::model::Alford::constant(model.bearings[0].z, 3.0e5)];
        let (rotor, a) = Assembly::of_model(&model).unwrap();
        let k = a.alford_matrix(rotor.n_dof(), 1000.0);
        let ix = rotor.dof(a.alford[0].station, Dof::X);
        assert_eq!((k[(ix, ix + 1)], k[(ix + 1, ix)]), (3.0e5, -3.0e5));
        assert_eq!(k[(ix, ix)], 0.0);
    }
}

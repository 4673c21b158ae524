//! Potential (strain) energy distribution of a mode over shaft elements, regions and bearings
//! (physics.md F): U = 1/2 phi^H K_sym phi per term, reported as fractions of the total.

use faer::c64;

use super::linear::{EnergyGroup, EnergyTerm};

#[derive(Debug, Clone, PartialEq, Default)]
pub struct EnergySplit {
    /// Fraction in all shaft elements.
    pub shaft: f64,
    /// Shaft fraction per named region (elements assigned by their mid-point), in region order.
    pub regions: Vec<(String, f64)>,
    /// Fraction per bearing (or film), by name.
    pub bearings: Vec<(String, f64)>,
    /// Other named terms.
    pub other: Vec<(String, f64)>,
    /// Fraction per shaft element, indexed like `Rotor::elements`.
    pub elements: Vec<f64>,
    /// Total potential energy 1/2 phi^H K_sym phi of the (normalised) mode.
    pub total: f64,
}

impl EnergySplit {
    /// Sum of all fractions (1 by construction unless the total is 0).
    pub fn sum(&self) -> f64 {
        self.shaft
            + self.bearings.iter().map(|b| b.1).sum::<f64>()
            + self.other.iter().map(|b| b.1).sum::<f64>()
    }

    pub fn bearing(&self, name: &str) -> Option<f64> {
        self.bearings.iter().find(|b| b.0 == name).map(|b| b.1)
    }

    pub fn region(&self, name: &str) -> Option<f64> {
        self.regions.iter().find(|b| b.0 == name).map(|b| b.1)
    }
}

fn add_named(list: &mut Vec<(String, f64)>, name: &str, v: f64) {
    match list.iter_mut().find(|e| e.0 == name) {
        Some(e) => e.1 += v,
        None => list.push((name.to_string(), v)),
    }
}

/// Energy split of the displacement vector `phi` (full system DOFs). `region_names` fixes the order
/// of the regions (every region appears, also with 0).
pub fn energy_split(terms: &[EnergyTerm], phi: &[c64], region_names: &[String]) -> EnergySplit {
    let mut values = Vec::with_capacity(terms.len());
    for t in terms {
        let n = t.dofs.len();
        let mut u = 0.0;
        for i in 0..n {
            let pi = phi[t.dofs[i]];
            for j in 0..n {
                let pj = phi[t.dofs[j]];
                // Re(conj(pi) * pj) * K_ij; the imaginary part cancels for symmetric K.
                u += t.stiffness_sym[i * n + j] * (pi.re * pj.re + pi.im * pj.im);
            }
        }
        values.push(0.5 * u);
    }
    let total: f64 = values.iter().sum();
    let scale = if total != 0.0 { 1.0 / total } else { 0.0 };
    let mut out = EnergySplit {
        total,
        ..Default::default()
    };
    for r in region_names {
        out.regions.push((r.clone(), 0.0));
    }
    for (t, &v) in terms.iter().zip(&values) {
        let f = v * scale;
        match &t.group {
            EnergyGroup::ShaftElement { element, region } => {
                out.shaft += f;
                if out.elements.len() <= *element {
                    out.elements.resize(element + 1, 0.0);
                }
                out.elements[*element] += f;
                if let Some(r) = region {
                    add_named(&mut out.regions, r, f);
                }
            }
            EnergyGroup::Bearing { name } => add_named(&mut out.bearings, name, f),
            EnergyGroup::Other { name } => add_named(&mut out.other, name, f),
        }
    }
    out
}

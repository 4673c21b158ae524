//! The linear rotor-bearing system of any model at a speed: linear bearings from their tables;
//! fluid-film bearings linearised about the whole-rotor static equilibrium, each floating-bush
//! ring kept as two explicit DOFs with its mass between the inner and outer films (physics.md
//! C.3), at the ring speed of the equilibrium (ring-spin perturbations are not a DOF here).

use super::equilibrium::{static_equilibrium, EquilibriumOptions, RotorEquilibrium, SupportKind};
use super::linear::{
    linear_system_at_speed, DofLabel, EnergyGroup, LinearSystem, LinearSystemBuilder,
};
use super::AnalysisError;
use crate::fe::{Dof, Rotor};
use crate::model::{BearingKind, RotorModel};
use crate::system::Assembly;

/// Body name of the ring of bearing `bearing` in DOF labels and mode shapes.
pub fn ring_body(bearing: &str) -> String {
    format!("{bearing} ring")
}

/// Whether every bearing of the model is a linear (tabulated) bearing, so no equilibrium is needed.
pub fn all_bearings_linear(model: &RotorModel) -> bool {
    model
        .bearings
        .iter()
        .all(|b| matches!(b.kind, BearingKind::Linear(_)))
}

/// The linear system at the static point `eq` (from `static_equilibrium` on the same model).
/// Alford cross-coupling of the model is included.
pub fn linear_system_at_equilibrium(
    rotor: &Rotor,
    model: &RotorModel,
    eq: &RotorEquilibrium,
) -> Result<LinearSystem, AnalysisError> {
    linear_system_of_assembly(rotor, &Assembly::new(model, rotor)?, eq)
}

/// The linear system of the machine `assembly` at its static point `eq`.
pub fn linear_system_of_assembly(
    rotor: &Rotor,
    assembly: &Assembly,
    eq: &RotorEquilibrium,
) -> Result<LinearSystem, AnalysisError> {
    let mut b = LinearSystemBuilder::new(rotor);
    if eq.bearings.len() != assembly.supports.len() {
        return Err(AnalysisError::new(format!(
            "equilibrium has {} bearings, the rotor {}",
            eq.bearings.len(),
            assembly.supports.len()
        )));
    }
    // All ring DOFs in one go (each addition regrows every matrix), in bearing order.
    let ring_labels: Vec<DofLabel> = assembly
        .supports
        .iter()
        .zip(&eq.bearings)
        .filter(|(_, be)| be.kind == SupportKind::FloatingBush)
        .flat_map(|(s, _)| {
            [Dof::X, Dof::Y].map(|dof| DofLabel {
                body: ring_body(&s.name),
                station: Some(s.station),
                dof,
            })
        })
        .collect();
    let mut ring_dofs = b.add_dofs(ring_labels).into_iter();
    for (s, be) in assembly.supports.iter().zip(&eq.bearings) {
        let journal = [rotor.dof(s.station, Dof::X), rotor.dof(s.station, Dof::Y)];
        let missing = |what: &str| {
            AnalysisError::new(format!(
                "bearing '{}': the equilibrium has no {what}",
                s.name
            ))
        };
        match be.kind {
            SupportKind::Linear => {
                let k = be.linear_stiffness.ok_or_else(|| missing("stiffness"))?;
                let c = be.linear_damping.ok_or_else(|| missing("damping"))?;
                b.add_bearing(&s.name, journal, k, c)?;
            }
            SupportKind::PlainJournal | SupportKind::SeizedBush => {
                let f = be.inner.ok_or_else(|| missing("film"))?;
                if be.kind == SupportKind::SeizedBush {
                    b.add_mass(&journal, s.journal_mass)?;
                }
                b.add_bearing(&s.name, journal, f.stiffness, f.damping)?;
            }
            SupportKind::FloatingBush => {
                let inner = be.inner.ok_or_else(|| missing("inner film"))?;
                let outer = be.outer.ok_or_else(|| missing("outer film"))?;
                let ring = match (ring_dofs.next(), ring_dofs.next()) {
                    (Some(x), Some(y)) => [x, y],
                    _ => return Err(missing("ring DOFs")),
                };
                b.add_mass(&ring, s.ring_mass())?;
                b.add_coupling(
                    EnergyGroup::Bearing {
                        name: format!("{} inner film", s.name),
                    },
                    journal,
                    Some(ring),
                    inner.stiffness,
                    inner.damping,
                )?;
                b.add_coupling(
                    EnergyGroup::Bearing {
                        name: format!("{} outer film", s.name),
                    },
                    ring,
                    None,
                    outer.stiffness,
                    outer.damping,
                )?;
            }
        }
    }
    for a in &assembly.alford {
        b.add_cross_coupling(a.station, a.stiffness(eq.speed_rad_s))?;
    }
    Ok(b.build())
}

/// The linear system of `model` at `speed`: straight from the tables when every bearing is
/// linear (no equilibrium), otherwise linearised about the static equilibrium (returned too).
pub fn linear_system_of_model(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
    opts: &EquilibriumOptions,
) -> Result<(LinearSystem, Option<RotorEquilibrium>), AnalysisError> {
    if all_bearings_linear(model) {
        return Ok((linear_system_at_speed(rotor, model, speed, &[])?, None));
    }
    let eq = static_equilibrium(rotor, model, speed, opts)?;
    let sys = linear_system_at_equilibrium(rotor, model, &eq)?;
    Ok((sys, Some(eq)))
}

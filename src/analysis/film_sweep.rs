//! Fast speed sweeps of a rotor on fluid-film bearings: the static equilibrium is solved at every
//! speed, and the damped modes in a Craig-Bampton basis built once, with the bearing journals kept
//! physical (the films, rings and linear bearings attach only there, so the coupling is exact and
//! only the shaft's own high modes are truncated). Shapes, directions and energies are expanded to
//! every DOF of the full linear system at that speed.

use faer::Mat;

use super::campbell::{crossings, summarise, Campbell, CampbellOptions};
use super::eigen::{DampedModes, EigenOptions, ReducedSystem};
use super::equilibrium::{
    static_equilibrium_of, EquilibriumOptions, RotorEquilibrium, StaticCondensation, SupportKind,
};
use super::linear::LinearSystem;
use super::linearise::linear_system_of_assembly;
use super::AnalysisError;
use crate::fe::{Dof, Rotor};
use crate::model::RotorModel;
use crate::system::reduction::craig_bampton;
use crate::system::Assembly;

/// Fixed-interface shaft modes of the speed sweeps on fluid films used by the CLI. On the
/// reference turbo 12 modes match the full-order lowest six modes as closely as 16 or 24 do
/// (whirl within 1.1e-3, `examples/bench_linear.rs`; 2e-3 asserted in
/// tests/equilibrium_validation.rs) and keep the 100-speed Campbell under 0.2 s.
pub const DEFAULT_SWEEP_MODES: usize = 12;

/// The speed-independent part of the reduced model.
#[derive(Debug, Clone)]
pub struct FilmSweepModel<'a> {
    rotor: &'a Rotor,
    assembly: Assembly,
    /// FE DOFs x reduced coordinates.
    t: Mat<f64>,
    /// T^T M T (with seized rings on their journals), T^T K T, T^T G T (the Alford coupling is
    /// added at each speed).
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    gyroscopic: Mat<f64>,
    /// Reduced index of every bearing's journal x (y follows).
    journal: Vec<usize>,
    /// Ring mass of every bearing (0 if it has no free ring).
    ring_mass: Vec<f64>,
    /// The equilibrium's journal condensation, factorised once.
    condensation: Option<StaticCondensation>,
}

impl<'a> FilmSweepModel<'a> {
    /// Basis of the journal translations (constraint modes) and `modes` fixed-interface modes.
    pub fn new(
        rotor: &'a Rotor,
        model: &RotorModel,
        modes: usize,
    ) -> Result<FilmSweepModel<'a>, AnalysisError> {
        Self::from_assembly(rotor, Assembly::new(model, rotor)?, modes)
    }

    /// As [`FilmSweepModel::new`] for the machine `assembly` on `rotor`.
    pub fn from_assembly(
        rotor: &'a Rotor,
        assembly: Assembly,
        modes: usize,
    ) -> Result<FilmSweepModel<'a>, AnalysisError> {
        let n = rotor.n_dof();
        let mut boundary = Vec::with_capacity(2 * assembly.supports.len());
        for s in &assembly.supports {
            boundary.push(rotor.dof(s.station, Dof::X));
            boundary.push(rotor.dof(s.station, Dof::Y));
        }
        let ring_mass = assembly.supports.iter().map(|s| s.ring_mass()).collect();
        // The linear system puts a seized ring on its journal: so does the basis.
        let mut mass = rotor.mass.clone();
        assembly.add_journal_masses(&mut mass);
        let translational: Vec<bool> = (0..n).map(|i| i % 4 < 2).collect();
        let red = craig_bampton(
            &mass,
            &rotor.stiffness,
            &rotor.gyroscopic,
            &boundary,
            modes,
            &translational,
        )
        .map_err(crate::system::SystemError::from)?;
        let t = red.t;
        let stiffness = red.stiffness;
        let journal = (0..assembly.supports.len())
            .map(|i| red.boundary[2 * i])
            .collect();
        let condensation = StaticCondensation::new(rotor, &assembly, 0.0);
        Ok(FilmSweepModel {
            rotor,
            assembly,
            mass: red.mass,
            stiffness,
            gyroscopic: red.gyroscopic,
            t,
            journal,
            ring_mass,
            condensation,
        })
    }

    /// Reduced coordinates (FE part + one (x, y) pair per free ring).
    pub fn reduced_dofs(&self) -> usize {
        self.t.ncols() + 2 * self.ring_mass.iter().filter(|m| **m > 0.0).count()
    }

    /// The full linear system at `eq` and its projection on the basis.
    pub fn reduce(
        &self,
        eq: &RotorEquilibrium,
    ) -> Result<(LinearSystem, ReducedSystem), AnalysisError> {
        let sys = linear_system_of_assembly(self.rotor, &self.assembly, eq)?;
        let n_fe = self.t.nrows();
        let nr_fe = self.t.ncols();
        let n_rings = sys.n_dof() - n_fe;
        let nr = nr_fe + n_rings;
        // Basis of the full system: blockdiag(T, I) (rings are appended after the FE DOFs).
        let basis = Mat::from_fn(sys.n_dof(), nr, |i, j| {
            if i < n_fe && j < nr_fe {
                self.t[(i, j)]
            } else if i >= n_fe && j >= nr_fe {
                f64::from(u8::from(i - n_fe == j - nr_fe))
            } else {
                0.0
            }
        });
        let grow = |m: &Mat<f64>| {
            Mat::from_fn(nr, nr, |i, j| {
                if i < nr_fe && j < nr_fe {
                    m[(i, j)]
                } else {
                    0.0
                }
            })
        };
        let mut mass = grow(&self.mass);
        let alford = self.assembly.alford_matrix(n_fe, eq.speed_rad_s);
        let mut stiffness = grow(&(&self.stiffness + self.t.transpose() * (&alford * &self.t)));
        let mut damping = Mat::<f64>::zeros(nr, nr);
        let gyroscopic = grow(&self.gyroscopic);
        // Films and linear bearings, in reduced coordinates (journal and ring DOFs are physical).
        let mut ring = nr_fe;
        for (ib, b) in eq.bearings.iter().enumerate() {
            let j = self.journal[ib];
            let mut couple =
                |a: usize, other: Option<usize>, k: &[[f64; 2]; 2], c: &[[f64; 2]; 2]| {
                    let mut ends = vec![(a, 1.0)];
                    if let Some(o) = other {
                        ends.push((o, -1.0));
                    }
                    for &(p, sp) in &ends {
                        for &(q, sq) in &ends {
                            for r in 0..2 {
                                for s in 0..2 {
                                    stiffness[(p + r, q + s)] += sp * sq * k[r][s];
                                    damping[(p + r, q + s)] += sp * sq * c[r][s];
                                }
                            }
                        }
                    }
                };
            let missing = || {
                AnalysisError::new(format!(
                    "bearing '{}': equilibrium without film data",
                    b.name
                ))
            };
            match b.kind {
                SupportKind::Linear => {
                    let k = b.linear_stiffness.ok_or_else(missing)?;
                    let c = b.linear_damping.ok_or_else(missing)?;
                    couple(j, None, &k, &c);
                }
                SupportKind::PlainJournal | SupportKind::SeizedBush => {
                    let f = b.inner.ok_or_else(missing)?;
                    couple(j, None, &f.stiffness, &f.damping);
                }
                SupportKind::FloatingBush => {
                    let (fi, fo) = (b.inner.ok_or_else(missing)?, b.outer.ok_or_else(missing)?);
                    couple(j, Some(ring), &fi.stiffness, &fi.damping);
                    couple(ring, None, &fo.stiffness, &fo.damping);
                    mass[(ring, ring)] += self.ring_mass[ib];
                    mass[(ring + 1, ring + 1)] += self.ring_mass[ib];
                    ring += 2;
                }
            }
        }
        if ring != nr {
            return Err(AnalysisError::new(format!(
                "ring DOFs disagree: {} in the system, {} placed",
                n_rings,
                ring - nr_fe
            )));
        }
        Ok((
            sys,
            ReducedSystem {
                basis,
                mass,
                damping,
                stiffness,
                gyroscopic,
            },
        ))
    }

    /// Equilibrium and damped modes at `speed`.
    pub fn modes_at(
        &self,
        speed: f64,
        equilibrium: &EquilibriumOptions,
        opts: EigenOptions,
    ) -> Result<(DampedModes, RotorEquilibrium), AnalysisError> {
        self.modes_from(speed, equilibrium, opts, None)
    }

    /// As `modes_at`, Newton started from `start` (the neighbouring speed of a sweep).
    fn modes_from(
        &self,
        speed: f64,
        equilibrium: &EquilibriumOptions,
        opts: EigenOptions,
        start: Option<&RotorEquilibrium>,
    ) -> Result<(DampedModes, RotorEquilibrium), AnalysisError> {
        let eq = static_equilibrium_of(
            self.rotor,
            &self.assembly,
            speed,
            equilibrium,
            start,
            self.condensation.as_ref(),
        )?;
        let (sys, red) = self.reduce(&eq)?;
        Ok((red.damped_modes(&sys, speed, opts)?, eq))
    }

    /// Campbell diagram over `speeds` (`opts.reduction_modes` is ignored: the basis is this one).
    pub fn campbell(
        &self,
        speeds: &[f64],
        equilibrium: &EquilibriumOptions,
        opts: &CampbellOptions,
    ) -> Result<(Campbell, Vec<RotorEquilibrium>), AnalysisError> {
        let eo = EigenOptions {
            n_modes: opts.n_modes,
            shapes: opts.directions,
        };
        let mut points = Vec::with_capacity(speeds.len());
        let mut eqs = Vec::with_capacity(speeds.len());
        for &w in speeds {
            let (dm, eq) = self.modes_from(w, equilibrium, eo, eqs.last())?;
            points.push(summarise(&dm));
            eqs.push(eq);
        }
        Ok((
            Campbell {
                crossings: crossings(&points, &opts.orders),
                points,
            },
            eqs,
        ))
    }
}

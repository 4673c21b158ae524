//! General linear rotor-bearing system M q'' + (C + Omega G) q' + (K + K_extra) q = 0, and a builder
//! from the FE rotor plus linear bearing coefficients. Extra DOFs (e.g. floating-ring translations)
//! can be appended and coupled to the shaft.

use faer::Mat;

use super::AnalysisError;
use crate::fe::{Dof, Rotor};
use crate::model::{BearingKind, LinearBearing, RotorModel};

/// What a DOF is: the body it belongs to, its station (if located on the shaft axis) and direction.
#[derive(Debug, Clone, PartialEq)]
pub struct DofLabel {
    /// "shaft" for FE rotor DOFs, otherwise a body name (e.g. "compressor_bearing ring").
    pub body: String,
    /// Shaft station the DOF sits at (rings: the station of their bearing).
    pub station: Option<usize>,
    pub dof: Dof,
}

/// Grouping of a stiffness term for strain-energy reports.
#[derive(Debug, Clone, PartialEq)]
pub enum EnergyGroup {
    /// A shaft element (index into `Rotor::elements`) and the region containing its mid-point.
    ShaftElement {
        element: usize,
        region: Option<String>,
    },
    /// A bearing (or a film of it) by name.
    Bearing { name: String },
    /// Anything else (named).
    Other { name: String },
}

/// A stiffness contribution on a few DOFs: U = 1/2 q^H K_sym q restricted to `dofs`.
#[derive(Debug, Clone)]
pub struct EnergyTerm {
    pub group: EnergyGroup,
    pub dofs: Vec<usize>,
    /// Symmetric part of the term's stiffness on `dofs` (row-major, dofs.len()^2).
    pub stiffness_sym: Vec<f64>,
}

/// Linear system matrices. `gyroscopic` is multiplied by the speed at solve time.
#[derive(Debug, Clone)]
pub struct LinearSystem {
    pub mass: Mat<f64>,
    pub damping: Mat<f64>,
    /// Symmetric structural stiffness (shaft).
    pub stiffness: Mat<f64>,
    pub gyroscopic: Mat<f64>,
    /// Non-symmetric extra stiffness: bearings, films, Alford cross-coupling.
    pub extra_stiffness: Mat<f64>,
    pub dofs: Vec<DofLabel>,
    /// Axial position of every shaft station [m].
    pub station_z: Vec<f64>,
    pub energy_terms: Vec<EnergyTerm>,
}

impl LinearSystem {
    pub fn n_dof(&self) -> usize {
        self.mass.nrows()
    }

    /// Total stiffness K + K_extra.
    pub fn total_stiffness(&self) -> Mat<f64> {
        &self.stiffness + &self.extra_stiffness
    }

    /// Index of the DOF of `body` at `station` in direction `dof`.
    pub fn find_dof(&self, body: &str, station: usize, dof: Dof) -> Option<usize> {
        self.dofs
            .iter()
            .position(|l| l.body == body && l.station == Some(station) && l.dof == dof)
    }
}

/// Builds a [`LinearSystem`]. Starts from the free rotor; bearings, couplings and extra DOFs are
/// added; `build` returns the system.
#[derive(Debug, Clone)]
pub struct LinearSystemBuilder {
    sys: LinearSystem,
}

fn grow(m: &Mat<f64>, n: usize) -> Mat<f64> {
    let old = m.nrows();
    Mat::from_fn(
        n,
        n,
        |i, j| if i < old && j < old { m[(i, j)] } else { 0.0 },
    )
}

impl LinearSystemBuilder {
    /// The free rotor (shaft + disks) without damping or bearings.
    pub fn new(rotor: &Rotor) -> Self {
        let n = rotor.n_dof();
        let mut dofs = Vec::with_capacity(n);
        for s in 0..rotor.n_stations() {
            for d in [Dof::X, Dof::Y, Dof::Alpha, Dof::Beta] {
                dofs.push(DofLabel {
                    body: "shaft".into(),
                    station: Some(s),
                    dof: d,
                });
            }
        }
        let energy_terms = rotor
            .elements
            .iter()
            .enumerate()
            .map(|(i, e)| EnergyTerm {
                group: EnergyGroup::ShaftElement {
                    element: i,
                    region: rotor.region_of(e.z_mid).map(str::to_string),
                },
                dofs: e.dofs().to_vec(),
                stiffness_sym: e.stiffness.iter().flatten().copied().collect(),
            })
            .collect();
        LinearSystemBuilder {
            sys: LinearSystem {
                mass: rotor.mass.clone(),
                damping: Mat::zeros(n, n),
                stiffness: rotor.stiffness.clone(),
                gyroscopic: rotor.gyroscopic.clone(),
                extra_stiffness: Mat::zeros(n, n),
                dofs,
                station_z: rotor.station_z.clone(),
                energy_terms,
            },
        }
    }

    /// Start from explicit matrices (e.g. a rigid body on springs). `stiffness` must be symmetric;
    /// its energy is reported as one term named "structure".
    pub fn from_matrices(
        mass: Mat<f64>,
        stiffness: Mat<f64>,
        gyroscopic: Mat<f64>,
        dofs: Vec<DofLabel>,
        station_z: Vec<f64>,
    ) -> Result<Self, AnalysisError> {
        let n = mass.nrows();
        if mass.ncols() != n
            || stiffness.nrows() != n
            || stiffness.ncols() != n
            || gyroscopic.nrows() != n
            || gyroscopic.ncols() != n
            || dofs.len() != n
        {
            return Err(AnalysisError::new(format!(
                "matrix sizes disagree: mass {}x{}, stiffness {}x{}, gyroscopic {}x{}, {} DOF labels",
                mass.nrows(),
                mass.ncols(),
                stiffness.nrows(),
                stiffness.ncols(),
                gyroscopic.nrows(),
                gyroscopic.ncols(),
                dofs.len()
            )));
        }
        let all: Vec<usize> = (0..n).collect();
        let k_sym = (0..n * n)
            .map(|ij| 0.5 * (stiffness[(ij / n, ij % n)] + stiffness[(ij % n, ij / n)]))
            .collect();
        Ok(LinearSystemBuilder {
            sys: LinearSystem {
                mass,
                damping: Mat::zeros(n, n),
                stiffness,
                gyroscopic,
                extra_stiffness: Mat::zeros(n, n),
                dofs,
                station_z,
                energy_terms: vec![EnergyTerm {
                    group: EnergyGroup::Other {
                        name: "structure".into(),
                    },
                    dofs: all,
                    stiffness_sym: k_sym,
                }],
            },
        })
    }

    pub fn n_dof(&self) -> usize {
        self.sys.n_dof()
    }

    /// Append DOFs (zero mass, stiffness, damping) and return their indices.
    pub fn add_dofs(&mut self, labels: Vec<DofLabel>) -> Vec<usize> {
        let old = self.sys.n_dof();
        let n = old + labels.len();
        let s = &mut self.sys;
        s.mass = grow(&s.mass, n);
        s.damping = grow(&s.damping, n);
        s.stiffness = grow(&s.stiffness, n);
        s.gyroscopic = grow(&s.gyroscopic, n);
        s.extra_stiffness = grow(&s.extra_stiffness, n);
        s.dofs.extend(labels);
        (old..n).collect()
    }

    fn check(&self, dofs: &[usize]) -> Result<(), AnalysisError> {
        let n = self.sys.n_dof();
        match dofs.iter().find(|&&d| d >= n) {
            Some(d) => Err(AnalysisError::new(format!(
                "DOF index {d} out of range (system has {n} DOFs)"
            ))),
            None => Ok(()),
        }
    }

    /// Add a point mass m on the DOFs (a ring's translations).
    pub fn add_mass(&mut self, dofs: &[usize], m: f64) -> Result<(), AnalysisError> {
        self.check(dofs)?;
        for &d in dofs {
            self.sys.mass[(d, d)] += m;
        }
        Ok(())
    }

    /// Linear bearing between the (x, y) DOFs `dofs` and ground: F = -K q - C q'.
    pub fn add_bearing(
        &mut self,
        name: &str,
        dofs: [usize; 2],
        k: [[f64; 2]; 2],
        c: [[f64; 2]; 2],
    ) -> Result<(), AnalysisError> {
        self.add_coupling(
            EnergyGroup::Bearing {
                name: name.to_string(),
            },
            dofs,
            None,
            k,
            c,
        )
    }

    /// Linear element between (x, y) DOFs `a` and `b` (or ground if None) acting on the relative
    /// motion d = q_a - q_b: F_a = -K d - C d', F_b = -F_a.
    pub fn add_coupling(
        &mut self,
        group: EnergyGroup,
        a: [usize; 2],
        b: Option<[usize; 2]>,
        k: [[f64; 2]; 2],
        c: [[f64; 2]; 2],
    ) -> Result<(), AnalysisError> {
        self.check(&a)?;
        if let Some(b) = b {
            self.check(&b)?;
        }
        if k.iter()
            .flatten()
            .chain(c.iter().flatten())
            .any(|v| !v.is_finite())
        {
            return Err(AnalysisError::new(format!(
                "{group:?}: non-finite coefficients K = {k:?}, C = {c:?}"
            )));
        }
        let mut dofs = a.to_vec();
        let mut sign = vec![1.0, 1.0];
        if let Some(b) = b {
            dofs.extend_from_slice(&b);
            sign.extend_from_slice(&[-1.0, -1.0]);
        }
        let nd = dofs.len();
        let mut ksym = vec![0.0; nd * nd];
        for i in 0..nd {
            for j in 0..nd {
                let s = sign[i] * sign[j];
                let (ii, jj) = (i % 2, j % 2);
                self.sys.extra_stiffness[(dofs[i], dofs[j])] += s * k[ii][jj];
                self.sys.damping[(dofs[i], dofs[j])] += s * c[ii][jj];
                ksym[i * nd + j] = s * 0.5 * (k[ii][jj] + k[jj][ii]);
            }
        }
        self.sys.energy_terms.push(EnergyTerm {
            group,
            dofs,
            stiffness_sym: ksym,
        });
        Ok(())
    }

    /// Alford-type cross-coupling at a shaft station: K = [[0, +k], [-k, 0]] on (x, y).
    pub fn add_cross_coupling(&mut self, station: usize, k: f64) -> Result<(), AnalysisError> {
        let x = 4 * station;
        self.check(&[x, x + 1])?;
        crate::system::assembly::stamp_cross_coupling(&mut self.sys.extra_stiffness, x, k);
        Ok(())
    }

    pub fn build(self) -> LinearSystem {
        self.sys
    }
}

/// Externally supplied linearised coefficients of one model bearing (e.g. a floating bush reduced
/// to the journal), F = -K q - C q' at the journal.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingCoefficients {
    pub name: String,
    pub k: [[f64; 2]; 2],
    pub c: [[f64; 2]; 2],
}

/// Coefficients of a tabulated linear bearing at `speed`: linear interpolation in speed, held
/// constant outside the table.
pub fn interpolate_linear_bearing(
    b: &LinearBearing,
    speed: f64,
) -> Option<([[f64; 2]; 2], [[f64; 2]; 2])> {
    let t = &b.table;
    let first = t.first()?;
    let last = t.last()?;
    if t.len() == 1 || speed <= first.speed {
        return Some((first.k, first.c));
    }
    if speed >= last.speed {
        return Some((last.k, last.c));
    }
    let i = t
        .windows(2)
        .position(|w| speed >= w[0].speed && speed <= w[1].speed)?;
    let (a, b) = (&t[i], &t[i + 1]);
    let span = b.speed - a.speed;
    let w = if span > 0.0 {
        (speed - a.speed) / span
    } else {
        0.0
    };
    let mut k = [[0.0; 2]; 2];
    let mut c = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            k[i][j] = a.k[i][j] + w * (b.k[i][j] - a.k[i][j]);
            c[i][j] = a.c[i][j] + w * (b.c[i][j] - a.c[i][j]);
        }
    }
    Some((k, c))
}

/// The model's linear system at `speed` [rad/s]: rotor + every bearing (model `Linear` bearings
/// interpolated at the speed; other kinds taken from `external`, which also overrides a linear
/// bearing of the same name) + the model's Alford cross-coupling.
pub fn linear_system_at_speed(
    rotor: &Rotor,
    model: &RotorModel,
    speed: f64,
    external: &[BearingCoefficients],
) -> Result<LinearSystem, AnalysisError> {
    let mut b = LinearSystemBuilder::new(rotor);
    for sb in &rotor.bearings {
        let mb = model.bearings.get(sb.model_index).ok_or_else(|| {
            AnalysisError::new(format!(
                "bearing '{}': model index {} out of range (model does not match the rotor)",
                sb.name, sb.model_index
            ))
        })?;
        let (k, c) = if let Some(e) = external.iter().find(|e| e.name == sb.name) {
            (e.k, e.c)
        } else {
            match &mb.kind {
                BearingKind::Linear(lb) => interpolate_linear_bearing(lb, speed)
                    .ok_or_else(|| AnalysisError::new(format!("bearing '{}': empty coefficient table (need >= 1 row)", sb.name)))?,
                _ => {
                    return Err(AnalysisError::new(format!(
                        "bearing '{}' is not a linear bearing: supply its linearised K and C (BearingCoefficients)",
                        sb.name
                    )))
                }
            }
        };
        b.add_bearing(&sb.name, [4 * sb.station, 4 * sb.station + 1], k, c)?;
    }
    for a in &rotor.alford {
        b.add_cross_coupling(a.station, a.law.stiffness(speed))?;
    }
    Ok(b.build())
}

/// Rotor on isotropic bearings (stiffness k, damping c in x and y) at every bearing station, with
/// the rotor's Alford cross-coupling at the speed `alford_at` [rad/s] if given.
pub fn isotropic_bearing_system(
    rotor: &Rotor,
    k: f64,
    c: f64,
    alford_at: Option<f64>,
) -> Result<LinearSystem, AnalysisError> {
    let mut b = LinearSystemBuilder::new(rotor);
    for sb in &rotor.bearings {
        b.add_bearing(
            &sb.name,
            [4 * sb.station, 4 * sb.station + 1],
            [[k, 0.0], [0.0, k]],
            [[c, 0.0], [0.0, c]],
        )?;
    }
    if let Some(speed) = alford_at {
        for a in &rotor.alford {
            b.add_cross_coupling(a.station, a.law.stiffness(speed))?;
        }
    }
    Ok(b.build())
}

//! Assembly of the free rotor (shaft elements + rigid disks) from a `RotorModel`.

use faer::Mat;

use super::disk::disk_matrices;
use super::element::{timoshenko_element, Mat8, Section};
use crate::model::{AlfordLaw, Region, RotorModel};

/// Node degree of freedom. DOF index = 4 * station + {X: 0, Y: 1, Alpha: 2, Beta: 3}.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    X,
    Y,
    /// Rotation about x, = -dy/dz.
    Alpha,
    /// Rotation about y, = +dx/dz.
    Beta,
}

impl Dof {
    pub fn offset(self) -> usize {
        match self {
            Dof::X => 0,
            Dof::Y => 1,
            Dof::Alpha => 2,
            Dof::Beta => 3,
        }
    }
}

/// Error of the FE layer: the offending item and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{item}: {message}")]
pub struct FeError {
    /// The model item, e.g. "disk 'turbine_wheel'" or "shaft section 'mid_shaft'".
    pub item: String,
    pub message: String,
}

fn fe_error(item: String, message: String) -> FeError {
    FeError { item, message }
}

/// A shaft element of the assembled rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftElement {
    /// Station at the left end (the right end is `left_station + 1`).
    pub left_station: usize,
    pub length: f64,
    pub z_mid: f64,
    /// 8x8 element stiffness on [x1, y1, a1, b1, x2, y2, a2, b2].
    pub stiffness: Mat8,
    pub mass: Mat8,
    pub gyroscopic: Mat8,
    /// Label of the shaft section the element belongs to.
    pub section: String,
    pub section_index: usize,
    /// Shear parameter of the element.
    pub phi: f64,
}

impl ShaftElement {
    /// Global DOF indices of the element's 8 DOFs.
    pub fn dofs(&self) -> [usize; 8] {
        let b = 4 * self.left_station;
        [b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6, b + 7]
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct StationDisk {
    pub name: String,
    pub station: usize,
    pub mass: f64,
    pub polar_inertia: f64,
    pub transverse_inertia: f64,
    pub gyroscopic_factor: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StationBearing {
    pub name: String,
    pub station: usize,
    /// Index of the bearing in `RotorModel::bearings`.
    pub model_index: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StationAlford {
    pub station: usize,
    /// Cross-coupled stiffness [N/m] against speed, K = [[0, +k], [-k, 0]].
    pub law: AlfordLaw,
    pub acts_on_static_offset: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StationUnbalance {
    pub station: usize,
    pub magnitude: f64,
    pub phase: f64,
}

/// A named item resolved to a station (probes).
#[derive(Debug, Clone, PartialEq)]
pub struct StationItem {
    pub name: String,
    pub station: usize,
}

/// The free rotor: shaft + rigid disks, no bearings.
#[derive(Debug, Clone)]
pub struct Rotor {
    pub name: String,
    /// Axial position of every station [m].
    pub station_z: Vec<f64>,
    /// n_dof x n_dof, DOF index = 4 * station + {0: x, 1: y, 2: alpha, 3: beta}.
    pub mass: Mat<f64>,
    /// Shaft bending stiffness only (no bearings).
    pub stiffness: Mat<f64>,
    /// Skew-symmetric gyroscopic matrix, multiplies Omega q'.
    pub gyroscopic: Mat<f64>,
    pub elements: Vec<ShaftElement>,
    pub disks: Vec<StationDisk>,
    pub bearings: Vec<StationBearing>,
    pub alford: Vec<StationAlford>,
    pub unbalances: Vec<StationUnbalance>,
    pub probes: Vec<StationItem>,
    pub regions: Vec<Region>,
    /// Polar moment of inertia of the whole rotor about its axis [kg m^2]: the shaft elements'
    /// rho J L (J the polar second moment of the mass-carrying section) plus every disk's polar
    /// inertia, at full value (the disks' gyroscopic factor scales their gyroscopic matrices
    /// only). The spin inertia of the free-shaft torque balance.
    pub polar_moment: f64,
}

fn check_positive(item: &str, field: &str, value: f64) -> Result<(), FeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(fe_error(
            item.to_string(),
            format!("{field} = {value} must be finite and > 0"),
        ))
    }
}

fn check_non_negative(item: &str, field: &str, value: f64) -> Result<(), FeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(fe_error(
            item.to_string(),
            format!("{field} = {value} must be finite and >= 0"),
        ))
    }
}

impl Rotor {
    /// Assemble M, K (shaft only) and G from the model and resolve every located item to a station.
    pub fn assemble(model: &RotorModel) -> Result<Rotor, FeError> {
        if model.shaft.is_empty() {
            return Err(fe_error(
                "shaft".into(),
                "the model has no shaft sections (need >= 1)".into(),
            ));
        }
        for s in &model.shaft {
            let item = format!("shaft section '{}'", s.label);
            check_positive(&item, "length", s.length)?;
            if s.elements == 0 {
                return Err(fe_error(item, "elements = 0 must be >= 1".into()));
            }
            check_positive(&item, "outer_diameter", s.outer_diameter)?;
            check_non_negative(&item, "inner_diameter", s.inner_diameter)?;
            if !(s.stiffness_diameter.is_finite()
                && s.stiffness_diameter > s.inner_diameter
                && s.stiffness_diameter <= s.outer_diameter * (1.0 + 1e-12))
            {
                return Err(fe_error(
                    item,
                    format!(
                        "stiffness_diameter = {} m must satisfy inner_diameter ({} m) < stiffness_diameter <= outer_diameter ({} m)",
                        s.stiffness_diameter, s.inner_diameter, s.outer_diameter
                    ),
                ));
            }
            let mitem = format!("{item} material '{}'", s.material.name);
            check_positive(&mitem, "youngs_modulus", s.material.youngs_modulus)?;
            check_positive(&mitem, "shear_modulus", s.material.shear_modulus)?;
            check_non_negative(&mitem, "density", s.material.density)?;
            let nu = s.material.poisson_ratio();
            if !(nu > -1.0 && nu <= 0.5) {
                return Err(fe_error(
                    mitem,
                    format!("Poisson ratio E/(2G) - 1 = {nu} must be in (-1, 0.5]"),
                ));
            }
        }

        let station_z = model.station_positions();
        let n_st = station_z.len();
        let n = 4 * n_st;
        let mut mass = Mat::<f64>::zeros(n, n);
        let mut stiffness = Mat::<f64>::zeros(n, n);
        let mut gyroscopic = Mat::<f64>::zeros(n, n);

        let mut elements = Vec::new();
        let mut station = 0;
        let mut polar_moment = 0.0;
        for (si, s) in model.shaft.iter().enumerate() {
            let le = s.length / s.elements as f64;
            let section = Section {
                outer_diameter: s.outer_diameter,
                inner_diameter: s.inner_diameter,
                stiffness_diameter: s.stiffness_diameter,
                youngs_modulus: s.material.youngs_modulus,
                shear_modulus: s.material.shear_modulus,
                density: s.material.density,
            };
            let em = timoshenko_element(&section, le);
            // Polar second moment = 2 x the diametral one.
            polar_moment += section.density * 2.0 * section.mass_inertia() * s.length;
            for _ in 0..s.elements {
                let el = ShaftElement {
                    left_station: station,
                    length: le,
                    z_mid: 0.5 * (station_z[station] + station_z[station + 1]),
                    stiffness: em.stiffness,
                    mass: em.mass,
                    gyroscopic: em.gyroscopic,
                    section: s.label.clone(),
                    section_index: si,
                    phi: em.phi,
                };
                let d = el.dofs();
                for i in 0..8 {
                    for j in 0..8 {
                        mass[(d[i], d[j])] += em.mass[i][j];
                        stiffness[(d[i], d[j])] += em.stiffness[i][j];
                        gyroscopic[(d[i], d[j])] += em.gyroscopic[i][j];
                    }
                }
                elements.push(el);
                station += 1;
            }
        }

        let mut rotor = Rotor {
            name: model.name.clone(),
            station_z,
            mass,
            stiffness,
            gyroscopic,
            elements,
            disks: Vec::new(),
            bearings: Vec::new(),
            alford: Vec::new(),
            unbalances: Vec::new(),
            probes: Vec::new(),
            regions: Vec::new(),
            polar_moment,
        };

        for d in &model.disks {
            let item = format!("disk '{}'", d.name);
            let st = rotor.require_station(&item, d.z)?;
            check_non_negative(&item, "mass", d.mass)?;
            check_non_negative(&item, "polar_inertia", d.polar_inertia)?;
            check_non_negative(&item, "transverse_inertia", d.transverse_inertia)?;
            if !d.gyroscopic_factor.is_finite() || d.gyroscopic_factor < 0.0 {
                return Err(fe_error(
                    item,
                    format!(
                        "gyroscopic_factor = {} must be finite and >= 0",
                        d.gyroscopic_factor
                    ),
                ));
            }
            let dm = disk_matrices(
                d.mass,
                d.transverse_inertia,
                d.polar_inertia,
                d.gyroscopic_factor,
            );
            let b = 4 * st;
            for i in 0..4 {
                for j in 0..4 {
                    rotor.mass[(b + i, b + j)] += dm.mass[i][j];
                    rotor.gyroscopic[(b + i, b + j)] += dm.gyroscopic[i][j];
                }
            }
            rotor.polar_moment += d.polar_inertia;
            rotor.disks.push(StationDisk {
                name: d.name.clone(),
                station: st,
                mass: d.mass,
                polar_inertia: d.polar_inertia,
                transverse_inertia: d.transverse_inertia,
                gyroscopic_factor: d.gyroscopic_factor,
            });
        }
        for (i, b) in model.bearings.iter().enumerate() {
            let st = rotor.require_station(&format!("bearing '{}'", b.name), b.z)?;
            rotor.bearings.push(StationBearing {
                name: b.name.clone(),
                station: st,
                model_index: i,
            });
        }
        for (i, a) in model.alford.iter().enumerate() {
            let item = format!("alford[{i}]");
            let st = rotor.require_station(&item, a.z)?;
            let law = a.law;
            if !law.k.is_finite() {
                return Err(fe_error(item, format!("k = {} must be finite", law.k)));
            }
            if let Some(w) = law.reference_speed {
                if !(w.is_finite() && w > 0.0) {
                    return Err(fe_error(
                        item,
                        format!("reference_speed = {w} rad/s must be finite and > 0"),
                    ));
                }
            }
            if !(law.exponent.is_finite() && law.exponent >= 0.0) {
                return Err(fe_error(
                    item,
                    format!("exponent = {} must be finite and >= 0", law.exponent),
                ));
            }
            rotor.alford.push(StationAlford {
                station: st,
                law,
                acts_on_static_offset: a.acts_on_static_offset,
            });
        }
        for (i, u) in model.unbalances.iter().enumerate() {
            let st = rotor.require_station(&format!("unbalance[{i}]"), u.z)?;
            rotor.unbalances.push(StationUnbalance {
                station: st,
                magnitude: u.magnitude,
                phase: u.phase,
            });
        }
        for p in &model.probes {
            let st = rotor.require_station(&format!("probe '{}'", p.name), p.z)?;
            rotor.probes.push(StationItem {
                name: p.name.clone(),
                station: st,
            });
        }
        for r in &model.regions {
            if !(r.from.is_finite() && r.to.is_finite() && r.from < r.to) {
                return Err(fe_error(
                    format!("region '{}'", r.name),
                    format!("from = {} m, to = {} m: need from < to", r.from, r.to),
                ));
            }
            rotor.regions.push(r.clone());
        }
        Ok(rotor)
    }

    pub fn n_dof(&self) -> usize {
        4 * self.station_z.len()
    }

    pub fn n_stations(&self) -> usize {
        self.station_z.len()
    }

    pub fn dof(&self, station: usize, d: Dof) -> usize {
        4 * station + d.offset()
    }

    /// Total shaft length [m].
    pub fn length(&self) -> f64 {
        self.station_z.last().copied().unwrap_or(0.0)
    }

    /// Station at axial position z (tolerance 1e-6 of the shaft length, at least 1 nm).
    pub fn station_at(&self, z: f64) -> Option<usize> {
        let tol = (1e-6 * self.length()).max(1e-9);
        self.station_z.iter().position(|&s| (s - z).abs() <= tol)
    }

    /// Name of the region containing axial position z (first match), if any.
    pub fn region_of(&self, z: f64) -> Option<&str> {
        self.regions
            .iter()
            .find(|r| z >= r.from && z <= r.to)
            .map(|r| r.name.as_str())
    }

    fn require_station(&self, item: &str, z: f64) -> Result<usize, FeError> {
        if let Some(s) = self.station_at(z) {
            return Ok(s);
        }
        if !z.is_finite() {
            return Err(fe_error(
                item.to_string(),
                format!("z = {z} is not a finite axial position"),
            ));
        }
        let upper = self.station_z.iter().position(|&s| s > z);
        let hint = match upper {
            Some(0) => format!("it is before the first station 0 (z = {:.6} m)", self.station_z[0]),
            None => format!(
                "it is beyond the last station {} (z = {:.6} m)",
                self.station_z.len() - 1,
                self.length()
            ),
            Some(u) => format!(
                "nearest stations {} (z = {:.6} m) and {} (z = {:.6} m); refine the shaft sections so a station falls there",
                u - 1,
                self.station_z[u - 1],
                u,
                self.station_z[u]
            ),
        };
        Err(fe_error(
            item.to_string(),
            format!("at z = {z:.6} m is not at a station; {hint}"),
        ))
    }
}

//! The rotor-bearing model as plain data in SI units.
//!
//! This is what the model-file parser produces and what every physics layer consumes. Nothing here
//! knows about units of the file, TOML, FMI or the CLI. Axial positions `z` are measured from
//! station 1 (the compressor-nut end of the reference turbocharger) towards the turbine.
//!
//! Frames and signs follow `physics.md` section 0: x horizontal, y up, spin positive from x to y.

use crate::model::viscosity::OilError;
use crate::model::viscosity::WaltherOil;
use serde::{Deserialize, Serialize};

const KELVIN: f64 = 273.15;

/// Isotropic linear-elastic shaft material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Material {
    pub name: String,
    /// Young's modulus [Pa].
    pub youngs_modulus: f64,
    /// Shear modulus [Pa].
    pub shear_modulus: f64,
    /// Density [kg/m^3].
    pub density: f64,
}

impl Material {
    /// Poisson's ratio implied by E and G (used by Cowper's shear factor).
    pub fn poisson_ratio(&self) -> f64 {
        self.youngs_modulus / (2.0 * self.shear_modulus) - 1.0
    }
}

/// A shaft section of constant cross-section, meshed into `elements` equal Timoshenko elements.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftSection {
    pub label: String,
    /// Axial length [m].
    pub length: f64,
    /// Outer diameter used for mass and inertia [m].
    pub outer_diameter: f64,
    /// Bore diameter [m] (0 for a solid shaft).
    pub inner_diameter: f64,
    /// Outer diameter used for stiffness [m]. Equal to `outer_diameter` for an ordinary section;
    /// smaller for a section that adds mass but not stiffness (a shrunk-on hub that loosens at
    /// speed). Must satisfy inner_diameter < stiffness_diameter <= outer_diameter.
    pub stiffness_diameter: f64,
    pub material: Material,
    /// Number of equal elements (>= 1).
    pub elements: usize,
}

/// Rigid disk lumped at a station.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Disk {
    pub name: String,
    /// Axial position [m]; must coincide with a station.
    pub z: f64,
    /// Mass [kg].
    pub mass: f64,
    /// Polar moment of inertia [kg m^2].
    pub polar_inertia: f64,
    /// Transverse (diametral) moment of inertia [kg m^2].
    pub transverse_inertia: f64,
    /// Factor applied to the polar moment in the gyroscopic matrix only (1.0 = full; the source
    /// paper uses 0.8 for the compressor wheel).
    pub gyroscopic_factor: f64,
}

/// One row of linear bearing coefficients, F = -K q - C q' on the journal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearCoefficients {
    /// Shaft speed this row applies to [rad/s].
    pub speed: f64,
    /// Stiffness [[kxx, kxy], [kyx, kyy]] [N/m].
    pub k: [[f64; 2]; 2],
    /// Damping [[cxx, cxy], [cyx, cyy]] [N s/m].
    pub c: [[f64; 2]; 2],
}

/// Linear bearing: constant (one row) or tabulated against speed (rows sorted by speed,
/// interpolated linearly, held constant outside the table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearBearing {
    pub table: Vec<LinearCoefficients>,
}

/// How the ring of a floating bush spins.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RingSpeed {
    /// Ring speed = ratio * shaft speed (the source paper uses 0.20).
    Ratio(f64),
    /// Ring spin is a degree of freedom driven by the film torques (physics.md B.2).
    TorqueBalance,
}

/// Full-floating ring (floating bush) bearing: inner film journal-to-ring, outer film ring-to-housing.
/// All clearances are RADIAL.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FloatingBush {
    /// Journal (shaft) diameter = ring bore [m]. Inner film radius R_i = journal_diameter / 2.
    pub journal_diameter: f64,
    /// Inner film axial length [m].
    pub inner_length: f64,
    /// Inner film radial clearance [m].
    pub inner_clearance: f64,
    /// Ring outside diameter [m]. Outer film radius R_o = ring_outer_diameter / 2.
    pub ring_outer_diameter: f64,
    /// Outer film axial length [m].
    pub outer_length: f64,
    /// Outer film radial clearance [m].
    pub outer_clearance: f64,
    /// Ring mass [kg].
    pub ring_mass: f64,
    /// Ring polar moment of inertia [kg m^2].
    pub ring_polar_inertia: f64,
    /// Inner film dynamic viscosity [Pa s].
    pub inner_viscosity: f64,
    /// Outer film dynamic viscosity [Pa s].
    pub outer_viscosity: f64,
    pub ring_speed: RingSpeed,
    /// Ring seized (welded) to the shaft: the bearing acts as a plain journal bearing with the
    /// outer film's geometry, clearance and viscosity, and the ring mass moves with the journal.
    pub seized: bool,
}

/// Plain (fixed-sleeve) journal bearing, short-bearing film. Clearance is RADIAL.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlainJournal {
    pub diameter: f64,
    pub length: f64,
    pub clearance: f64,
    pub viscosity: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum BearingKind {
    Linear(LinearBearing),
    FloatingBush(FloatingBush),
    PlainJournal(PlainJournal),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bearing {
    pub name: String,
    /// Axial position [m]; must coincide with a station.
    pub z: f64,
    pub kind: BearingKind,
}

/// Unbalance U = m e at a station, mass angle theta = integral(Omega dt) + phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unbalance {
    pub z: f64,
    /// Magnitude [kg m].
    pub magnitude: f64,
    /// Phase [rad].
    pub phase: f64,
}

/// Alford aerodynamic cross-coupling at a station: K = [[0, +k], [-k, 0]] in F = -K q.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Alford {
    pub z: f64,
    /// How the cross-coupled stiffness follows the shaft speed.
    pub law: AlfordLaw,
    /// Whether the coupling acts on the rotor's static offset (the whole-rotor static
    /// equilibrium carries its force) or on the motion about that equilibrium only.
    pub acts_on_static_offset: bool,
}

impl Alford {
    /// A constant coupling `k` [N/m] acting on the whole displacement.
    pub fn constant(z: f64, k: f64) -> Alford {
        Alford {
            z,
            law: AlfordLaw::constant(k),
            acts_on_static_offset: true,
        }
    }
}

/// Cross-coupled stiffness against shaft speed: k(Omega) = k_ref |Omega / Omega_ref|^n with a
/// reference speed (aerodynamic cross-coupling scales with the stage torque, about Omega^2, and
/// vanishes at rest), or the constant k_ref without one. The only place the law is written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AlfordLaw {
    /// Cross-coupled stiffness at the reference speed, or at every speed [N/m].
    pub k: f64,
    /// Reference speed [rad/s] (> 0), or None for a constant coupling.
    pub reference_speed: Option<f64>,
    /// Exponent n (2 by default with a reference speed).
    pub exponent: f64,
}

impl AlfordLaw {
    /// Default exponent with a reference speed: the stage torque's speed squared.
    pub const DEFAULT_EXPONENT: f64 = 2.0;

    pub fn constant(k: f64) -> AlfordLaw {
        AlfordLaw {
            k,
            reference_speed: None,
            exponent: 0.0,
        }
    }

    /// k(Omega) at shaft speed `speed` [rad/s].
    #[inline]
    pub fn stiffness(&self, speed: f64) -> f64 {
        match self.reference_speed {
            None => self.k,
            Some(w_ref) => {
                let r = (speed / w_ref).abs();
                if self.exponent == 2.0 {
                    self.k * r * r
                } else {
                    self.k * r.powf(self.exponent)
                }
            }
        }
    }

    /// Whether k changes with speed.
    pub fn depends_on_speed(&self) -> bool {
        self.reference_speed.is_some() && self.exponent != 0.0
    }
}

/// Rotor-to-housing rub at a station (wheel tip, seal): no force while the radial displacement is
/// within the clearance, beyond it a penalty spring along the line of centres and Coulomb
/// friction against the rotor's surface speed (physics in `system::rub`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rub {
    pub name: String,
    pub z: f64,
    /// Radial clearance [m].
    pub clearance: f64,
    /// Rotor radius at the contact (surface speed Omega R) [m].
    pub radius: f64,
    /// Penalty stiffness of the contact [N/m].
    pub contact_stiffness: f64,
    /// Coulomb friction coefficient.
    pub friction_coefficient: f64,
}

/// Named axial region for shaft strain-energy reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Region {
    pub name: String,
    pub from: f64,
    pub to: f64,
}

/// Station whose motion is reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Probe {
    pub name: String,
    pub z: f64,
}

/// One catalogue point of an oil: kinematic viscosity at a temperature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ViscosityPoint {
    /// Temperature [K].
    pub temperature: f64,
    /// Kinematic viscosity [m^2/s] (1 cSt = 1e-6 m^2/s).
    pub kinematic_viscosity: f64,
}

/// Lubricant of the model: Walther (ASTM D341) viscosity law through two catalogue points and a
/// linear density law rho(T) = rho_15 [1 - alpha (T - 15 degC)] (physics.md E).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Oil {
    pub name: String,
    /// The two catalogue points the Walther law is fitted through (typically 40 and 100 degC).
    pub points: [ViscosityPoint; 2],
    /// Density at 15 degC [kg/m^3].
    pub density_15c: f64,
    /// Density expansion coefficient alpha [1/K]; model files default to
    /// [`DEFAULT_DENSITY_EXPANSION`].
    pub density_expansion: f64,
}

/// Density expansion coefficient used when a model file gives none [1/K] (mineral oils,
/// physics.md E).
pub const DEFAULT_DENSITY_EXPANSION: f64 = crate::model::viscosity::DEFAULT_DENSITY_EXPANSION;

/// Penalty stiffness of metal contact in a film or a rub when a model gives none [N/m].
pub const DEFAULT_CONTACT_STIFFNESS: f64 = 1e9;

impl Oil {
    /// The fitted viscosity law (fails when the points do not give a viscosity falling with
    /// temperature; the parser has already checked that for models read from files).
    pub fn walther(&self) -> Result<WaltherOil, OilError> {
        let [p1, p2] = self.points;
        WaltherOil::fit(
            p1.temperature - KELVIN,
            p1.kinematic_viscosity * 1e6,
            p2.temperature - KELVIN,
            p2.kinematic_viscosity * 1e6,
            self.density_15c,
            self.density_expansion,
        )
    }

    /// Dynamic viscosity mu = rho(T) nu(T) [Pa s] at `temperature` [K].
    pub fn dynamic_viscosity(&self, temperature: f64) -> Result<f64, OilError> {
        Ok(self.walther()?.dynamic_viscosity(temperature - KELVIN))
    }
}

/// Film temperatures of one bearing whose viscosities the parser computed from the model's
/// [`Oil`] (kept so that a later oil-temperature input can recompute them). `None` means that
/// film's viscosity was given directly. For a plain journal only `inner` is used (its one film).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmTemperatures {
    /// Name of the bearing in [`RotorModel::bearings`].
    pub bearing: String,
    /// Inner film (floating bush) or the film (plain journal) temperature [K].
    pub inner: Option<f64>,
    /// Outer film temperature [K] (floating bush only).
    pub outer: Option<f64>,
}

/// The complete model, SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RotorModel {
    pub name: String,
    pub description: String,
    /// Shaft sections in axial order starting at z = 0.
    pub shaft: Vec<ShaftSection>,
    pub disks: Vec<Disk>,
    pub bearings: Vec<Bearing>,
    pub unbalances: Vec<Unbalance>,
    pub alford: Vec<Alford>,
    pub regions: Vec<Region>,
    pub probes: Vec<Probe>,
    /// The model's lubricant, when the file has an `[oil]` table.
    #[serde(default)]
    pub oil: Option<Oil>,
    /// Which film viscosities were computed from [`RotorModel::oil`] and at what temperatures.
    #[serde(default)]
    pub film_temperatures: Vec<FilmTemperatures>,
    /// Rotor-to-housing rubs.
    #[serde(default)]
    pub rubs: Vec<Rub>,
}

impl RotorModel {
    /// Axial positions of all stations (element boundaries), from z = 0.
    pub fn station_positions(&self) -> Vec<f64> {
        let mut z = vec![0.0];
        let mut acc = 0.0;
        for s in &self.shaft {
            let le = s.length / s.elements as f64;
            for i in 1..=s.elements {
                z.push(acc + le * i as f64);
            }
            acc += s.length;
        }
        z
    }

    /// Index of the station at axial position `z` (within a tolerance of 1e-6 of the total length,
    /// at least 1 nm), or None.
    pub fn station_index(&self, z: f64) -> Option<usize> {
        let stations = self.station_positions();
        let total = *stations.last().unwrap_or(&0.0);
        let tol = (1e-6 * total).max(1e-9);
        stations.iter().position(|&s| (s - z).abs() <= tol)
    }
}

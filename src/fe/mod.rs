//! Finite-element rotor: Timoshenko shaft elements, rigid disks, assembly of M, K, G with a DOF map.

mod disk;
mod element;
mod rotor;

pub use disk::{disk_matrices, hollow_cylinder, DiskMatrices};
pub use element::{
    cowper_shear_factor, element_with_phi, plane_matrices, timoshenko_element, ElementMatrices,
    Mat4, Mat8, PlaneMatrices, Section,
};
pub use rotor::{
    Dof, FeError, Rotor, ShaftElement, StationAlford, StationBearing, StationDisk, StationItem,
    StationUnbalance,
};

//! Crate-private numeric kernels: small dense LU, SIMD column sweeps, elementary functions.

pub(crate) mod elementary;
pub(crate) mod linalg;
pub(crate) mod matvec;

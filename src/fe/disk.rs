//! Rigid disk lumped at a station (physics.md G).

/// 4x4 matrices of a rigid disk on the node DOFs [x, y, a, b].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskMatrices {
    pub mass: [[f64; 4]; 4],
    pub gyroscopic: [[f64; 4]; 4],
}

/// M = diag(m, m, Id, Id); G[a, b] = +f Ip, G[b, a] = -f Ip with f the gyroscopic factor.
pub fn disk_matrices(
    mass: f64,
    transverse_inertia: f64,
    polar_inertia: f64,
    gyroscopic_factor: f64,
) -> DiskMatrices {
    let mut m = [[0.0; 4]; 4];
    m[0][0] = mass;
    m[1][1] = mass;
    m[2][2] = transverse_inertia;
    m[3][3] = transverse_inertia;
    let mut g = [[0.0; 4]; 4];
    g[2][3] = gyroscopic_factor * polar_inertia;
    g[3][2] = -gyroscopic_factor * polar_inertia;
    DiskMatrices {
        mass: m,
        gyroscopic: g,
    }
}

/// Mass and inertias of a hollow cylindrical disk of width `w`: (m, Ip, Id).
pub fn hollow_cylinder(
    density: f64,
    width: f64,
    outer_diameter: f64,
    inner_diameter: f64,
) -> (f64, f64, f64) {
    let m =
        density * std::f64::consts::PI * width * (outer_diameter.powi(2) - inner_diameter.powi(2))
            / 4.0;
    let ip = m * (outer_diameter.powi(2) + inner_diameter.powi(2)) / 8.0;
    let id = ip / 2.0 + m * width * width / 12.0;
    (m, ip, id)
}

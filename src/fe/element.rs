//! Timoshenko rotating-shaft element (physics.md G): shear deformation with Cowper's factor, rotary
//! inertia and gyroscopic coupling, DOFs [x1, y1, a1, b1, x2, y2, a2, b2] with a = -dy/dz, b = +dx/dz.

use std::f64::consts::PI;

/// Element vector positions of the x-z plane DOFs (x1, b1, x2, b2).
pub(crate) const X_PLANE: [usize; 4] = [0, 3, 4, 7];
/// Element vector positions of the y-z plane DOFs (y1, a1, y2, a2).
pub(crate) const Y_PLANE: [usize; 4] = [1, 2, 5, 6];
/// Sign map between the y-plane DOFs and the plane convention (w, dw/dz): a = -dy/dz.
pub(crate) const Y_SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

pub type Mat8 = [[f64; 8]; 8];
pub type Mat4 = [[f64; 4]; 4];

/// Cowper's shear coefficient of a hollow circular section with bore ratio `r = d_i/d_o`
/// (r = 0 gives the solid form 6(1 + nu)/(7 + 6 nu)).
pub fn cowper_shear_factor(poisson: f64, r: f64) -> f64 {
    let r2 = r * r;
    let a = (1.0 + r2) * (1.0 + r2);
    6.0 * (1.0 + poisson) * a / (a * (7.0 + 6.0 * poisson) + r2 * (20.0 + 12.0 * poisson))
}

/// Cross-section of a shaft element. Mass and rotary inertia use the outer/inner diameters; bending
/// and shear stiffness use the inner/stiffness diameters (a hub that adds mass but no stiffness).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub outer_diameter: f64,
    pub inner_diameter: f64,
    pub stiffness_diameter: f64,
    pub youngs_modulus: f64,
    pub shear_modulus: f64,
    pub density: f64,
}

impl Section {
    /// A plain section: stiffness diameter = outer diameter.
    pub fn plain(
        outer_diameter: f64,
        inner_diameter: f64,
        youngs_modulus: f64,
        shear_modulus: f64,
        density: f64,
    ) -> Self {
        Section {
            outer_diameter,
            inner_diameter,
            stiffness_diameter: outer_diameter,
            youngs_modulus,
            shear_modulus,
            density,
        }
    }
    pub fn poisson_ratio(&self) -> f64 {
        self.youngs_modulus / (2.0 * self.shear_modulus) - 1.0
    }
    /// Area carrying mass [m^2].
    pub fn mass_area(&self) -> f64 {
        PI * (self.outer_diameter.powi(2) - self.inner_diameter.powi(2)) / 4.0
    }
    /// Diametral second moment of area carrying rotary inertia [m^4].
    pub fn mass_inertia(&self) -> f64 {
        PI * (self.outer_diameter.powi(4) - self.inner_diameter.powi(4)) / 64.0
    }
    /// Area carrying shear [m^2].
    pub fn stiffness_area(&self) -> f64 {
        PI * (self.stiffness_diameter.powi(2) - self.inner_diameter.powi(2)) / 4.0
    }
    /// Second moment of area carrying bending [m^4].
    pub fn stiffness_inertia(&self) -> f64 {
        PI * (self.stiffness_diameter.powi(4) - self.inner_diameter.powi(4)) / 64.0
    }
    /// Cowper's factor of the stiffness section.
    pub fn shear_factor(&self) -> f64 {
        cowper_shear_factor(
            self.poisson_ratio(),
            self.inner_diameter / self.stiffness_diameter,
        )
    }
    /// Shear parameter phi = 12 E I / (kappa G A L^2) of the stiffness section (0 = Euler-Bernoulli).
    pub fn shear_parameter(&self, length: f64) -> f64 {
        12.0 * self.youngs_modulus * self.stiffness_inertia()
            / (self.shear_factor() * self.shear_modulus * self.stiffness_area() * length * length)
    }
}

/// One-plane matrices for [w1, theta1, w2, theta2] with theta = dw/dz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneMatrices {
    pub stiffness: Mat4,
    /// Translational inertia M_t.
    pub translational_mass: Mat4,
    /// Rotary inertia M_r (density times the diametral second moment of area).
    pub rotary_mass: Mat4,
}

/// Plane matrices of a uniform Timoshenko element with shear parameter `phi`.
/// `ei` bending stiffness, `rho_a` mass per length, `rho_i` rotary inertia per length.
pub fn plane_matrices(ei: f64, rho_a: f64, rho_i: f64, length: f64, phi: f64) -> PlaneMatrices {
    let l = length;
    let k = ei / ((1.0 + phi) * l.powi(3));
    let stiffness = [
        [12.0 * k, 6.0 * l * k, -12.0 * k, 6.0 * l * k],
        [
            6.0 * l * k,
            (4.0 + phi) * l * l * k,
            -6.0 * l * k,
            (2.0 - phi) * l * l * k,
        ],
        [-12.0 * k, -6.0 * l * k, 12.0 * k, -6.0 * l * k],
        [
            6.0 * l * k,
            (2.0 - phi) * l * l * k,
            -6.0 * l * k,
            (4.0 + phi) * l * l * k,
        ],
    ];
    let p2 = phi * phi;
    let m1 = 156.0 + 294.0 * phi + 140.0 * p2;
    let m2 = 22.0 + 38.5 * phi + 17.5 * p2;
    let m3 = 54.0 + 126.0 * phi + 70.0 * p2;
    let m4 = 13.0 + 31.5 * phi + 17.5 * p2;
    let m5 = 4.0 + 7.0 * phi + 3.5 * p2;
    let m6 = 3.0 + 7.0 * phi + 3.5 * p2;
    let t = rho_a * l / (420.0 * (1.0 + phi).powi(2));
    let translational_mass = [
        [m1 * t, m2 * l * t, m3 * t, -m4 * l * t],
        [m2 * l * t, m5 * l * l * t, m4 * l * t, -m6 * l * l * t],
        [m3 * t, m4 * l * t, m1 * t, -m2 * l * t],
        [-m4 * l * t, -m6 * l * l * t, -m2 * l * t, m5 * l * l * t],
    ];
    let r2 = (3.0 - 15.0 * phi) * l;
    let r3 = (4.0 + 5.0 * phi + 10.0 * p2) * l * l;
    let r4 = (-1.0 - 5.0 * phi + 5.0 * p2) * l * l;
    let r = rho_i / (30.0 * (1.0 + phi).powi(2) * l);
    let rotary_mass = [
        [36.0 * r, r2 * r, -36.0 * r, r2 * r],
        [r2 * r, r3 * r, -r2 * r, r4 * r],
        [-36.0 * r, -r2 * r, 36.0 * r, -r2 * r],
        [r2 * r, r4 * r, -r2 * r, r3 * r],
    ];
    PlaneMatrices {
        stiffness,
        translational_mass,
        rotary_mass,
    }
}

/// 8x8 lateral matrices of one element.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementMatrices {
    pub mass: Mat8,
    pub stiffness: Mat8,
    /// Skew-symmetric gyroscopic matrix (multiplies Omega q').
    pub gyroscopic: Mat8,
    /// Shear parameter used.
    pub phi: f64,
}

/// Place a symmetric plane matrix into both planes of an 8x8 matrix.
pub(crate) fn both_planes(p: &Mat4) -> Mat8 {
    let mut out = [[0.0; 8]; 8];
    for i in 0..4 {
        for j in 0..4 {
            out[X_PLANE[i]][X_PLANE[j]] = p[i][j];
            out[Y_PLANE[i]][Y_PLANE[j]] = Y_SIGN[i] * Y_SIGN[j] * p[i][j];
        }
    }
    out
}

/// Matrices of a uniform Timoshenko element of the given section and length.
pub fn timoshenko_element(section: &Section, length: f64) -> ElementMatrices {
    let phi = section.shear_parameter(length);
    element_with_phi(section, length, phi)
}

/// Same as [`timoshenko_element`] with an explicit shear parameter (phi = 0: Euler-Bernoulli with
/// rotary inertia).
pub fn element_with_phi(section: &Section, length: f64, phi: f64) -> ElementMatrices {
    let rho = section.density;
    let plane = plane_matrices(
        section.youngs_modulus * section.stiffness_inertia(),
        rho * section.mass_area(),
        rho * section.mass_inertia(),
        length,
        phi,
    );
    let mut m4 = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            m4[i][j] = plane.translational_mass[i][j] + plane.rotary_mass[i][j];
        }
    }
    let mass = both_planes(&m4);
    let stiffness = both_planes(&plane.stiffness);
    // Polar rotary inertia = 2 x diametral: G couples the planes with 2 M_r.
    let mut gyroscopic = [[0.0; 8]; 8];
    for i in 0..4 {
        for j in 0..4 {
            let g = 2.0 * plane.rotary_mass[i][j];
            gyroscopic[X_PLANE[i]][Y_PLANE[j]] = g * Y_SIGN[j];
            gyroscopic[Y_PLANE[i]][X_PLANE[j]] = -Y_SIGN[i] * g;
        }
    }
    ElementMatrices {
        mass,
        stiffness,
        gyroscopic,
        phi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s9_section() -> Section {
        Section::plain(0.05, 0.0, 211e9, 81.2e9, 7810.0)
    }

    #[test]
    fn s9_shear_parameter() {
        let phi = s9_section().shear_parameter(0.25);
        assert!((phi - 0.08795566).abs() < 1e-8, "phi = {phi}");
    }

    #[test]
    fn cowper_hollow_reduces_to_solid() {
        let nu = 0.3;
        assert!((cowper_shear_factor(nu, 0.0) - 6.0 * 1.3 / (7.0 + 1.8)).abs() < 1e-15);
        // Thin tube limit r -> 1: 6(1+nu)*4/(4(7+6nu)+20+12nu) = 2(1+nu)/(4+3nu).
        let thin = cowper_shear_factor(nu, 1.0);
        assert!((thin - 2.0 * 1.3 / (4.0 + 0.9)).abs() < 1e-14);
    }

    #[test]
    fn matrices_symmetric_and_gyroscopic_skew() {
        let e = timoshenko_element(&s9_section(), 0.25);
        for i in 0..8 {
            for j in 0..8 {
                assert!((e.mass[i][j] - e.mass[j][i]).abs() < 1e-12 * e.mass[0][0]);
                assert!((e.stiffness[i][j] - e.stiffness[j][i]).abs() < 1e-12 * e.stiffness[0][0]);
                assert!((e.gyroscopic[i][j] + e.gyroscopic[j][i]).abs() < 1e-15);
            }
        }
    }
}

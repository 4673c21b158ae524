//! Lubricant viscosity and density against temperature (physics.md E).
//!
//! Viscosity: Walther / ASTM D341, log10 log10(nu + 0.7) = A - B log10(T_K) with nu in cSt,
//! fitted through two catalogue points. Density: rho(T) = rho_15 [1 - alpha (T - 15 degC)].
//! Dynamic viscosity mu = rho nu. The D341 offset 0.7 is the standard one for nu >= 2 cSt;
//! below that the law is extrapolated (it stays finite and positive).

/// A Walther fit parameter out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("oil parameter {field} = {value} is out of range: expected {expected}")]
pub struct OilError {
    pub field: &'static str,
    pub value: f64,
    pub expected: &'static str,
}

/// Ok when `ok` holds and `value` is finite, else an `OilError` naming the field.
fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), OilError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(OilError {
            field,
            value,
            expected,
        })
    }
}

const KELVIN: f64 = 273.15;
/// Typical thermal expansion coefficient of mineral oil density [1/K].
pub const DEFAULT_DENSITY_EXPANSION: f64 = 6.5e-4;

/// A lubricant following the Walther law with a linear density law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaltherOil {
    /// Walther constant A [-].
    pub a: f64,
    /// Walther constant B [-] (log10 of the temperature in kelvin).
    pub b: f64,
    /// Density at 15 degC [kg/m^3].
    pub density_15c: f64,
    /// Density expansion coefficient alpha [1/K].
    pub density_expansion: f64,
}

impl WaltherOil {
    /// Fit A and B through (t1 [degC], nu1 [cSt]) and (t2, nu2). Requires t1 != t2, nu > 0 and a
    /// viscosity that falls with temperature.
    pub fn fit(
        t1_celsius: f64,
        nu1_cst: f64,
        t2_celsius: f64,
        nu2_cst: f64,
        density_15c: f64,
        density_expansion: f64,
    ) -> Result<WaltherOil, OilError> {
        check("t1", t1_celsius, t1_celsius > -KELVIN, "> -273.15 degC")?;
        check(
            "t2",
            t2_celsius,
            t2_celsius > -KELVIN && t2_celsius != t1_celsius,
            "> -273.15 degC and != t1",
        )?;
        check("nu1", nu1_cst, nu1_cst > 0.3, "> 0.3 cSt")?;
        check("nu2", nu2_cst, nu2_cst > 0.3, "> 0.3 cSt")?;
        check("density_15c", density_15c, density_15c > 0.0, "> 0 kg/m^3")?;
        check(
            "density_expansion",
            density_expansion,
            (0.0..0.01).contains(&density_expansion),
            "0 <= alpha < 0.01 1/K",
        )?;
        let w = |nu: f64| (nu + 0.7).log10().log10();
        let x1 = (t1_celsius + KELVIN).log10();
        let x2 = (t2_celsius + KELVIN).log10();
        let b = (w(nu1_cst) - w(nu2_cst)) / (x2 - x1);
        check(
            "viscosity slope B",
            b,
            b > 0.0,
            "viscosity falling with temperature",
        )?;
        let a = w(nu1_cst) + b * x1;
        Ok(WaltherOil {
            a,
            b,
            density_15c,
            density_expansion,
        })
    }

    /// Kinematic viscosity [cSt] at `t_celsius`.
    pub fn kinematic_viscosity_cst(&self, t_celsius: f64) -> f64 {
        let w = self.a - self.b * (t_celsius + KELVIN).log10();
        10f64.powf(10f64.powf(w)) - 0.7
    }

    /// Density [kg/m^3] at `t_celsius`.
    pub fn density(&self, t_celsius: f64) -> f64 {
        self.density_15c * (1.0 - self.density_expansion * (t_celsius - 15.0))
    }

    /// Dynamic viscosity mu = rho nu [Pa s] at `t_celsius`.
    pub fn dynamic_viscosity(&self, t_celsius: f64) -> f64 {
        self.density(t_celsius) * self.kinematic_viscosity_cst(t_celsius) * 1e-6
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_points() {
        assert!(WaltherOil::fit(40.0, 60.0, 40.0, 10.0, 870.0, 6.5e-4).is_err());
        assert!(WaltherOil::fit(40.0, 10.0, 100.0, 60.0, 870.0, 6.5e-4).is_err());
        let e = WaltherOil::fit(40.0, -1.0, 100.0, 10.0, 870.0, 6.5e-4).unwrap_err();
        assert!(e.to_string().contains("nu1"));
    }
}

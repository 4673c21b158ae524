//! Oil viscosity scaling of the films (the FMU's oil temperature acts through it).

use super::assembly::SupportElement;
use super::{RotorBearingSystem, SystemError};

impl RotorBearingSystem {
    /// Film viscosities of bearing `i` from now on: the built (model) viscosities times `inner`
    /// and `outer` (a plain journal's film takes `inner`, a seized bush's film `outer`; linear
    /// bearings have no film). Forces and Jacobian read the film viscosity, so both follow.
    /// Scales must be finite and > 0. Allocates nothing.
    pub fn set_viscosity_scales(
        &mut self,
        i: usize,
        inner: f64,
        outer: f64,
    ) -> Result<(), SystemError> {
        for (what, s) in [("inner", inner), ("outer", outer)] {
            if !(s.is_finite() && s > 0.0) {
                return Err(SystemError::InvalidInput(format!(
                    "{what} viscosity scale = {s} is invalid: expected a finite value > 0"
                )));
            }
        }
        let n = self.bearings.len();
        let b = self.bearings.get_mut(i).ok_or_else(|| {
            SystemError::InvalidInput(format!(
                "bearing index {i} is out of range: the system has {n} bearings"
            ))
        })?;
        let [mu_i, mu_o] = b.base_viscosity;
        // Only a change discards the prepared bearing Jacobians (an FMU sets the oil every step).
        let mut set = |v: &mut f64, new: f64| {
            if *v != new {
                *v = new;
                self.prepared.valid = false;
            }
        };
        match &mut b.element {
            SupportElement::FloatingBush { bush, .. } => {
                set(&mut bush.inner.viscosity, mu_i * inner);
                set(&mut bush.outer.viscosity, mu_o * outer);
            }
            SupportElement::Film(film) => {
                let mu = if b.seized_bush {
                    mu_o * outer
                } else {
                    mu_i * inner
                };
                set(&mut film.viscosity, mu);
            }
            SupportElement::Linear(_) => {}
        }
        Ok(())
    }
}

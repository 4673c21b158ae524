//! The bearing layer's error type.

/// Errors of the bearing layer (films, coefficients, bush elements, equilibria, viscosity).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BearingError {
    /// A parameter is out of its allowed range.
    #[error("bearing parameter {field} = {value} is out of range: expected {expected}")]
    InvalidParameter {
        field: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// An iterative solve did not converge.
    #[error("{what} did not converge in {iterations} iterations (residual {residual:e})")]
    NoConvergence {
        what: &'static str,
        iterations: usize,
        residual: f64,
    },
}

/// The film's error (the suggested public name; same type as the layer error).
pub type FilmError = BearingError;

impl From<crate::model::viscosity::OilError> for BearingError {
    fn from(e: crate::model::viscosity::OilError) -> Self {
        BearingError::InvalidParameter {
            field: e.field,
            value: e.value,
            expected: e.expected,
        }
    }
}

/// Ok when `ok` holds and `value` is finite, else an `InvalidParameter` naming the field.
pub(crate) fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), BearingError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(BearingError::InvalidParameter {
            field,
            value,
            expected,
        })
    }
}

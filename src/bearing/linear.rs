//! Linear bearings from `model::LinearBearing` (constant or tabulated against speed), and the
//! bearing element built from any `model::BearingKind`.

use super::coefficients::Coefficients;
use super::error::{check, BearingError};
use super::floating_bush::FloatingBushBearing;
use super::plain::PlainBearing;
use crate::model::{BearingKind, LinearBearing};

/// Validated speed table of linear coefficients, F = -K q - C q' on the journal.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearTable {
    speeds: Vec<f64>,
    rows: Vec<Coefficients>,
}

impl LinearTable {
    /// Rows must be non-empty, finite and sorted by strictly increasing speed.
    pub fn from_model(lb: &LinearBearing) -> Result<LinearTable, BearingError> {
        check(
            "linear bearing table length",
            lb.table.len() as f64,
            !lb.table.is_empty(),
            ">= 1 row",
        )?;
        let mut speeds = Vec::with_capacity(lb.table.len());
        let mut rows = Vec::with_capacity(lb.table.len());
        for (i, row) in lb.table.iter().enumerate() {
            check("linear bearing speed", row.speed, true, "finite rad/s")?;
            if i > 0 {
                let prev = lb.table[i - 1].speed;
                check(
                    "linear bearing speed",
                    row.speed,
                    row.speed > prev,
                    "strictly increasing speeds",
                )?;
            }
            for v in row.k.iter().chain(row.c.iter()).flatten() {
                check(
                    "linear bearing coefficient",
                    *v,
                    true,
                    "finite N/m or N s/m",
                )?;
            }
            speeds.push(row.speed);
            rows.push(Coefficients { k: row.k, c: row.c });
        }
        Ok(LinearTable { speeds, rows })
    }

    /// The table's speeds [rad/s], increasing.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// Coefficients at `speed`: linear interpolation, held constant outside the table.
    pub fn coefficients_at(&self, speed: f64) -> Coefficients {
        let n = self.speeds.len();
        if n == 1 || speed <= self.speeds[0] {
            return self.rows[0];
        }
        if speed >= self.speeds[n - 1] {
            return self.rows[n - 1];
        }
        // First row with speed > `speed` (exists and is >= 1 here).
        let hi = self.speeds.partition_point(|&s| s <= speed);
        let lo = hi - 1;
        let t = (speed - self.speeds[lo]) / (self.speeds[hi] - self.speeds[lo]);
        let (a, b) = (&self.rows[lo], &self.rows[hi]);
        let mut out = *a;
        for i in 0..2 {
            for j in 0..2 {
                out.k[i][j] = a.k[i][j] + t * (b.k[i][j] - a.k[i][j]);
                out.c[i][j] = a.c[i][j] + t * (b.c[i][j] - a.c[i][j]);
            }
        }
        out
    }
}

/// A bearing element of any kind, built from the model data.
#[derive(Debug, Clone, PartialEq)]
pub enum BearingElement {
    Linear(LinearTable),
    Plain(PlainBearing),
    FloatingBush(FloatingBushBearing),
}

impl BearingElement {
    pub fn from_model(kind: &BearingKind) -> Result<BearingElement, BearingError> {
        Ok(match kind {
            BearingKind::Linear(lb) => BearingElement::Linear(LinearTable::from_model(lb)?),
            BearingKind::PlainJournal(p) => BearingElement::Plain(PlainBearing::from_model(p)?),
            BearingKind::FloatingBush(fb) => {
                BearingElement::FloatingBush(FloatingBushBearing::from_model(fb)?)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::LinearCoefficients;

    fn row(speed: f64, k: f64, c: f64) -> LinearCoefficients {
        LinearCoefficients {
            speed,
            k: [[k, 2.0 * k], [-k, k]],
            c: [[c, 0.0], [0.0, 3.0 * c]],
        }
    }

    #[test]
    fn interpolates_and_holds_outside() {
        let t = LinearTable::from_model(&LinearBearing {
            table: vec![row(100.0, 1e6, 10.0), row(300.0, 3e6, 30.0)],
        })
        .unwrap();
        let mid = t.coefficients_at(150.0);
        assert!(
            (mid.k[0][0] - 1.5e6).abs() < 1e-6
                && (mid.k[0][1] - 3e6).abs() < 1e-6
                && (mid.c[1][1] - 45.0).abs() < 1e-12
        );
        assert_eq!(t.coefficients_at(0.0).k[0][0], 1e6);
        assert_eq!(t.coefficients_at(1e9).k[0][0], 3e6);
        assert_eq!(t.coefficients_at(300.0).k[1][0], -3e6);
        let one = LinearTable::from_model(&LinearBearing {
            table: vec![row(0.0, 5.0, 1.0)],
        })
        .unwrap();
        assert_eq!(one.coefficients_at(1234.0).k[0][0], 5.0);
    }

    #[test]
    fn rejects_bad_tables() {
        assert!(LinearTable::from_model(&LinearBearing { table: vec![] }).is_err());
        let e = LinearTable::from_model(&LinearBearing {
            table: vec![row(300.0, 1.0, 1.0), row(100.0, 1.0, 1.0)],
        })
        .unwrap_err();
        assert!(e.to_string().contains("increasing"));
        assert!(LinearTable::from_model(&LinearBearing {
            table: vec![row(1.0, f64::NAN, 1.0)]
        })
        .is_err());
    }
}

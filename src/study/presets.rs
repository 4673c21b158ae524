//! The source paper's transient studies as edits of a model: the baseline (two-plane unbalance of
//! 0.005 oz*in at the compressor and turbine wheels, 90 degrees apart; Cdi/Cdo = 2/4 mil
//! diametral) and one change from it per study.

use super::StudyError;
use crate::model::{BearingKind, RotorModel, Unbalance};

/// 0.005 oz*in in kg m (1 oz*in = 0.028349523125 kg * 0.0254 m).
pub const PAPER_UNBALANCE: f64 = 0.005 * 0.028_349_523_125 * 0.0254;
const MIL: f64 = 25.4e-6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Study {
    Baseline,
    /// Cdi/Cdo = 3/6 mil diametral at both bearings.
    Clearance3x6,
    SeizedCompressor,
    SeizedTurbine,
    /// Baseline without unbalance: only self-excited whirl remains.
    Balanced,
}

impl Study {
    pub const ALL: [Study; 5] = [
        Study::Baseline,
        Study::Clearance3x6,
        Study::SeizedCompressor,
        Study::SeizedTurbine,
        Study::Balanced,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Study::Baseline => "baseline",
            Study::Clearance3x6 => "clearance-3-6",
            Study::SeizedCompressor => "seized-compressor",
            Study::SeizedTurbine => "seized-turbine",
            Study::Balanced => "balanced",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Study::Baseline => "0.005 oz*in at compressor and turbine wheels 90 deg apart, Cdi/Cdo 2/4 mil diametral",
            Study::Clearance3x6 => "baseline with Cdi/Cdo 3/6 mil diametral at both bearings",
            Study::SeizedCompressor => "baseline with the compressor-end bush seized to the shaft",
            Study::SeizedTurbine => "baseline with the turbine-end bush seized to the shaft",
            Study::Balanced => "baseline without unbalance",
        }
    }

    pub fn from_name(name: &str) -> Option<Study> {
        Study::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Comma-separated list of the names, for messages.
    pub fn names() -> String {
        Study::ALL.map(Study::name).join(", ")
    }

    /// The model of this study, built from `model`.
    pub fn apply(self, model: &RotorModel) -> Result<RotorModel, StudyError> {
        let mut m = model.clone();
        baseline(&mut m, self)?;
        match self {
            Study::Baseline => {}
            Study::Clearance3x6 => set_clearances(&mut m, 1.5 * MIL, 3.0 * MIL),
            Study::SeizedCompressor => seize(&mut m, self, End::Compressor)?,
            Study::SeizedTurbine => seize(&mut m, self, End::Turbine)?,
            Study::Balanced => m.unbalances.clear(),
        }
        Ok(m)
    }
}

#[derive(Clone, Copy)]
enum End {
    Compressor,
    Turbine,
}

fn bad(study: Study, why: String) -> StudyError {
    StudyError::Model(format!("study '{}': {why}", study.name()))
}

/// Floating-bush bearing indices from the compressor end (z = 0) towards the turbine.
fn bush_indices(m: &RotorModel) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..m.bearings.len())
        .filter(|&i| matches!(m.bearings[i].kind, BearingKind::FloatingBush(_)))
        .collect();
    idx.sort_by(|&a, &b| m.bearings[a].z.total_cmp(&m.bearings[b].z));
    idx
}

fn set_clearances(m: &mut RotorModel, inner: f64, outer: f64) {
    for b in &mut m.bearings {
        if let BearingKind::FloatingBush(fb) = &mut b.kind {
            fb.inner_clearance = inner;
            fb.outer_clearance = outer;
        }
    }
}

/// Paper clearances on every bush, and the two-plane unbalance at the heaviest disk outboard of
/// each end bearing (the compressor and turbine wheels of a double-overhung rotor).
fn baseline(m: &mut RotorModel, study: Study) -> Result<(), StudyError> {
    let bushes = bush_indices(m);
    let (Some(&first), Some(&last)) = (bushes.first(), bushes.last()) else {
        return Err(bad(study, "the model has no floating-bush bearing".into()));
    };
    if first == last {
        return Err(bad(
            study,
            "the paper's studies need two floating-bush bearings (compressor and turbine end)"
                .into(),
        ));
    }
    set_clearances(m, 1.0 * MIL, 2.0 * MIL);
    let (z_c, z_t) = (m.bearings[first].z, m.bearings[last].z);
    let heaviest = |keep: &dyn Fn(f64) -> bool| {
        m.disks
            .iter()
            .filter(|d| keep(d.z))
            .max_by(|a, b| a.mass.total_cmp(&b.mass))
            .map(|d| d.z)
    };
    let wheel_c = heaviest(&|z| z < z_c).ok_or_else(|| {
        bad(
            study,
            "no disk outboard of the compressor-end bearing".into(),
        )
    })?;
    let wheel_t = heaviest(&|z| z > z_t)
        .ok_or_else(|| bad(study, "no disk outboard of the turbine-end bearing".into()))?;
    m.unbalances = vec![
        Unbalance {
            z: wheel_c,
            magnitude: PAPER_UNBALANCE,
            phase: 0.0,
        },
        Unbalance {
            z: wheel_t,
            magnitude: PAPER_UNBALANCE,
            phase: std::f64::consts::FRAC_PI_2,
        },
    ];
    Ok(())
}

fn seize(m: &mut RotorModel, study: Study, end: End) -> Result<(), StudyError> {
    let bushes = bush_indices(m);
    let i = match end {
        End::Compressor => bushes.first(),
        End::Turbine => bushes.last(),
    }
    .copied()
    .ok_or_else(|| bad(study, "the model has no floating-bush bearing".into()))?;
    if let BearingKind::FloatingBush(fb) = &mut m.bearings[i].kind {
        fb.seized = true;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::reference_model;

    #[test]
    fn the_reference_model_is_the_paper_baseline() {
        let r = reference_model();
        let b = Study::Baseline.apply(&r).unwrap();
        assert_eq!(b.bearings, r.bearings);
        assert_eq!(b.unbalances.len(), 2);
        for (u, v) in b.unbalances.iter().zip(&r.unbalances) {
            assert!((u.z - v.z).abs() < 1e-12 && (u.phase - v.phase).abs() < 1e-12);
            assert!(
                (u.magnitude / v.magnitude - 1.0).abs() < 1e-6,
                "{u:?} vs {v:?}"
            );
        }
    }

    #[test]
    fn each_study_changes_one_thing() {
        let r = reference_model();
        let c = Study::Clearance3x6.apply(&r).unwrap();
        for b in &c.bearings {
            let BearingKind::FloatingBush(fb) = &b.kind else {
                panic!()
            };
            assert!((fb.inner_clearance - 1.5 * MIL).abs() < 1e-12);
            assert!((fb.outer_clearance - 3.0 * MIL).abs() < 1e-12);
        }
        let seized = |m: &RotorModel| -> Vec<bool> {
            m.bearings
                .iter()
                .map(|b| matches!(&b.kind, BearingKind::FloatingBush(fb) if fb.seized))
                .collect()
        };
        assert_eq!(
            seized(&Study::SeizedCompressor.apply(&r).unwrap()),
            [true, false]
        );
        assert_eq!(
            seized(&Study::SeizedTurbine.apply(&r).unwrap()),
            [false, true]
        );
        assert!(Study::Balanced.apply(&r).unwrap().unbalances.is_empty());
        for s in Study::ALL {
            assert_eq!(Study::from_name(s.name()), Some(s));
        }
        assert_eq!(Study::from_name("nope"), None);
        let mut one = r.clone();
        one.bearings.truncate(1);
        assert!(Study::Baseline
            .apply(&one)
            .unwrap_err()
            .to_string()
            .contains("two floating-bush"));
    }
}

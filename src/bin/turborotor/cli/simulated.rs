//! What was simulated: the bearings' clearances, ring modes and seized flags, the unbalances and
//! the Alford stiffnesses of the model after any preset and overrides, for reports and JSON.

use serde_json::{json, Value};

use turborotor::model::{BearingKind, RingSpeed, RotorModel};
use turborotor::study::M_PER_MIL;
use turborotor::units::RPM;

/// kg m per oz*in.
const KG_M_PER_OZ_IN: f64 = 0.028_349_523_125 * 0.0254;

fn ring_mode(r: &RingSpeed) -> String {
    match r {
        RingSpeed::Ratio(k) => format!("ratio {k}"),
        RingSpeed::TorqueBalance => "torque-balance".into(),
    }
}

/// One line per bearing, unbalance and Alford station.
pub fn text(model: &RotorModel) -> String {
    let mut s = String::from("Simulated model:\n");
    for b in &model.bearings {
        s.push_str(&format!("  bearing '{}': ", b.name));
        s.push_str(&match &b.kind {
            BearingKind::FloatingBush(fb) => format!(
                "floating bush, Cdi/Cdo {:.3}/{:.3} mil diametral, ring {}{}\n",
                2.0 * fb.inner_clearance / M_PER_MIL,
                2.0 * fb.outer_clearance / M_PER_MIL,
                ring_mode(&fb.ring_speed),
                if fb.seized { ", SEIZED" } else { "" }
            ),
            BearingKind::PlainJournal(pj) => format!(
                "plain journal, Cd {:.3} mil diametral\n",
                2.0 * pj.clearance / M_PER_MIL
            ),
            BearingKind::Linear(_) => "linear\n".into(),
        });
    }
    if model.unbalances.is_empty() {
        s.push_str("  no unbalance\n");
    }
    for u in &model.unbalances {
        s.push_str(&format!(
            "  unbalance at z = {:.1} mm: {:.5} oz*in ({:.4e} kg m), phase {:.1} deg\n",
            1e3 * u.z,
            u.magnitude / KG_M_PER_OZ_IN,
            u.magnitude,
            u.phase.to_degrees()
        ));
    }
    for a in &model.alford {
        let law = match a.law.reference_speed {
            Some(w) => format!(
                " at {:.0} rpm, scaled with (speed / {:.0} rpm)^{}",
                w / RPM,
                w / RPM,
                a.law.exponent
            ),
            None => " at every speed".to_string(),
        };
        let offset = if a.acts_on_static_offset {
            ""
        } else {
            ", not on the static offset"
        };
        s.push_str(&format!(
            "  Alford at z = {:.1} mm: {:.4e} N/m{law}{offset}\n",
            1e3 * a.z,
            a.law.k
        ));
    }
    s
}

/// The same as JSON (SI units, clearances radial as in the model).
pub fn json(model: &RotorModel) -> Value {
    let bearings: Vec<Value> = model
        .bearings
        .iter()
        .map(|b| match &b.kind {
            BearingKind::FloatingBush(fb) => json!({
                "name": b.name,
                "kind": "floating_bush",
                "inner_clearance_m": fb.inner_clearance,
                "outer_clearance_m": fb.outer_clearance,
                "inner_diametral_clearance_mil": 2.0 * fb.inner_clearance / M_PER_MIL,
                "outer_diametral_clearance_mil": 2.0 * fb.outer_clearance / M_PER_MIL,
                "inner_viscosity_pa_s": fb.inner_viscosity,
                "outer_viscosity_pa_s": fb.outer_viscosity,
                "ring_speed": match fb.ring_speed {
                    RingSpeed::Ratio(k) => json!({"ratio": k}),
                    RingSpeed::TorqueBalance => json!("torque_balance"),
                },
                "seized": fb.seized,
            }),
            BearingKind::PlainJournal(pj) => json!({
                "name": b.name,
                "kind": "plain_journal",
                "clearance_m": pj.clearance,
                "viscosity_pa_s": pj.viscosity,
            }),
            BearingKind::Linear(_) => json!({"name": b.name, "kind": "linear"}),
        })
        .collect();
    let unbalances: Vec<Value> = model
        .unbalances
        .iter()
        .map(|u| json!({"z_m": u.z, "magnitude_kg_m": u.magnitude, "magnitude_oz_in": u.magnitude / KG_M_PER_OZ_IN, "phase_rad": u.phase}))
        .collect();
    let alford: Vec<Value> = model
        .alford
        .iter()
        .map(|a| {
            json!({
                "z_m": a.z,
                "k_n_per_m": a.law.k,
                "reference_speed_rpm": a.law.reference_speed.map(|w| w / RPM),
                "exponent": a.law.exponent,
                "acts_on_static_offset": a.acts_on_static_offset,
            })
        })
        .collect();
    json!({"bearings": bearings, "unbalances": unbalances, "alford": alford})
}

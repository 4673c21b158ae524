use super::fields::entry_path;
use super::reference_model;
use super::show::{in_users_unit, si_shown, trim_number};
use crate::model::raw::QText;
use crate::units::Quantity;
use serde_json::Value;

#[test]
fn si_values_are_shown_with_six_significant_digits() {
    assert_eq!(si_shown(0.00635, Quantity::Length), "0.00635 m");
    assert_eq!(si_shown(-0.010668, Quantity::Length), "-0.010668 m");
    assert_eq!(si_shown(100000.0, Quantity::Length), "100000 m");
    assert_eq!(si_shown(0.0, Quantity::Mass), "0 kg");
    assert_eq!(si_shown(25.4e-6, Quantity::Length), "2.540000e-5 m");
    assert_eq!(si_shown(0.2, Quantity::Dimensionless), "0.2");
    assert_eq!(trim_number(1.2866666666), "1.286667");
    assert_eq!(trim_number(-1e-9), "0");
}

#[test]
fn positions_are_shown_in_the_users_unit() {
    let inch = QText::Text("1.18 in".into());
    assert_eq!(in_users_unit(0.029718, &inch), "1.17 in");
    let mm = QText::Text("30mm".into());
    assert_eq!(in_users_unit(0.029718, &mm), "29.718 mm");
    assert_eq!(in_users_unit(0.029718, &QText::Number(1.0)), "0.029718 m");
}

#[test]
fn entry_paths_use_names_when_usable() {
    let named: Value = serde_json::json!({"name": "turbine_wheel"});
    assert_eq!(entry_path("disk", 3, &named), "disk[turbine_wheel]");
    let unnamed: Value = serde_json::json!({"z": "1 in"});
    assert_eq!(entry_path("disk", 3, &unnamed), "disk[4]");
    let odd: Value = serde_json::json!({"name": "a]b"});
    assert_eq!(entry_path("probe", 0, &odd), "probe[1]");
}

#[test]
fn reference_model_parses() {
    let m = reference_model();
    assert_eq!(m.station_positions().len(), 45);
    assert_eq!(m.bearings.len(), 2);
}

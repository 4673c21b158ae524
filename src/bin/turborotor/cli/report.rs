//! Results as the CLI presents them: plain data filled from the analysis layer, turned into a
//! table for people, JSON with a stable schema (docs/cli.md), and an SVG figure.
//! Only unit conversions and formatting happen here.

use serde_json::{json, Map, Value};

use super::commands::Report;
use super::table::{fixed, percent, Align, Table};
use crate::plot::{
    Annotation, Axis, Colour, ColourBar, ColourMap, ColourNorm, ColourScale, ColourScatter, Dash,
    Figure, LegendPosition, LineSeries, Marker, ModeShapePlot, RotorOutline,
};
use turborotor::model::RotorModel;

const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;
/// N/m in one lbf/in (lbf = 4.4482216152605 N, in = 0.0254 m).
const N_PER_M_PER_LBF_PER_IN: f64 = 4.4482216152605 / 0.0254;

/// A log decrement or damping ratio: 4 decimals, or 3 significant digits when smaller than 1e-3
/// (undamped models with weak cross-coupling give log decs of 1e-5 whose sign still matters).
pub(super) fn small(v: f64) -> String {
    if v.is_finite() && v != 0.0 && v.abs() < 1e-3 {
        format!("{v:.2e}")
    } else {
        fixed(v, 4)
    }
}

pub(super) fn rpm(rad_s: f64) -> f64 {
    rad_s / RAD_S_PER_RPM
}

/// JSON number, or null for a non-finite value (JSON has no NaN).
pub(super) fn num(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

pub(super) fn named(values: &[(String, f64)]) -> Value {
    let mut map = Map::new();
    for (name, v) in values {
        map.insert(name.clone(), num(*v));
    }
    Value::Object(map)
}

/// Potential-energy fractions of one mode.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyFractions {
    /// Shaft strain energy / total.
    pub shaft: f64,
    /// Shaft strain energy per named region / total, in model order.
    pub regions: Vec<(String, f64)>,
    /// Bearing spring energy per bearing / total, in model order.
    pub bearings: Vec<(String, f64)>,
}

/// One undamped critical speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedRow {
    pub rad_s: f64,
    pub energy: EnergyFractions,
    /// (z [m], normalised lateral displacement)
    pub shape: Vec<(f64, f64)>,
}

pub fn critical_speeds_report(
    model: &RotorModel,
    stiffness: f64,
    rows: &[CriticalSpeedRow],
) -> Report {
    let k_lbf_in = stiffness / N_PER_M_PER_LBF_PER_IN;
    let mut text = format!(
        "Undamped synchronous forward critical speeds of '{}', every bearing {:.0} lbf/in ({:.4e} N/m), isotropic\n\n",
        model.name, k_lbf_in, stiffness
    );
    let bearing_names: Vec<String> = rows
        .first()
        .map(|r| r.energy.bearings.iter().map(|b| b.0.clone()).collect())
        .unwrap_or_default();
    let region_names: Vec<String> = rows
        .first()
        .map(|r| r.energy.regions.iter().map(|b| b.0.clone()).collect())
        .unwrap_or_default();
    let mut columns: Vec<(&str, Align)> = vec![
        ("mode", Align::Right),
        ("rpm", Align::Right),
        ("rad/s", Align::Right),
        ("shaft", Align::Right),
    ];
    columns.extend(bearing_names.iter().map(|n| (n.as_str(), Align::Right)));
    let mut table = Table::new(&columns);
    for (i, r) in rows.iter().enumerate() {
        let mut cells = vec![
            (i + 1).to_string(),
            fixed(rpm(r.rad_s), 0),
            fixed(r.rad_s, 1),
            percent(r.energy.shaft),
        ];
        cells.extend(r.energy.bearings.iter().map(|b| percent(b.1)));
        table.row(cells);
    }
    text.push_str("Potential energy, % of the mode's total:\n");
    text.push_str(&table.render());
    if !region_names.is_empty() {
        let mut columns: Vec<(&str, Align)> = vec![("mode", Align::Right)];
        columns.extend(region_names.iter().map(|n| (n.as_str(), Align::Right)));
        let mut regions = Table::new(&columns);
        for (i, r) in rows.iter().enumerate() {
            let mut cells = vec![(i + 1).to_string()];
            cells.extend(r.energy.regions.iter().map(|b| percent(b.1)));
            regions.row(cells);
        }
        text.push_str("\nShaft strain energy by region, % of the mode's total:\n");
        text.push_str(&regions.render());
    }

    let json = json!({
        "model": model.name,
        "bearing_stiffness_n_per_m": num(stiffness),
        "critical_speeds": rows.iter().map(|r| json!({
            "rpm": num(rpm(r.rad_s)),
            "rad_s": num(r.rad_s),
            "energy": {
                "shaft": num(r.energy.shaft),
                "regions": named(&r.energy.regions),
                "bearings": named(&r.energy.bearings),
            },
            "shape": r.shape.iter().map(|&(z, a)| json!({"z_m": num(z), "amplitude": num(a)})).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });

    let mut plot = ModeShapePlot::new(
        "Undamped critical speed mode shapes",
        RotorOutline::from_model(model),
    )
    .subtitle(&format!(
        "{}, bearings {:.0} lbf/in each, isotropic, undamped",
        model.name, k_lbf_in
    ));
    for (i, r) in rows.iter().enumerate() {
        let (z, a): (Vec<f64>, Vec<f64>) = r.shape.iter().copied().unzip();
        plot.add_shape(&format!("mode {}: {:.0} rpm", i + 1, rpm(r.rad_s)), z, a);
    }
    Report {
        text,
        json,
        plot: Some(plot.to_svg()),
    }
}

pub fn csmap_report(model: &RotorModel, stiffness: &[f64], criticals_rad_s: &[Vec<f64>]) -> Report {
    let modes = criticals_rad_s.iter().map(Vec::len).max().unwrap_or(0);
    let mut text = format!("Critical speed map of '{}': undamped forward critical speeds [rpm] vs isotropic bearing stiffness\n\n", model.name);
    let headers: Vec<String> = (1..=modes).map(|m| format!("mode {m}")).collect();
    let mut columns = vec![("lbf/in", Align::Right), ("N/m", Align::Right)];
    columns.extend(headers.iter().map(|h| (h.as_str(), Align::Right)));
    let mut table = Table::new(&columns);
    for (k, speeds) in stiffness.iter().zip(criticals_rad_s) {
        let mut cells = vec![fixed(k / N_PER_M_PER_LBF_PER_IN, 0), format!("{k:.4e}")];
        cells.extend(
            (0..modes).map(|m| speeds.get(m).map_or("-".to_string(), |w| fixed(rpm(*w), 0))),
        );
        table.row(cells);
    }
    text.push_str(&table.render());

    let json = json!({
        "model": model.name,
        "stiffness_n_per_m": stiffness.iter().map(|&k| num(k)).collect::<Vec<_>>(),
        "critical_speeds_rpm": criticals_rad_s.iter().map(|s| s.iter().map(|&w| num(rpm(w))).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "critical_speeds_rad_s": criticals_rad_s.iter().map(|s| s.iter().map(|&w| num(w)).collect::<Vec<_>>()).collect::<Vec<_>>(),
    });

    let mut fig = Figure::new(
        "Critical speed map",
        Axis::log10("Bearing stiffness (each bearing)", "lbf/in"),
        Axis::log10("Critical speed", "rpm"),
    )
    .subtitle(&format!("{}, isotropic undamped bearings", model.name))
    .legend(LegendPosition::TopLeft);
    let markers = [
        Marker::Circle,
        Marker::Square,
        Marker::Triangle,
        Marker::Diamond,
    ];
    for m in 0..modes {
        let x: Vec<f64> = stiffness
            .iter()
            .map(|k| k / N_PER_M_PER_LBF_PER_IN)
            .collect();
        let y: Vec<f64> = criticals_rad_s
            .iter()
            .map(|s| s.get(m).map_or(f64::NAN, |w| rpm(*w)))
            .collect();
        fig.line(
            LineSeries::new(&format!("mode {}", m + 1), x, y)
                .marker(markers[m % markers.len()], 4.0),
        );
    }
    Report {
        text,
        json,
        plot: Some(fig.to_svg()),
    }
}

/// Whirl direction as the CLI names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    Forward,
    Backward,
    Mixed,
    /// Not classified by the analysis (degenerate pair, e.g. at zero speed without cross-coupling).
    Unclassified,
}

impl Direction {
    pub fn name(self) -> &'static str {
        match self {
            Direction::Forward => "forward",
            Direction::Backward => "backward",
            Direction::Mixed => "mixed",
            Direction::Unclassified => "unclassified",
        }
    }
}

/// One damped mode.
#[derive(Debug, Clone, PartialEq)]
pub struct EigenRow {
    /// Eigenvalue real part sigma [1/s], when the analysis reports it.
    pub real_per_s: Option<f64>,
    pub whirl_rad_s: f64,
    pub log_dec: f64,
    pub damping_ratio: f64,
    pub direction: Direction,
    /// (z [m], signed normalised amplitude along the shaft) for the plot; may be empty.
    pub shape: Vec<(f64, f64)>,
    /// How the outermost wheels move relative to each other (None: not computed or no motion).
    pub wheels: Option<WheelMotion>,
}

/// Relative motion of the compressor and turbine wheels (first and last disk) in a mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelMotion {
    /// true: in phase (cylindrical), false: out of phase (conical).
    pub in_phase: bool,
    pub relative_phase_deg: f64,
    pub amplitude_ratio: f64,
}

fn eigen_row_json(m: &EigenRow) -> Value {
    let mut row = json!({
        "whirl_cpm": num(rpm(m.whirl_rad_s)),
        "whirl_rad_s": num(m.whirl_rad_s),
        "whirl_hz": num(m.whirl_rad_s / (2.0 * std::f64::consts::PI)),
        "log_dec": num(m.log_dec),
        "damping_ratio": num(m.damping_ratio),
        "direction": m.direction.name(),
        "stable": m.log_dec > 0.0,
    });
    if let Some(map) = row.as_object_mut() {
        if let Some(sigma) = m.real_per_s {
            map.insert("real_part_per_s".into(), num(sigma));
        }
        if let Some(w) = m.wheels {
            map.insert(
                "wheels".into(),
                json!({
                    "motion": if w.in_phase { "in_phase" } else { "out_of_phase" },
                    "conical": !w.in_phase,
                    "relative_phase_deg": num(w.relative_phase_deg),
                    "amplitude_ratio": num(w.amplitude_ratio),
                }),
            );
        }
    }
    row
}

pub fn eigen_report(model: &RotorModel, speed_rad_s: f64, modes: &[EigenRow]) -> Report {
    let mut text = format!(
        "Damped modes of '{}' at {:.0} rpm (log dec < 0: unstable)\n\n",
        model.name,
        rpm(speed_rad_s)
    );
    let mut table = Table::new(&[
        ("mode", Align::Right),
        ("whirl cpm", Align::Right),
        ("whirl Hz", Align::Right),
        ("log dec", Align::Right),
        ("damping ratio", Align::Right),
        ("direction", Align::Left),
        ("wheels", Align::Left),
        ("stability", Align::Left),
    ]);
    for (i, m) in modes.iter().enumerate() {
        table.row(vec![
            (i + 1).to_string(),
            fixed(rpm(m.whirl_rad_s), 0),
            fixed(m.whirl_rad_s / (2.0 * std::f64::consts::PI), 1),
            small(m.log_dec),
            small(m.damping_ratio),
            m.direction.name().to_string(),
            match m.wheels {
                Some(w) if w.in_phase => "in phase",
                Some(_) => "conical",
                None => "-",
            }
            .to_string(),
            if m.log_dec > 0.0 {
                "stable"
            } else {
                "UNSTABLE"
            }
            .to_string(),
        ]);
    }
    text.push_str(&table.render());
    let json = json!({
        "model": model.name,
        "speed_rpm": num(rpm(speed_rad_s)),
        "speed_rad_s": num(speed_rad_s),
        "modes": modes.iter().map(eigen_row_json).collect::<Vec<_>>(),
    });
    let mut plot = ModeShapePlot::new("Damped mode shapes", RotorOutline::from_model(model))
        .subtitle(&format!(
            "{} at {:.0} rpm; x-deflection at the phase of its largest value",
            model.name,
            rpm(speed_rad_s)
        ));
    for (i, m) in modes
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.shape.is_empty())
    {
        let (z, a): (Vec<f64>, Vec<f64>) = m.shape.iter().copied().unzip();
        let label = format!(
            "{}: {:.0} cpm, {}, log dec {:.3}",
            i + 1,
            rpm(m.whirl_rad_s),
            m.direction.name(),
            m.log_dec
        );
        plot.add_shape(&label, z, a);
    }
    Report {
        text,
        json,
        plot: Some(plot.to_svg()),
    }
}

/// Damped modes at one speed of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellRow {
    pub speed_rad_s: f64,
    pub modes: Vec<EigenRow>,
}

/// Where a whirl-frequency curve meets the 1x line.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossingRow {
    /// Index of the curve (modes sorted by whirl frequency), 0-based.
    pub mode_index: usize,
    pub speed_rad_s: f64,
    pub whirl_rad_s: f64,
    pub log_dec: f64,
    pub direction: Direction,
}

pub fn campbell_report(
    model: &RotorModel,
    rows: &[CampbellRow],
    crossings: &[CrossingRow],
) -> Report {
    let n_modes = rows.iter().map(|r| r.modes.len()).max().unwrap_or(0);
    let mut text = format!("Campbell diagram of '{}': whirl frequency [cpm] and log dec per mode (lowest whirl first)\n\n", model.name);
    let headers: Vec<String> = (1..=n_modes)
        .map(|m| format!("mode {m} cpm / log dec"))
        .collect();
    let mut columns = vec![("speed rpm", Align::Right)];
    columns.extend(headers.iter().map(|h| (h.as_str(), Align::Right)));
    let mut table = Table::new(&columns);
    for r in rows {
        let mut cells = vec![fixed(rpm(r.speed_rad_s), 0)];
        cells.extend((0..n_modes).map(|m| {
            r.modes.get(m).map_or("-".to_string(), |e| {
                let tag = match e.direction {
                    Direction::Forward => "F",
                    Direction::Backward => "B",
                    Direction::Mixed => "M",
                    Direction::Unclassified => "?",
                };
                format!(
                    "{} {} / {}",
                    fixed(rpm(e.whirl_rad_s), 0),
                    tag,
                    small(e.log_dec)
                )
            })
        }));
        table.row(cells);
    }
    text.push_str(&table.render());
    text.push_str("F forward, B backward, M mixed whirl, ? unclassified; log dec < 0: unstable\n\nCrossings with the 1x line:\n");
    if crossings.is_empty() {
        text.push_str("none in the speed range\n");
    } else {
        let mut t = Table::new(&[
            ("mode", Align::Right),
            ("speed rpm", Align::Right),
            ("log dec", Align::Right),
            ("direction", Align::Left),
        ]);
        for c in crossings {
            t.row(vec![
                (c.mode_index + 1).to_string(),
                fixed(rpm(c.speed_rad_s), 0),
                small(c.log_dec),
                c.direction.name().to_string(),
            ]);
        }
        text.push_str(&t.render());
    }

    let json = json!({
        "model": model.name,
        "speeds_rpm": rows.iter().map(|r| num(rpm(r.speed_rad_s))).collect::<Vec<_>>(),
        "points": rows.iter().map(|r| json!({
            "speed_rpm": num(rpm(r.speed_rad_s)),
            "speed_rad_s": num(r.speed_rad_s),
            "modes": r.modes.iter().map(eigen_row_json).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "crossings_1x": crossings.iter().map(|c| json!({
            "mode": c.mode_index + 1,
            "speed_rpm": num(rpm(c.speed_rad_s)),
            "speed_rad_s": num(c.speed_rad_s),
            "whirl_cpm": num(rpm(c.whirl_rad_s)),
            "log_dec": num(c.log_dec),
            "direction": c.direction.name(),
            "stable": c.log_dec > 0.0,
        })).collect::<Vec<_>>(),
    });

    Report {
        text,
        json,
        plot: Some(campbell_figure(model, rows, crossings).to_svg()),
    }
}

fn campbell_figure(model: &RotorModel, rows: &[CampbellRow], crossings: &[CrossingRow]) -> Figure {
    let mut fig = Figure::new(
        "Campbell diagram",
        Axis::linear("Rotor speed", "rpm"),
        Axis::linear("Whirl frequency", "cpm"),
    )
    .subtitle(&format!(
        "{}; colour = log dec, marker = whirl direction",
        model.name
    ))
    .legend(LegendPosition::TopLeft);
    let top_speed = rows.iter().map(|r| rpm(r.speed_rad_s)).fold(0.0, f64::max);
    let top_whirl = rows
        .iter()
        .flat_map(|r| r.modes.iter().map(|m| rpm(m.whirl_rad_s)))
        .filter(|w| w.is_finite())
        .fold(0.0, f64::max);
    // The 1x line, cut where it leaves the plotted frequency range.
    let x_end = top_speed.min(top_whirl.max(1.0) * 1.05);
    fig.line(
        LineSeries::new("1x (synchronous)", vec![0.0, x_end], vec![0.0, x_end])
            .colour(Colour::DARK_GREY)
            .dash(Dash::Dashed)
            .width(1.3),
    );
    let scale = ColourScale::fit(
        ColourMap::Diverging { centre: 0.0 },
        ColourNorm::Linear,
        rows.iter().flat_map(|r| r.modes.iter().map(|m| m.log_dec)),
    );
    for (direction, marker, label) in [
        (Direction::Forward, Marker::Circle, "forward whirl"),
        (Direction::Backward, Marker::Triangle, "backward whirl"),
        (Direction::Mixed, Marker::Square, "mixed"),
        (Direction::Unclassified, Marker::Diamond, "unclassified"),
    ] {
        let (mut x, mut y, mut c) = (Vec::new(), Vec::new(), Vec::new());
        for r in rows {
            for m in r.modes.iter().filter(|m| m.direction == direction) {
                x.push(rpm(r.speed_rad_s));
                y.push(rpm(m.whirl_rad_s));
                c.push(m.log_dec);
            }
        }
        if !x.is_empty() {
            fig.colour_scatter(
                ColourScatter::new(label, x, y, c, scale.clone()).marker(marker, 7.0),
            );
        }
    }
    if !crossings.is_empty() {
        let x: Vec<f64> = crossings.iter().map(|c| rpm(c.speed_rad_s)).collect();
        fig.line(
            LineSeries::points("1x crossing", x.clone(), x.clone(), Marker::Cross)
                .colour(Colour::BLACK)
                .marker(Marker::Cross, 10.0),
        );
        // One label per cluster: split pairs cross 1x at nearly the same speed.
        let mut labelled: Vec<f64> = Vec::new();
        for c in crossings {
            let s = rpm(c.speed_rad_s);
            if labelled
                .iter()
                .any(|l| (l - s).abs() <= 0.02 * s.abs().max(1.0))
            {
                continue;
            }
            labelled.push(s);
            fig.annotate(
                Annotation::new(s, s, &format!("{s:.0} rpm"))
                    .offset(8.0, 14.0)
                    .size(10.0)
                    .colour(Colour::BLACK),
            );
        }
    }
    fig.set_colour_bar(ColourBar::new("log dec", "-", scale).note_below_centre("unstable"));
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use turborotor::model::{Material, ShaftSection};

    fn model() -> RotorModel {
        let steel = Material {
            name: "steel".into(),
            youngs_modulus: 2.0e11,
            shear_modulus: 8.0e10,
            density: 7800.0,
        };
        RotorModel {
            name: "test-rotor".into(),
            description: String::new(),
            shaft: vec![ShaftSection {
                label: "s".into(),
                length: 0.1,
                outer_diameter: 0.01,
                inner_diameter: 0.0,
                stiffness_diameter: 0.01,
                material: steel,
                elements: 2,
            }],
            disks: vec![],
            bearings: vec![],
            unbalances: vec![],
            alford: vec![],
            regions: vec![],
            probes: vec![],
            oil: None,
            film_temperatures: vec![],
            rubs: vec![],
        }
    }

    fn energy() -> EnergyFractions {
        EnergyFractions {
            shaft: 0.25,
            regions: vec![("left".into(), 0.1), ("right".into(), 0.15)],
            bearings: vec![("a".into(), 0.5), ("b".into(), 0.25)],
        }
    }

    #[test]
    fn critical_speeds_json_follows_the_schema() {
        let rows = vec![CriticalSpeedRow {
            rad_s: 100.0 * RAD_S_PER_RPM * 30.0,
            energy: energy(),
            shape: vec![(0.0, 1.0), (0.05, f64::NAN), (0.1, -0.5)],
        }];
        let r = critical_speeds_report(&model(), 4.378e6, &rows);
        let j = &r.json;
        assert_eq!(j["bearing_stiffness_n_per_m"], json!(4.378e6));
        let c = &j["critical_speeds"][0];
        assert!((c["rpm"].as_f64().unwrap() - 3000.0).abs() < 1e-9);
        assert!((c["rad_s"].as_f64().unwrap() - 100.0 * std::f64::consts::PI).abs() < 1e-9);
        assert_eq!(c["energy"]["shaft"], json!(0.25));
        assert_eq!(c["energy"]["regions"]["right"], json!(0.15));
        assert_eq!(c["energy"]["bearings"]["a"], json!(0.5));
        assert_eq!(c["shape"][2], json!({"z_m": 0.1, "amplitude": -0.5}));
        assert_eq!(c["shape"][1]["amplitude"], Value::Null, "NaN becomes null");
        assert!(r.text.contains("3000") && r.text.contains("50.0 %") && r.text.contains("right"));
        assert!(r.plot.unwrap().contains("mode 1: 3000 rpm"));
    }

    #[test]
    fn eigen_json_reports_stability_and_direction() {
        let mode = |log_dec: f64, direction| EigenRow {
            real_per_s: Some(-log_dec),
            whirl_rad_s: 1000.0,
            log_dec,
            damping_ratio: log_dec / 6.3,
            direction,
            shape: vec![],
            wheels: None,
        };
        let r = eigen_report(
            &model(),
            10000.0 * RAD_S_PER_RPM,
            &[
                mode(-0.2, Direction::Forward),
                mode(0.3, Direction::Backward),
            ],
        );
        assert_eq!(
            r.json["speed_rpm"].as_f64().map(|v| v.round()),
            Some(10000.0)
        );
        let m = &r.json["modes"];
        assert_eq!(m[0]["stable"], json!(false));
        assert_eq!(m[0]["direction"], json!("forward"));
        assert_eq!(m[1]["stable"], json!(true));
        assert_eq!(m[1]["direction"], json!("backward"));
        for key in ["whirl_cpm", "whirl_rad_s", "log_dec", "damping_ratio"] {
            assert!(m[0][key].is_number(), "{key}");
        }
        assert!(r.text.contains("UNSTABLE") && r.text.contains("stable"));
    }

    #[test]
    fn campbell_and_csmap_json_hold_every_point() {
        let row = |s: f64| CampbellRow {
            speed_rad_s: s,
            modes: vec![EigenRow {
                real_per_s: None,
                whirl_rad_s: 500.0,
                log_dec: -0.1,
                damping_ratio: -0.016,
                direction: Direction::Forward,
                shape: vec![],
                wheels: None,
            }],
        };
        let crossing = CrossingRow {
            mode_index: 0,
            speed_rad_s: 500.0,
            whirl_rad_s: 500.0,
            log_dec: -0.1,
            direction: Direction::Forward,
        };
        let r = campbell_report(&model(), &[row(0.0), row(1000.0)], &[crossing]);
        assert_eq!(r.json["speeds_rpm"].as_array().unwrap().len(), 2);
        assert_eq!(r.json["points"][1]["modes"][0]["stable"], json!(false));
        assert_eq!(r.json["crossings_1x"][0]["mode"], json!(1));
        let svg = r.plot.unwrap();
        assert!(svg.contains(">unstable</text>") && svg.contains("1x crossing"));

        let r = csmap_report(&model(), &[1e6, 1e7], &[vec![100.0, 300.0], vec![200.0]]);
        assert_eq!(r.json["stiffness_n_per_m"], json!([1e6, 1e7]));
        assert_eq!(
            r.json["critical_speeds_rpm"][1].as_array().unwrap().len(),
            1
        );
        assert!(
            r.text
                .lines()
                .any(|l| l.trim_start().starts_with("57101") && l.ends_with(" -")),
            "a missing mode prints as '-': {}",
            r.text
        );
    }
}

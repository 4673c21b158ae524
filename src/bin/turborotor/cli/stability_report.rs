//! Reports of `equilibrium` and `stability-map`: tables, JSON (docs/cli.md) and SVG figures.
//! Formatting and unit conversion only.

use serde_json::{json, Value};

use super::commands::Report;
use super::report::{num, rpm, small, Direction};
use super::table::{fixed, Align, Table};
use crate::plot::{palette, Axis, Colour, Dash, Figure, LegendPosition, LineSeries, Marker};
use turborotor::analysis::{FilmState, RotorEquilibrium, StabilityMap, SupportKind};
use turborotor::model::RotorModel;

const MICRO: f64 = 1e6;

fn kind_name(k: SupportKind) -> &'static str {
    match k {
        SupportKind::FloatingBush => "floating bush",
        SupportKind::SeizedBush => "seized bush",
        SupportKind::PlainJournal => "plain journal",
        SupportKind::Linear => "linear",
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".to_string(), |v| fixed(v, digits))
}

pub fn equilibrium_report(model: &RotorModel, eq: &RotorEquilibrium) -> Report {
    let mut text = format!(
        "Static equilibrium of '{}' at {:.0} rpm, gravity {} m/s^2 (Newton: {} iterations, scaled residual {:.1e})\n\n",
        model.name,
        rpm(eq.speed_rad_s),
        eq.gravity,
        eq.iterations,
        eq.residual
    );
    let mut t = Table::new(&[
        ("bearing", Align::Left),
        ("type", Align::Left),
        ("load N", Align::Right),
        ("inner ecc", Align::Right),
        ("inner att deg", Align::Right),
        ("outer ecc", Align::Right),
        ("outer att deg", Align::Right),
        ("ring speed ratio", Align::Right),
        ("min film um in/out", Align::Right),
        ("power W", Align::Right),
    ]);
    for b in &eq.bearings {
        let load = (b.load[0].powi(2) + b.load[1].powi(2)).sqrt();
        let film = |f: Option<FilmState>| f.map(|f| f.min_film_thickness * MICRO);
        t.row(vec![
            b.name.clone(),
            kind_name(b.kind).to_string(),
            fixed(load, 3),
            opt(b.inner.map(|f| f.eccentricity_ratio), 4),
            opt(b.inner.map(|f| f.attitude_angle.to_degrees()), 1),
            opt(b.outer.map(|f| f.eccentricity_ratio), 4),
            opt(b.outer.map(|f| f.attitude_angle.to_degrees()), 1),
            opt(b.ring_speed_ratio, 4),
            format!("{} / {}", opt(film(b.inner), 2), opt(film(b.outer), 2)),
            fixed(b.friction_power, 2),
        ]);
    }
    text.push_str(&t.render());
    text.push_str(&format!(
        "total friction power {:.2} W; 'inner' is the only film of plain and seized bearings\n\n\
         Film coefficients at the equilibrium (F = -K d - C d', d = inner member relative to outer):\n",
        eq.total_friction_power
    ));
    let mut k = Table::new(&[
        ("film", Align::Left),
        ("Kxx N/m", Align::Right),
        ("Kxy", Align::Right),
        ("Kyx", Align::Right),
        ("Kyy", Align::Right),
        ("Cxx N s/m", Align::Right),
        ("Cxy", Align::Right),
        ("Cyx", Align::Right),
        ("Cyy", Align::Right),
    ]);
    let sci = |v: f64| format!("{v:.4e}");
    for b in &eq.bearings {
        for (label, f) in [("inner", b.inner), ("outer", b.outer)] {
            if let Some(f) = f {
                k.row(vec![
                    format!("{} {label}", b.name),
                    sci(f.stiffness[0][0]),
                    sci(f.stiffness[0][1]),
                    sci(f.stiffness[1][0]),
                    sci(f.stiffness[1][1]),
                    sci(f.damping[0][0]),
                    sci(f.damping[0][1]),
                    sci(f.damping[1][0]),
                    sci(f.damping[1][1]),
                ]);
            }
        }
    }
    text.push_str(&k.render());
    if eq
        .bearings
        .iter()
        .flat_map(|b| [b.inner, b.outer])
        .flatten()
        .any(|f| f.beyond_film_range)
    {
        text.push_str("warning: a film is beyond the pressure model's range (eccentricity clamp or metal contact)\n");
    }

    let mut json = serde_json::to_value(eq).unwrap_or(Value::Null);
    if let Some(map) = json.as_object_mut() {
        map.insert("model".into(), json!(model.name));
        map.insert("speed_rpm".into(), num(rpm(eq.speed_rad_s)));
        map.insert(
            "units".into(),
            json!({"length": "m", "force": "N", "power": "W", "angle": "rad",
                   "stiffness": "N/m", "damping": "N s/m", "speed": "rad/s"}),
        );
    }

    // Static deflection of the shaft (y, and x for the attitude shift) with journals and rings.
    let z = &eq.station_z;
    let y: Vec<f64> = (0..z.len())
        .map(|s| eq.displacement[4 * s + 1] * MICRO)
        .collect();
    let x: Vec<f64> = (0..z.len())
        .map(|s| eq.displacement[4 * s] * MICRO)
        .collect();
    let mut fig = Figure::new(
        "Static equilibrium",
        Axis::linear("Axial position", "mm"),
        Axis::linear("Static displacement", "um"),
    )
    .subtitle(&format!("{} at {:.0} rpm", model.name, rpm(eq.speed_rad_s)))
    .legend(LegendPosition::TopRight);
    let zmm: Vec<f64> = z.iter().map(|v| v * 1e3).collect();
    fig.line(LineSeries::new("shaft y", zmm.clone(), y).colour(Colour::BLUE));
    fig.line(
        LineSeries::new("shaft x", zmm, x)
            .colour(palette(1))
            .dash(Dash::Dashed),
    );
    let rings: Vec<(f64, f64)> = eq
        .bearings
        .iter()
        .filter_map(|b| {
            b.ring
                .map(|r| (z.get(b.station).copied().unwrap_or(0.0) * 1e3, r[1] * MICRO))
        })
        .collect();
    if !rings.is_empty() {
        let (rz, ry): (Vec<f64>, Vec<f64>) = rings.into_iter().unzip();
        fig.line(
            LineSeries::points("ring y", rz, ry, Marker::Square)
                .colour(Colour::RED)
                .marker(Marker::Square, 8.0),
        );
    }
    Report {
        text,
        json,
        plot: Some(fig.to_svg()),
    }
}

pub fn stability_map_report(
    model: &RotorModel,
    map: &StabilityMap,
    directions: &[Vec<Direction>],
) -> Report {
    let mut text = format!(
        "Stability map of '{}' (linearised about the static equilibrium at each speed; log dec < 0: unstable)\n\n",
        model.name
    );
    let ring_names: Vec<String> = map
        .points
        .first()
        .map(|p| p.ring_speed_ratios.iter().map(|(n, _)| n.clone()).collect())
        .unwrap_or_default();
    let ring_headers: Vec<String> = ring_names.iter().map(|n| format!("RSR {n}")).collect();
    let mut columns = vec![
        ("speed rpm", Align::Right),
        ("least stable cpm", Align::Right),
        ("whirl/speed", Align::Right),
        ("log dec", Align::Right),
        ("direction", Align::Left),
        ("unstable modes", Align::Right),
    ];
    columns.extend(ring_headers.iter().map(|h| (h.as_str(), Align::Right)));
    let mut t = Table::new(&columns);
    for (p, dirs) in map.points.iter().zip(directions) {
        let least = p.least_stable.map(|i| (&p.modes[i], dirs[i]));
        let mut cells = vec![
            fixed(rpm(p.speed_rad_s), 0),
            least.map_or("-".into(), |(m, _)| fixed(rpm(m.whirl_rad_s), 0)),
            least.map_or("-".into(), |(m, _)| fixed(m.whirl_rad_s / p.speed_rad_s, 3)),
            least.map_or("-".into(), |(m, _)| small(m.log_dec)),
            least.map_or("-".into(), |(_, d)| d.name().to_string()),
            p.modes
                .iter()
                .filter(|m| m.log_dec < 0.0)
                .count()
                .to_string(),
        ];
        cells.extend(p.ring_speed_ratios.iter().map(|(_, r)| fixed(*r, 4)));
        t.row(cells);
    }
    text.push_str(&t.render());
    text.push('\n');
    match map.onset_speed() {
        None => text.push_str("linearly stable over the whole sweep\n"),
        Some(s) if map.points.first().is_some_and(|p| p.speed_rad_s == s) => {
            text.push_str(&format!(
                "linearly unstable already at the first speed of the sweep ({:.0} rpm)\n",
                rpm(s)
            ))
        }
        Some(s) => text.push_str(&format!("onset of instability at {:.0} rpm\n", rpm(s))),
    }
    for tr in &map.transitions {
        text.push_str(&format!(
            "  {} at {:.0} rpm (least stable whirl {:.0} cpm)\n",
            if tr.onset {
                "loses stability"
            } else {
                "regains stability"
            },
            rpm(tr.speed_rad_s),
            rpm(tr.whirl_rad_s)
        ));
    }

    let json = json!({
        "model": model.name,
        "onset_speed_rpm": map.onset_speed().map(|s| num(rpm(s))),
        "onset_speed_rad_s": map.onset_speed().map(num),
        "transitions": map.transitions.iter().map(|t| json!({
            "speed_rpm": num(rpm(t.speed_rad_s)),
            "speed_rad_s": num(t.speed_rad_s),
            "kind": if t.onset { "onset" } else { "restabilisation" },
            "whirl_cpm": num(rpm(t.whirl_rad_s)),
        })).collect::<Vec<_>>(),
        "points": map.points.iter().zip(directions).map(|(p, dirs)| json!({
            "speed_rpm": num(rpm(p.speed_rad_s)),
            "speed_rad_s": num(p.speed_rad_s),
            "min_log_dec": p.min_log_dec().map(num),
            "least_stable_mode": p.least_stable.map(|i| i + 1),
            "ring_speed_ratio": p.ring_speed_ratios.iter().map(|(n, r)| (n.clone(), num(*r))).collect::<serde_json::Map<_, _>>(),
            "modes": p.modes.iter().zip(dirs).map(|(m, d)| json!({
                "whirl_cpm": num(rpm(m.whirl_rad_s)),
                "whirl_rad_s": num(m.whirl_rad_s),
                "whirl_ratio": num(m.whirl_rad_s / p.speed_rad_s),
                "log_dec": num(m.log_dec),
                "damping_ratio": num(m.damping_ratio),
                "direction": d.name(),
                "stable": m.log_dec > 0.0,
            })).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });

    let mut fig = Figure::new(
        "Stability map",
        Axis::linear("Rotor speed", "rpm"),
        Axis::linear("Log decrement", "-"),
    )
    .subtitle(&format!(
        "{}; modes sorted by whirl frequency at each speed; below 0: unstable",
        model.name
    ))
    .legend(LegendPosition::TopRight);
    let n_modes = map.points.iter().map(|p| p.modes.len()).max().unwrap_or(0);
    for m in 0..n_modes {
        let (x, y): (Vec<f64>, Vec<f64>) = map
            .points
            .iter()
            .filter_map(|p| p.modes.get(m).map(|md| (rpm(p.speed_rad_s), md.log_dec)))
            .unzip();
        fig.line(
            LineSeries::new(&format!("mode {}", m + 1), x, y)
                .colour(palette(m))
                .marker(Marker::Circle, 4.0),
        );
    }
    let (x, y): (Vec<f64>, Vec<f64>) = map
        .points
        .iter()
        .filter_map(|p| p.min_log_dec().map(|d| (rpm(p.speed_rad_s), d)))
        .unzip();
    fig.line(
        LineSeries::new("least stable", x, y)
            .colour(Colour::BLACK)
            .width(2.5),
    );
    fig.hline(0.0, "stability limit", Colour::RED, Dash::Dashed);
    Report {
        text,
        json,
        plot: Some(fig.to_svg()),
    }
}

//! Tests of the rendered SVG: well-formed XML, NaN handling, escaping, log decades, colour bar,
//! mode-shape outline. `TURBOROTOR_PLOT_SAMPLES=dir` also writes the sample figures there.

use super::xml_check::check_well_formed;
use super::*;
use turborotor::model::{
    Bearing, BearingKind, Disk, LinearBearing, LinearCoefficients, Material, RotorModel,
    ShaftSection,
};

fn save_sample(name: &str, svg: &str) {
    if let Ok(dir) = std::env::var("TURBOROTOR_PLOT_SAMPLES") {
        let _ = std::fs::create_dir_all(&dir);
        std::fs::write(std::path::Path::new(&dir).join(name), svg).expect("write sample");
    }
}

fn count(haystack: &str, needle: &str) -> usize {
    haystack.matches(needle).count()
}

/// Campbell-like figure: whirl frequencies coloured by a log dec that goes negative.
fn campbell_like() -> Figure {
    let speeds: Vec<f64> = (0..=30).map(|i| i as f64 * 5000.0).collect();
    let mut fig = Figure::new(
        "Campbell diagram",
        Axis::linear("Rotor speed", "rpm"),
        Axis::linear("Whirl frequency", "cpm"),
    )
    .subtitle("sample data, not a result");
    fig.line(
        LineSeries::new("1x", vec![0.0, 150000.0], vec![0.0, 150000.0])
            .colour(Colour::DARK_GREY)
            .dash(Dash::Dashed)
            .width(1.2),
    );
    let mut scale_values = Vec::new();
    let mut modes = Vec::new();
    for (m, base) in [(0, 18000.0), (1, 24000.0), (2, 60000.0)] {
        let whirl: Vec<f64> = speeds
            .iter()
            .map(|s| base + (m as f64 + 0.2) * 0.15 * s)
            .collect();
        let log_dec: Vec<f64> = speeds
            .iter()
            .map(|s| 0.8 - (m as f64 + 1.0) * s / 120000.0)
            .collect();
        scale_values.extend(log_dec.iter().copied());
        modes.push((whirl, log_dec));
    }
    let scale = ColourScale::fit(
        ColourMap::Diverging { centre: 0.0 },
        ColourNorm::Linear,
        scale_values,
    );
    for (i, (whirl, log_dec)) in modes.into_iter().enumerate() {
        let label = if i == 0 {
            "whirl, coloured by log dec"
        } else {
            ""
        };
        fig.colour_scatter(ColourScatter::new(
            label,
            speeds.clone(),
            whirl,
            log_dec,
            scale.clone(),
        ));
    }
    fig.set_colour_bar(ColourBar::new("log dec", "-", scale).note_below_centre("unstable"));
    fig.vline(100000.0, "operating speed", Colour::RED, Dash::DashDot);
    fig.annotate(Annotation::new(20000.0, 140000.0, "crossings: <1x> & 2x").colour(Colour::BLUE));
    fig
}

#[test]
fn figures_are_well_formed_svg() {
    let svg = campbell_like().to_svg();
    save_sample("campbell.svg", &svg);
    let elements = check_well_formed(&svg).expect("well-formed");
    assert!(elements > 100, "{elements} elements");
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    // 93 coloured points (3 modes x 31 speeds) drawn as circles, plus the legend sample.
    assert_eq!(count(&svg, "<circle"), 93 + 1);
    assert!(svg.contains(">unstable</text>"));
}

#[test]
fn nan_points_are_skipped_and_break_the_line() {
    let mut fig = Figure::new("gaps", Axis::linear("x", "s"), Axis::linear("y", "m"));
    fig.line(
        LineSeries::new(
            "with gap",
            vec![0.0, 1.0, 2.0, 3.0, 4.0],
            vec![1.0, 2.0, f64::NAN, 4.0, 5.0],
        )
        .marker(Marker::Circle, 5.0),
    );
    fig.line(LineSeries::points(
        "unbounded x",
        vec![f64::INFINITY, 1.5],
        vec![1.0, 1.5],
        Marker::Square,
    ));
    let scale = ColourScale::fit(ColourMap::Sequential, ColourNorm::Linear, [0.0, 1.0]);
    fig.colour_scatter(ColourScatter::new(
        "",
        vec![1.0, 2.0, 3.0],
        vec![1.0, 2.0, 3.0],
        vec![0.5, f64::NAN, 1.0],
        scale,
    ));
    let svg = fig.to_svg();
    check_well_formed(&svg).unwrap();
    assert!(
        !svg.to_lowercase().contains("nan") && !svg.contains("inf"),
        "non-finite value leaked into the SVG"
    );
    let path = svg
        .lines()
        .find(|l| l.starts_with("<path") && l.contains("stroke-width=\"1.8\""))
        .expect("line path");
    assert_eq!(
        count(path, "M"),
        2,
        "the NaN must split the line in two: {path}"
    );
    assert_eq!(count(path, "L"), 2);
    // 4 finite markers of the first series + 2 coloured points with a finite colour + 1 legend sample.
    assert_eq!(count(&svg, "<circle"), 4 + 2 + 1);
    // One finite square + one legend sample.
    assert_eq!(
        count(&svg, "<rect") - count(&svg, "<rect x=\"0\" y=\"0\"") - 3,
        2
    );
}

#[test]
fn labels_are_escaped() {
    let mut fig = Figure::new(
        "Title <b> & \"q\"",
        Axis::linear("speed <&>", "1/s"),
        Axis::linear("y", ""),
    );
    fig.line(LineSeries::new("a<b & c>d", vec![0.0, 1.0], vec![0.0, 1.0]));
    fig.annotate(Annotation::new(0.5, 0.5, "x < y && y > z"));
    let svg = fig.to_svg();
    check_well_formed(&svg).unwrap();
    assert!(svg.contains("a&lt;b &amp; c&gt;d"));
    assert!(svg.contains("Title &lt;b&gt; &amp; &quot;q&quot;"));
    assert!(svg.contains("speed &lt;&amp;&gt; [1/s]"));
    assert!(svg.contains("x &lt; y &amp;&amp; y &gt; z"));
    assert!(!svg.contains("a<b"));
}

#[test]
fn log_axes_are_labelled_at_decades() {
    let k: Vec<f64> = (0..=30)
        .map(|i| 10f64.powf(4.0 + 3.0 * i as f64 / 30.0) * 175.127)
        .collect();
    let rpm: Vec<f64> = k
        .iter()
        .map(|k| 60.0 * (k / 0.3).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let mut fig = Figure::new(
        "Critical speed map",
        Axis::log10("Bearing stiffness", "N/m"),
        Axis::log10("Critical speed", "rpm"),
    );
    fig.line(LineSeries::new("mode 1", k, rpm).marker(Marker::Circle, 4.0));
    fig.line(LineSeries::new(
        "non-positive values are skipped",
        vec![1e7, 0.0, -1.0],
        vec![1e4, 1e5, 1e5],
    ));
    let svg = fig.to_svg();
    save_sample("csmap.svg", &svg);
    check_well_formed(&svg).unwrap();
    // Stiffness 1.75e6 .. 1.75e9 N/m -> decades 6..10 on x.
    for e in 6..=10 {
        assert!(
            svg.contains(&format!(">10<tspan dy=\"-5\" font-size=\"9\">{e}</tspan>")),
            "decade 10^{e} missing"
        );
    }
    let ticks = log_ticks(1.75e6, 1.75e9, true);
    assert_eq!(ticks.major, vec![1e6, 1e7, 1e8, 1e9, 1e10]);
}

#[test]
fn heat_map_and_waterfall_render() {
    let freqs: Vec<f64> = (0..=80).map(|i| i as f64 * 50.0).collect();
    let speeds: Vec<f64> = (0..=20).map(|i| 20000.0 + i as f64 * 5000.0).collect();
    let amp = |f: f64, s: f64| {
        let sync = s / 60.0;
        let sub = 0.35 * sync;
        (-((f - sync) / 40.0).powi(2)).exp() + 0.5 * (-((f - sub) / 60.0).powi(2)).exp() + 1e-3
    };
    let values: Vec<Vec<f64>> = speeds
        .iter()
        .map(|&s| freqs.iter().map(|&f| amp(f, s)).collect())
        .collect();
    let scale = ColourScale::fit(
        ColourMap::Sequential,
        ColourNorm::Log10,
        values.iter().flatten().copied(),
    );
    let mut heat = Figure::new(
        "Run-up spectrum",
        Axis::linear("Frequency", "Hz"),
        Axis::linear("Rotor speed", "rpm"),
    );
    let mut with_nan = values.clone();
    with_nan[3][7] = f64::NAN;
    heat.heat_map(HeatMap {
        x: freqs.clone(),
        y: speeds.clone(),
        values: with_nan,
        scale: scale.clone(),
    });
    heat.set_colour_bar(ColourBar::new("amplitude", "um", scale));
    heat.line(
        LineSeries::new(
            "1x",
            speeds.iter().map(|s| s / 60.0).collect(),
            speeds.clone(),
        )
        .colour(Colour::WHITE)
        .dash(Dash::Dashed),
    );
    let svg = heat.to_svg();
    save_sample("heatmap.svg", &svg);
    check_well_formed(&svg).unwrap();
    // All cells but the NaN one are drawn (plus 96 colour-bar steps).
    assert_eq!(count(&svg, "stroke-width=\"0.3\""), 81 * 21 - 1);

    let rows: Vec<(f64, Vec<f64>)> = speeds
        .iter()
        .zip(&values)
        .map(|(&s, v)| (s, v.clone()))
        .collect();
    let mut fall = Figure::new(
        "Waterfall",
        Axis::linear("Frequency", "Hz"),
        Axis::linear("Rotor speed", "rpm"),
    )
    .legend(LegendPosition::Hidden);
    fall.waterfall(Waterfall::new(freqs, rows, 2.5));
    let svg = fall.to_svg();
    save_sample("waterfall.svg", &svg);
    check_well_formed(&svg).unwrap();
    assert_eq!(count(&svg, "fill=\"white\" stroke=\"none\""), 21);
}

fn small_model() -> RotorModel {
    let steel = Material {
        name: "steel".into(),
        youngs_modulus: 2.07e11,
        shear_modulus: 7.93e10,
        density: 7833.0,
    };
    let section = |label: &str, length: f64, d: f64| ShaftSection {
        label: label.into(),
        length,
        outer_diameter: d,
        inner_diameter: 0.0,
        stiffness_diameter: d,
        material: steel.clone(),
        elements: 4,
    };
    let disk = |name: &str, z: f64| Disk {
        name: name.into(),
        z,
        mass: 1.0,
        polar_inertia: 1e-3,
        transverse_inertia: 5e-4,
        gyroscopic_factor: 1.0,
    };
    let bearing = |name: &str, z: f64| Bearing {
        name: name.into(),
        z,
        kind: BearingKind::Linear(LinearBearing {
            table: vec![LinearCoefficients {
                speed: 0.0,
                k: [[1e7, 0.0], [0.0, 1e7]],
                c: [[0.0; 2]; 2],
            }],
        }),
    };
    RotorModel {
        name: "small".into(),
        description: String::new(),
        shaft: vec![
            section("nose", 0.03, 0.0064),
            section("journal", 0.01, 0.0107),
            section("mid", 0.037, 0.0071),
            section("hub", 0.02, 0.014),
        ],
        disks: vec![disk("compressor_wheel", 0.03), disk("turbine_wheel", 0.09)],
        bearings: vec![
            bearing("compressor_bearing", 0.035),
            bearing("turbine_bearing", 0.077),
        ],
        unbalances: vec![],
        alford: vec![],
        regions: vec![],
        probes: vec![],
        oil: None,
        film_temperatures: vec![],
        rubs: vec![],
    }
}

#[test]
fn mode_shape_draws_outline_disks_bearings_and_shapes() {
    let model = small_model();
    let mut plot = ModeShapePlot::new("Mode shapes <test>", RotorOutline::from_model(&model))
        .subtitle("sample shapes, not results");
    let z = model.station_positions();
    let total = *z.last().unwrap();
    let conical: Vec<f64> = z.iter().map(|z| 2.0e-6 * (z / total - 0.55)).collect();
    let bending: Vec<f64> = z
        .iter()
        .map(|z| (std::f64::consts::PI * z / total).sin() - 0.4)
        .collect();
    plot.add_shape("mode 1: 19000 rpm", z.clone(), conical);
    let mut with_nan = bending;
    with_nan[5] = f64::NAN;
    plot.add_shape("mode 3: 103000 rpm", z.clone(), with_nan);
    let svg = plot.to_svg();
    save_sample("mode_shape.svg", &svg);
    check_well_formed(&svg).unwrap();
    assert_eq!(
        count(&svg, "fill=\"#e1e1e1\""),
        4,
        "one rectangle per shaft section"
    );
    assert_eq!(count(&svg, "fill=\"#969696\""), 2, "one bar per disk");
    assert_eq!(
        count(&svg, "fill=\"#bebebe\""),
        2,
        "one triangle per bearing"
    );
    assert!(svg.contains(">compressor_bearing</text>") && svg.contains(">turbine_wheel</text>"));
    assert!(svg.contains("Mode shapes &lt;test&gt;"));
    assert!(!svg.to_lowercase().contains("nan"));
    // Normalisation: the conical shape's largest |amplitude| maps to 1, i.e. inside the +-1.35 axis.
    let fig = plot.to_figure();
    assert_eq!(fig.y_axis.range, Some((-1.35, 1.35)));
}

#[test]
fn save_reports_the_path_on_failure() {
    let fig = Figure::new("t", Axis::linear("x", ""), Axis::linear("y", ""));
    let err = fig
        .save(std::path::Path::new("no/such/dir/plot.svg"))
        .unwrap_err();
    assert!(err.to_string().contains("no/such/dir/plot.svg"), "{err}");
}

#[test]
fn panels_nest_figures_with_distinct_clip_paths() {
    let figs: Vec<Figure> = (0..3)
        .map(|i| {
            let mut f = Figure::new(
                &format!("panel {i}"),
                Axis::linear("x", "m"),
                Axis::linear("y", "m"),
            )
            .size(300.0, 250.0);
            f.line(LineSeries::new(
                "a",
                vec![0.0, 1.0],
                vec![0.0, i as f64 + 1.0],
            ));
            f
        })
        .collect();
    let svg = panels_svg("three panels", &figs, 2);
    check_well_formed(&svg).expect("well-formed");
    for i in 1..=3 {
        assert_eq!(count(&svg, &format!("id=\"plot-area-{i}\"")), 1);
        assert_eq!(count(&svg, &format!("url(#plot-area-{i})")), 1);
    }
    assert_eq!(count(&svg, "id=\"plot-area\""), 0);
    assert!(
        svg.contains(r#"<svg x="300" y="36""#) && svg.contains(r#"<svg x="0" y="286""#),
        "{}",
        &svg[..400]
    );
    save_sample("panels.svg", &svg);
}

/// Width, height and RGBA pixels of a PNG, read by an independent decoder.
fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("PNG header");
    let mut pixels = vec![0; reader.output_buffer_size().expect("image size")];
    let info = reader.next_frame(&mut pixels).expect("PNG data");
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight)
    );
    pixels.truncate(info.buffer_size());
    (info.width, info.height, pixels)
}

/// Pixels in rows [y0, y1) darker than mid grey: drawn text and lines on the white background.
fn dark_pixels(width: u32, pixels: &[u8], y0: u32, y1: u32) -> usize {
    pixels
        .chunks_exact(4)
        .enumerate()
        .filter(|(i, p)| {
            let y = (*i as u32) / width;
            y >= y0 && y < y1 && (p[0] as u32 + p[1] as u32 + p[2] as u32) < 3 * 100
        })
        .count()
}

fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("turborotor-plot-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

#[test]
fn png_figure_is_written_at_twice_the_svg_size_with_text_and_colours() {
    let dir = scratch_dir("png");
    let fig = campbell_like();
    let path = dir.join("campbell.png");
    fig.save(&path).expect("write PNG");
    let bytes = std::fs::read(&path).expect("read PNG");
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "PNG signature");
    let (w, h, pixels) = decode_png(&bytes);
    assert_eq!(
        (w, h),
        (
            (fig.width * PNG_SCALE as f64).ceil() as u32,
            (fig.height * PNG_SCALE as f64).ceil() as u32
        )
    );
    // The red operating-speed line is drawn in its own colour.
    let red = pixels
        .chunks_exact(4)
        .filter(|p| p[..3] == [Colour::RED.0, Colour::RED.1, Colour::RED.2])
        .count();
    assert!(red > 100, "{red} red pixels");
    // The title is set in the embedded font: without it the band above the plot stays blank.
    let band = (0, 30 * PNG_SCALE as u32);
    let mut untitled = campbell_like();
    untitled.title = String::new();
    let (_, _, blank) = decode_png(&svg_to_png(&untitled.to_svg(), PNG_SCALE).unwrap());
    let (with_title, without) = (
        dark_pixels(w, &pixels, band.0, band.1),
        dark_pixels(w, &blank, band.0, band.1),
    );
    assert!(
        with_title > without + 300,
        "title band: {with_title} dark pixels with the title, {without} without"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn svg_and_png_are_chosen_by_extension_and_others_are_refused() {
    use std::path::Path;
    assert_eq!(
        FigureFormat::from_path(Path::new("a/b.SVG")).unwrap(),
        FigureFormat::Svg
    );
    assert_eq!(
        FigureFormat::from_path(Path::new("b.Png")).unwrap(),
        FigureFormat::Png
    );
    let dir = scratch_dir("ext");
    let fig = campbell_like();
    let svg_path = dir.join("c.svg");
    fig.save(&svg_path).unwrap();
    assert_eq!(std::fs::read_to_string(&svg_path).unwrap(), fig.to_svg());
    for name in ["c.pdf", "c", "c.svg.txt"] {
        let path = dir.join(name);
        let err = write_figure(&path, &fig.to_svg()).unwrap_err();
        let text = err.to_string();
        assert!(
            matches!(err, PlotError::Format { .. })
                && text.contains(name)
                && text.contains(".svg or .png"),
            "{text}"
        );
        assert!(!path.exists(), "{name} written despite the error");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn nested_panels_and_mode_shapes_render_to_png() {
    let figs: Vec<Figure> = (0..3)
        .map(|i| {
            let mut f = Figure::new(
                &format!("panel {i}"),
                Axis::linear("x", "m"),
                Axis::linear("y", "m"),
            )
            .size(300.0, 250.0);
            f.line(LineSeries::new(
                "a",
                vec![0.0, 1.0],
                vec![0.0, i as f64 + 1.0],
            ));
            f
        })
        .collect();
    let (w, h, pixels) =
        decode_png(&svg_to_png(&panels_svg("three panels", &figs, 2), 1.0).unwrap());
    assert_eq!((w, h), (600, 36 + 2 * 250));
    // Every panel is drawn: each quadrant holds its frame, ticks and labels.
    for (x0, y0) in [(0, 36), (300, 36), (0, 286)] {
        let dark = pixels
            .chunks_exact(4)
            .enumerate()
            .filter(|(i, p)| {
                let (x, y) = ((*i as u32) % w, (*i as u32) / w);
                (x0..x0 + 300).contains(&x) && (y0..y0 + 250).contains(&y) && p[0] < 100
            })
            .count();
        assert!(dark > 500, "panel at ({x0}, {y0}): {dark} dark pixels");
    }
    // The empty fourth cell stays white.
    assert_eq!(
        pixels
            .chunks_exact(4)
            .enumerate()
            .filter(|(i, p)| (*i as u32) % w >= 300
                && (*i as u32) / w >= 286
                && p[..3] != [255, 255, 255])
            .count(),
        0
    );
    let model = small_model();
    let mut plot = ModeShapePlot::new("modes", RotorOutline::from_model(&model));
    let z = model.station_positions();
    let shape = z.iter().map(|z| 1.0 - 10.0 * z).collect();
    plot.add_shape("mode 1", z, shape);
    let dir = scratch_dir("mode");
    let path = dir.join("mode.png");
    plot.save(&path).unwrap();
    let (w, h, _) = decode_png(&std::fs::read(&path).unwrap());
    let fig = plot.to_figure();
    assert_eq!(
        (w, h),
        (
            (fig.width * 2.0).ceil() as u32,
            (fig.height * 2.0).ceil() as u32
        )
    );
    let _ = std::fs::remove_dir_all(&dir);
}

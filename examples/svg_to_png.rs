//! Rasterise SVG figures written by `turborotor ... --plot FILE.svg` to PNG, with the same renderer
//! and embedded font as `--plot FILE.png` (the figure code's `write_figure`).
//! Usage: cargo run --release --example svg_to_png -- IN.svg OUT.png [IN.svg OUT.png ...]

// The figure code lives with the `turborotor` binary, not in the library.
#[path = "../src/bin/turborotor/plot/mod.rs"]
#[allow(dead_code, unused_imports)]
mod plot;

use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() || args.len() % 2 != 0 {
        eprintln!("usage: svg_to_png IN.svg OUT.png [IN.svg OUT.png ...]");
        return ExitCode::from(2);
    }
    for pair in args.chunks_exact(2) {
        let written = std::fs::read_to_string(&pair[0])
            .map_err(|e| format!("cannot read '{}': {e}", pair[0]))
            .and_then(|svg| {
                plot::write_figure(Path::new(&pair[1]), &svg).map_err(|e| e.to_string())
            });
        if let Err(e) = written {
            eprintln!("svg_to_png: {e}");
            return ExitCode::FAILURE;
        }
        println!("{} -> {}", pair[0], pair[1]);
    }
    ExitCode::SUCCESS
}

//! `turborotor`: command-line front end of the TurboRotor library (see docs/cli.md). The CLI and
//! its SVG figures live here, with the binary, so the FMU's cdylib carries neither.

mod cli;
// The figure toolkit keeps its whole API (log axes, heat maps, saving to files) for its own tests
// and for the figures to come, although the commands use only part of it today.
#[allow(dead_code, unused_imports)]
mod plot;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let code = cli::run(
        &args,
        &mut std::io::stdout().lock(),
        &mut std::io::stderr().lock(),
    );
    std::process::exit(code);
}

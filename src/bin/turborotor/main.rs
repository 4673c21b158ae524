//! `turborotor`: command-line front end of the TurboRotor library (see docs/cli.md). The CLI and
//! its SVG figures live here, with the binary, so the FMU's cdylib carries neither.

mod cli;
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

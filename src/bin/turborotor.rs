//! `turborotor`: command-line front end of the TurboRotor library (see docs/cli.md).

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let code = turborotor::cli::run(
        &args,
        &mut std::io::stdout().lock(),
        &mut std::io::stderr().lock(),
    );
    std::process::exit(code);
}

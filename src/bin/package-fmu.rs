fn main() {
    eprintln!("package-fmu: not yet available");
    std::process::exit(2);
}

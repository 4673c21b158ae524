fn main() {
    eprintln!("turborotor: CLI not yet available");
    std::process::exit(2);
}

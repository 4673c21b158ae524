//! Generates Rust bindings for the project's own FMI 2.0 header (include/fmi2_turborotor.h).
//! The FMI exports in src/fmi/exports.rs are type-checked against these bindings.

use std::path::PathBuf;

fn main() {
    let header = "include/fmi2_turborotor.h";
    println!("cargo:rerun-if-changed={header}");
    println!("cargo:rerun-if-changed=build.rs");

    let bindings = bindgen::Builder::default()
        .header(header)
        .allowlist_type("fmi2.*")
        .allowlist_var("fmi2.*")
        // Enums arriving from C may hold any integer: newtype structs keep that defined behaviour.
        .default_enum_style(bindgen::EnumVariation::NewType {
            is_bitfield: false,
            is_global: false,
        })
        .derive_debug(true)
        .derive_default(false)
        .layout_tests(false)
        .generate()
        .unwrap_or_else(|e| panic!("bindgen failed on {header}: {e}"));

    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    bindings
        .write_to_file(out_dir.join("fmi2_bindings.rs"))
        .unwrap_or_else(|e| panic!("cannot write fmi2 bindings: {e}"));
}

//! Generates Rust bindings for the project's own FMI headers: include/fmi2_turborotor.h (FMI 2.0)
//! and include/fmi3_turborotor.h (FMI 3.0). The C exports in src/fmi/exports.rs and
//! src/fmi/fmi3/exports.rs are type-checked against these bindings.

use std::path::PathBuf;

fn bind(header: &str, prefix: &str, configure: impl FnOnce(bindgen::Builder) -> bindgen::Builder) {
    println!("cargo:rerun-if-changed={header}");
    let builder = bindgen::Builder::default()
        .header(header)
        .allowlist_type(format!("{prefix}.*"))
        .allowlist_var(format!("{prefix}.*"))
        // Enums arriving from C may hold any integer: newtype structs keep that defined behaviour.
        .default_enum_style(bindgen::EnumVariation::NewType {
            is_bitfield: false,
            is_global: false,
        })
        .derive_debug(true)
        .derive_default(false)
        .layout_tests(false);
    let bindings = configure(builder)
        .generate()
        .unwrap_or_else(|e| panic!("bindgen failed on {header}: {e}"));
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    bindings
        .write_to_file(out_dir.join(format!("{prefix}_bindings.rs")))
        .unwrap_or_else(|e| panic!("cannot write {prefix} bindings: {e}"));
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    bind("include/fmi2_turborotor.h", "fmi2", |b| b);
    // C's bool as Rust's bool would make any byte other than 0 or 1 from an importer undefined
    // behaviour; src/fmi/fmi3/bindings.rs declares fmi3Boolean and fmi3Clock as u8 (same size
    // and passing convention), read as "non-zero is true".
    bind("include/fmi3_turborotor.h", "fmi3", |b| {
        b.blocklist_type("fmi3Boolean").blocklist_type("fmi3Clock")
    });
}

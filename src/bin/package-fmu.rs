//! Packages the FMI 2.0 Co-Simulation FMU `target/fmu/TurboRotor.fmu` and the FMI 3.0 one,
//! `target/fmu/TurboRotor-fmi3.fmu`, from one build of the shared library (it exports both
//! standards' functions).
//!
//! Usage (the packager is behind the `packager` feature, which brings its `zip` dependency):
//!   cargo run --release --features packager --bin package-fmu
//!       build the portable cdylib (glibc 2.17, baseline x86_64) and write both FMUs
//!   cargo run --features packager --bin package-fmu -- --debug
//!       package a debug build (quick checks)
//!   cargo run --features packager --bin package-fmu -- --host
//!       build with the host's linker and glibc instead (no zig; the FMU then needs the host's glibc)
//!   cargo run --features packager --bin package-fmu -- --write-model-description
//!       regenerate the committed modelDescription/modelDescription.xml,
//!       modelDescription/fmi3/modelDescription.xml and docs/fmu.md
//!
//! A binary target does not build the crate's cdylib, so package-fmu builds it itself and takes
//! the library path from cargo's JSON messages (that also honours CARGO_TARGET_DIR). The portable
//! build is `cargo-zigbuild zigbuild --lib --target x86_64-unknown-linux-gnu.2.17`: zig links
//! against glibc 2.17 symbol versions (the manylinux2014 baseline), so the FMU loads on older Linux
//! systems (RHEL 7 and 8, Ubuntu 18.04 and 20.04) as well. scripts/setup.sh installs zig and
//! cargo-zigbuild into the project's `.venv`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use turborotor::fmi::documentation;
use turborotor::fmi::fmi3;
use turborotor::fmi::model_description::{self, MODEL_IDENTIFIER};

/// What differs between the two FMUs: the model description and the binaries' platform folder.
struct Standard {
    fmu_file: &'static str,
    model_description: fn() -> String,
    platform: &'static str,
}

const STANDARDS: [Standard; 2] = [
    Standard {
        fmu_file: "target/fmu/TurboRotor.fmu",
        model_description: model_description::model_description_xml,
        platform: "linux64",
    },
    Standard {
        fmu_file: "target/fmu/TurboRotor-fmi3.fmu",
        model_description: fmi3::model_description::model_description_xml,
        platform: "x86_64-linux",
    },
];

fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn write_committed_files() -> Result<(), String> {
    let root = repo_root();
    for (relative, text) in [
        (
            model_description::COMMITTED_PATH,
            model_description::model_description_xml(),
        ),
        (
            fmi3::model_description::COMMITTED_PATH,
            fmi3::model_description::model_description_xml(),
        ),
        (documentation::MARKDOWN_PATH, documentation::markdown()),
    ] {
        let path = root.join(relative);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("package-fmu: wrote {relative}");
    }
    Ok(())
}

/// The glibc the portable build links against: the manylinux2014 baseline.
const PORTABLE_GLIBC: (u32, u32) = (2, 17);
/// cargo-zigbuild's target: the host triple with the glibc version appended.
const PORTABLE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// How the cdylib is compiled and linked.
enum Toolchain {
    /// cargo-zigbuild with zig as the linker, against glibc 2.17 (the default).
    Portable { cargo_zigbuild: PathBuf },
    /// The cargo that runs the packager, with the host's linker and glibc (`--host`).
    Host,
}

/// Rust flags that select CPU features; the FMU must run on any x86_64 (AVX is chosen at run time).
const CPU_FLAG_WORDS: [&str; 2] = ["target-cpu", "target-feature"];
/// The environment variables through which cargo takes Rust flags.
const RUSTFLAGS_VARIABLES: [&str; 4] = [
    "CARGO_ENCODED_RUSTFLAGS",
    "RUSTFLAGS",
    "CARGO_BUILD_RUSTFLAGS",
    "CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUSTFLAGS",
];

fn find_on_path(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(program))
        .find(|candidate| candidate.is_file())
}

/// cargo-zigbuild: $TURBOROTOR_CARGO_ZIGBUILD, else the project's .venv (scripts/setup.sh), else PATH.
fn find_cargo_zigbuild() -> Result<PathBuf, String> {
    if let Some(explicit) = std::env::var_os("TURBOROTOR_CARGO_ZIGBUILD") {
        return Ok(PathBuf::from(explicit));
    }
    let venv = repo_root().join(".venv/bin/cargo-zigbuild");
    if venv.is_file() {
        return Ok(venv);
    }
    find_on_path("cargo-zigbuild").ok_or_else(|| {
        "cargo-zigbuild not found (neither $TURBOROTOR_CARGO_ZIGBUILD, .venv/bin/cargo-zigbuild nor PATH): \
         run `bash scripts/setup.sh`, which installs zig and cargo-zigbuild into .venv, \
         or pass --host for a build that needs the host's glibc"
            .to_string()
    })
}

/// Build the cdylib (release or debug) and return its path (from cargo's artifact messages).
///
/// The build runs with no Rust flags at all (CARGO_ENCODED_RUSTFLAGS set empty overrides RUSTFLAGS
/// and every config file): a `target-cpu` or `target-feature` flag would let the compiler use AVX
/// outside the run-time dispatch and the FMU would crash on CPUs without it.
fn build_cdylib(release: bool, toolchain: &Toolchain) -> Result<PathBuf, String> {
    let root = repo_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut cmd = match toolchain {
        Toolchain::Portable { cargo_zigbuild } => {
            let mut cmd = Command::new(cargo_zigbuild);
            cmd.args(["zigbuild", "--target", PORTABLE_TARGET]);
            // cargo-zigbuild runs zig through `python -m ziglang` when no zig is on PATH; the
            // ziglang package lives in the project's .venv.
            let venv_python = root.join(".venv/bin/python");
            if std::env::var_os("CARGO_ZIGBUILD_ZIG_PATH").is_none()
                && std::env::var_os("CARGO_ZIGBUILD_PYTHON_PATH").is_none()
                && venv_python.is_file()
            {
                cmd.env("CARGO_ZIGBUILD_PYTHON_PATH", &venv_python);
            }
            cmd
        }
        Toolchain::Host => {
            let mut cmd = Command::new(&cargo);
            cmd.arg("build");
            cmd
        }
    };
    for variable in RUSTFLAGS_VARIABLES {
        if let Ok(flags) = std::env::var(variable) {
            if CPU_FLAG_WORDS.iter().any(|w| flags.contains(w)) {
                println!(
                    "package-fmu: ignoring ${variable} ({flags:?}): the FMU is built for baseline x86_64"
                );
            }
        }
        cmd.env_remove(variable);
    }
    cmd.env("CARGO_ENCODED_RUSTFLAGS", "")
        .env("CARGO", &cargo)
        .current_dir(&root)
        .args(["--lib", "--message-format=json-render-diagnostics"])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit());
    if release {
        cmd.arg("--release");
    }
    let shown = format!(
        "{:?} {:?}",
        cmd.get_program(),
        cmd.get_args().collect::<Vec<_>>()
    );
    let output = cmd
        .output()
        .map_err(|e| format!("cannot run {shown}: {e}"))?;
    if !output.status.success() {
        return Err(format!("{shown} failed ({})", output.status));
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    for line in stdout.lines() {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" || msg["target"]["name"] != "turborotor" {
            continue;
        }
        if let Some(files) = msg["filenames"].as_array() {
            for f in files.iter().filter_map(|f| f.as_str()) {
                if f.ends_with(std::env::consts::DLL_SUFFIX) {
                    return Ok(PathBuf::from(f));
                }
            }
        }
    }
    Err("cargo reported no cdylib artifact for the turborotor library".into())
}

/// Highest GLIBC_x.y symbol version the library references (scanned from its dynamic strings;
/// fmu-tests/test_portability.py reads the ELF version sections properly).
fn glibc_floor(library: &[u8]) -> Option<(Vec<u32>, String)> {
    let mut best: Option<(Vec<u32>, String)> = None;
    let needle = b"GLIBC_";
    let mut i = 0;
    while i + needle.len() < library.len() {
        if &library[i..i + needle.len()] == needle {
            let start = i + needle.len();
            let end = library[start..]
                .iter()
                .position(|b| !(b.is_ascii_digit() || *b == b'.'))
                .map_or(library.len(), |p| start + p);
            let text = String::from_utf8_lossy(&library[start..end]).to_string();
            let parts: Vec<u32> = text.split('.').filter_map(|p| p.parse().ok()).collect();
            if parts.len() >= 2 && best.as_ref().is_none_or(|(b, _)| parts > *b) {
                best = Some((parts, text));
            }
            i = end;
        } else {
            i += 1;
        }
    }
    best
}

fn package(library: &Path, fmu: &Path, standard: &Standard, portable: bool) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let root = repo_root();
    let so =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let floor = glibc_floor(&so);
    if portable {
        let limit = vec![PORTABLE_GLIBC.0, PORTABLE_GLIBC.1];
        if let Some((version, text)) = &floor {
            if *version > limit {
                return Err(format!(
                    "{} requires glibc {text}, above the portable build's {}.{}",
                    library.display(),
                    PORTABLE_GLIBC.0,
                    PORTABLE_GLIBC.1
                ));
            }
        }
    }
    let model_file = root
        .join("resources")
        .join(turborotor::fmi::instance::DEFAULT_MODEL_FILE);
    let model = std::fs::read(&model_file)
        .map_err(|e| format!("cannot read {}: {e}", model_file.display()))?;
    let entries: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".into(),
            (standard.model_description)().into_bytes(),
            0o644,
        ),
        (
            format!("binaries/{}/{MODEL_IDENTIFIER}.so", standard.platform),
            so.clone(),
            0o755,
        ),
        (
            format!(
                "resources/{}",
                turborotor::fmi::instance::DEFAULT_MODEL_FILE
            ),
            model,
            0o644,
        ),
        (
            "documentation/index.html".into(),
            documentation::index_html().into_bytes(),
            0o644,
        ),
    ];
    if let Some(dir) = fmu.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let partial = fmu.with_extension("fmu.partial");
    let file = std::fs::File::create(&partial)
        .map_err(|e| format!("cannot create {}: {e}", partial.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, bytes, mode) in &entries {
        // Fixed timestamp (zip's default, 1980-01-01): the archive depends only on its content.
        let options = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", partial.display()))?;
    std::fs::rename(&partial, fmu)
        .map_err(|e| format!("cannot move the FMU to {}: {e}", fmu.display()))?;
    println!(
        "package-fmu: wrote {} ({} entries)",
        fmu.display(),
        entries.len()
    );
    match floor {
        Some((_, v)) => println!("package-fmu: {MODEL_IDENTIFIER}.so requires glibc >= {v}"),
        None => println!("package-fmu: {MODEL_IDENTIFIER}.so references no GLIBC_ symbol versions"),
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = if args.iter().any(|a| a == "--write-model-description") {
        write_committed_files()
    } else if let Some(bad) = args.iter().find(|a| *a != "--debug" && *a != "--host") {
        Err(format!(
            "unknown argument '{bad}'; expected --debug, --host or --write-model-description"
        ))
    } else {
        let release = !args.iter().any(|a| a == "--debug");
        let portable = !args.iter().any(|a| a == "--host");
        let toolchain = if portable {
            find_cargo_zigbuild().map(|cargo_zigbuild| Toolchain::Portable { cargo_zigbuild })
        } else {
            Ok(Toolchain::Host)
        };
        toolchain
            .and_then(|toolchain| build_cdylib(release, &toolchain))
            .and_then(|so| {
                STANDARDS.iter().try_for_each(|standard| {
                    package(
                        &so,
                        &repo_root().join(standard.fmu_file),
                        standard,
                        portable,
                    )
                })
            })
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("package-fmu: {message}");
            ExitCode::FAILURE
        }
    }
}

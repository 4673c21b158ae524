//! Packages the FMI 2.0 Co-Simulation FMU `target/fmu/TurboRotor.fmu`.
//!
//! Usage:
//!   cargo run --release --bin package-fmu                 build the cdylib and write the FMU
//!   cargo run --bin package-fmu -- --debug                 package a debug build (quick checks)
//!   cargo run --bin package-fmu -- --write-model-description
//!       regenerate the committed modelDescription/modelDescription.xml and docs/fmu.md
//!
//! A binary target does not build the crate's cdylib, so package-fmu runs
//! `cargo build --release --lib` itself (with the cargo that runs it, `$CARGO`) and takes the
//! library path from cargo's JSON messages; that also honours CARGO_TARGET_DIR.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use turborotor::fmi::documentation;
use turborotor::fmi::model_description::{self, MODEL_IDENTIFIER};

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

/// Build the cdylib (release or debug) and return its path (from cargo's artifact messages).
fn build_cdylib(release: bool) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(repo_root())
        .args(["build", "--lib", "--message-format=json-render-diagnostics"])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit());
    if release {
        cmd.arg("--release");
    }
    let output = cmd
        .output()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "`{cargo} build --lib` (release: {release}) failed ({})",
            output.status
        ));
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

/// Highest GLIBC_x.y symbol version the library references (scanned from its dynamic strings).
fn glibc_floor(library: &[u8]) -> Option<String> {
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
    best.map(|(_, t)| t)
}

fn package(library: &Path, fmu: &Path) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let root = repo_root();
    let so =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let model_file = root
        .join("resources")
        .join(turborotor::fmi::instance::DEFAULT_MODEL_FILE);
    let model = std::fs::read(&model_file)
        .map_err(|e| format!("cannot read {}: {e}", model_file.display()))?;
    let entries: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".into(),
            model_description::model_description_xml().into_bytes(),
            0o644,
        ),
        (
            format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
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
    match glibc_floor(&so) {
        Some(v) => println!("package-fmu: {MODEL_IDENTIFIER}.so requires glibc >= {v}"),
        None => println!("package-fmu: {MODEL_IDENTIFIER}.so references no GLIBC_ symbol versions"),
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = if args.iter().any(|a| a == "--write-model-description") {
        write_committed_files()
    } else if let Some(bad) = args.iter().find(|a| *a != "--debug") {
        Err(format!(
            "unknown argument '{bad}'; expected --debug or --write-model-description"
        ))
    } else {
        let release = !args.iter().any(|a| a == "--debug");
        build_cdylib(release)
            .and_then(|so| package(&so, &repo_root().join("target/fmu/TurboRotor.fmu")))
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("package-fmu: {message}");
            ExitCode::FAILURE
        }
    }
}

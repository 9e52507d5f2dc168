//! Developer commands (`cargo xtask <command>`, alias in `.cargo/config.toml`).
//!
//! - `guid [--check]`  rewrite (or only check) the guid of modelDescription/modelDescription.xml
//! - `fmu`             build the release cdylib and pack `target/fmu/quatbeam.fmu`
//! - `demo`            venv + fmu + examples/default_scene.py (summary + out/default_scene.png)
//! - `test`            venv + fmu + `cargo test --release --workspace` + `pytest tests -q`
//!
//! Each command does its own set-up on a fresh clone: the only prerequisites are the Rust
//! toolchain and Python 3.11 with pip (network: crates.io and PyPI).

#[allow(dead_code)] // rust_table is used by build.rs only
mod interface;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

type Result<T> = std::result::Result<T, String>;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("guid") => guid(args.iter().any(|a| a == "--check")),
        Some("fmu") => fmu().map(|p| println!("wrote {}", p.display())),
        Some("demo") => demo(),
        Some("test") => test(),
        Some("venv") => venv().map(|p| println!("python: {}", p.display())),
        _ => Err("usage: cargo xtask <guid [--check] | fmu | demo | test | venv>".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (xtask lives one level below it).
fn root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(Path::to_path_buf).unwrap_or(here)
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

fn run(cmd: &mut Command) -> Result<()> {
    let shown = format!("{cmd:?}");
    eprintln!("xtask: running {shown}");
    let status = cmd.current_dir(root()).status().map_err(|e| format!("cannot start {shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed ({status})"))
    }
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

fn read_interface() -> Result<(String, PathBuf)> {
    let path = root().join(interface::MODEL_DESCRIPTION);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Ok((text, path))
}

fn guid(check_only: bool) -> Result<()> {
    let (text, path) = read_interface()?;
    let md = interface::parse(&text)?;
    let expected = interface::expected_guid(&text)?;
    if md.guid == expected {
        println!("guid {expected} is up to date");
        return Ok(());
    }
    if check_only {
        return Err(format!("guid {} is stale (expected {expected}); run `cargo xtask guid`", md.guid));
    }
    let new_text = interface::with_guid(&text, &expected)?;
    std::fs::write(&path, new_text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("guid {} -> {expected}", md.guid);
    Ok(())
}

/// Builds the release library and packs the FMU; returns its path.
fn fmu() -> Result<PathBuf> {
    let (text, _) = read_interface()?;
    let md = interface::load(&text).map_err(|errors| {
        format!("{} is inconsistent:\n  - {}", interface::MODEL_DESCRIPTION, errors.join("\n  - "))
    })?;
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return Err("packaging supports linux64 (x86_64 Linux) only for now".into());
    }
    run(cargo().args(["build", "--release", "--package", "quatbeam", "--lib"]))?;
    let lib = target_dir().join("release").join("libquatbeam.so");
    let binary = std::fs::read(&lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    let id = &md.co_simulation.model_identifier;
    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let out = out_dir.join(format!("{id}.fmu"));
    let tmp = out_dir.join(format!("{id}.fmu.partial"));
    let entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), text.into_bytes()),
        (format!("binaries/linux64/{id}.so"), binary),
        ("documentation/index.html".into(), interface::html_documentation(&md).into_bytes()),
    ];
    write_zip(&tmp, &entries)?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), out.display()))?;
    Ok(out)
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip {}: {e}", path.display()))?;
    Ok(())
}

fn venv_python() -> PathBuf {
    root().join(".venv").join("bin").join("python")
}

/// Creates `.venv` if missing and installs requirements.txt when it changed since the last
/// install (a stamp file inside the venv remembers what was installed).
fn venv() -> Result<PathBuf> {
    let python = venv_python();
    if !python.exists() {
        let base = ["python3.11", "python3"]
            .into_iter()
            .find(|p| Command::new(p).arg("--version").output().is_ok_and(|o| o.status.success()))
            .ok_or("no python3.11 (or python3) on PATH")?;
        run(Command::new(base).args(["-m", "venv", ".venv"]))?;
    }
    let req = std::fs::read_to_string(root().join("requirements.txt"))
        .map_err(|e| format!("cannot read requirements.txt: {e}"))?;
    let stamp = root().join(".venv").join("quatbeam-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(req.as_str()) {
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-r", "requirements.txt"]))?;
        std::fs::write(&stamp, &req).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    }
    Ok(python)
}

fn demo() -> Result<()> {
    let python = venv()?;
    let fmu = fmu()?;
    run(Command::new(python).arg("examples/default_scene.py").arg(&fmu))
}

fn test() -> Result<()> {
    let python = venv()?;
    let fmu = fmu()?;
    run(cargo().args(["test", "--release", "--workspace", "--no-fail-fast"]))?;
    run(cargo().args(["build", "--release", "--example", "library_run"]))?;
    run(Command::new(python)
        .args(["-m", "pytest", "tests", "-q"])
        .env("QUATBEAM_FMU", &fmu)
        .env("QUATBEAM_LIBRARY_RUN", target_dir().join("release").join("examples").join("library_run")))
}

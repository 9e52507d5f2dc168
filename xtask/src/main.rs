//! Developer commands (`cargo xtask <command>`, alias in `.cargo/config.toml`).
//!
//! - `fmu [--native] [SCENE | PATH.xml | --all]`  build the cdylib (portable, glibc 2.17, with
//!   cargo-zigbuild from PyPI; `--native`: the host's toolchain; xtask/src/build.rs) and pack scene FMUs:
//!   no argument → `target/fmu/quatbeam.fmu` (the default scene, `cantilever`);
//!   `SCENE` (a name in `scenes/`) or a scene file → `target/fmu/<scene>.fmu`;
//!   `--all` → every scene of `scenes/` plus `quatbeam.fmu` (and removes scene FMUs whose scene is gone)
//! - `interfaces [--check]`  regenerate (or only check) `modelDescription/<scene>.xml`
//! - `guid`            print every scene's GUID
//! - `demo`            venv + fmu + examples/default_scene.py (summary + out/default_scene.png)
//! - `test`            venv + all FMUs + `cargo test --release --workspace` + `pytest tests -q`
//! - `stability`       venv + all FMUs + the full-horizon stability suite → docs/stability.md
//!
//! Each command does its own set-up on a fresh clone: the only prerequisites are the Rust
//! toolchain and Python 3.11 with pip (network: crates.io and PyPI).

mod build;
mod md;

use quatbeam::fmi::fmi2::model_description::{model_description, model_description_generated};
use quatbeam::fmi::MODEL_IDENTIFIER;
use quatbeam_scene::interface::Interface;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

type Result<T> = std::result::Result<T, Error>;

/// Why a command failed.
#[derive(Debug)]
enum Error {
    Usage,
    /// A file-system operation (`what`: read, list, write, create, remove) on `path`.
    Io {
        what: &'static str,
        path: PathBuf,
        error: std::io::Error,
    },
    Move {
        from: PathBuf,
        to: PathBuf,
        error: std::io::Error,
    },
    /// A command that cannot be started, or that failed.
    Start {
        shown: String,
        error: std::io::Error,
    },
    Failed {
        shown: String,
        status: std::process::ExitStatus,
    },
    NoScene {
        arg: String,
        known: Vec<String>,
    },
    /// A scene file that does not compile.
    Scene {
        path: PathBuf,
        error: quatbeam_scene::SceneError,
    },
    /// The written modelDescription fails the independent reader.
    Inconsistent {
        path: PathBuf,
        errors: Vec<String>,
    },
    Stale(Vec<String>),
    Platform,
    NoPython,
    Zip {
        name: String,
        error: zip::result::ZipError,
    },
    /// A built binary that fails its checks (xtask/src/build.rs).
    Binary {
        path: PathBuf,
        problem: build::BinaryProblem,
    },
    /// The tools directory cannot go on PATH (a ':' in its path).
    ToolsPath,
    /// SOURCE_DATE_EPOCH is not a number of seconds.
    SourceDateEpoch(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Usage => f.write_str(
                "usage: cargo xtask <fmu [--native] [SCENE | PATH.xml | --all] | interfaces [--check] | guid | demo | test | stability [--quick] | venv>",
            ),
            Error::Io { what, path, error } => write!(f, "cannot {what} {}: {error}", path.display()),
            Error::Move { from, to, error } => write!(f, "cannot move {} to {}: {error}", from.display(), to.display()),
            Error::Start { shown, error } => write!(f, "cannot start {shown}: {error}"),
            Error::Failed { shown, status } => write!(f, "{shown} failed ({status})"),
            Error::NoScene { arg, known } => write!(f, "no scene {arg:?}: not a file, and scenes/ has {}", known.join(", ")),
            Error::Scene { path, error } => write!(f, "{}: {error}", path.display()),
            Error::Inconsistent { path, errors } => {
                write!(f, "the interface generated from {} is inconsistent:\n  - {}", path.display(), errors.join("\n  - "))
            }
            Error::Stale(files) => write!(f, "stale: {}; run `cargo xtask interfaces`", files.join(", ")),
            Error::Platform => f.write_str("packaging supports linux64 (x86_64 Linux) only for now"),
            Error::NoPython => f.write_str("no python3.11 (or python3) on PATH"),
            Error::Zip { name, error } => write!(f, "zip {name}: {error}"),
            Error::Binary { path, problem } => write!(f, "the built library {} {problem}", path.display()),
            Error::SourceDateEpoch(v) => {
                write!(f, "SOURCE_DATE_EPOCH = {v:?} must be whole seconds since 1970-01-01 (or unset: the build time)")
            }
            Error::ToolsPath => write!(f, "the tools directory {} cannot be put on PATH", target_dir().join("tools").display()),
        }
    }
}

/// `Error::Io` of `what` on `path`.
fn io(what: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> Error {
    let path = path.to_path_buf();
    move |error| Error::Io { what, path, error }
}

fn zip_err(name: impl Into<String>) -> impl FnOnce(zip::result::ZipError) -> Error {
    let name = name.into();
    move |error| Error::Zip { name, error }
}

/// The default scene, packed as `quatbeam.fmu`.
const DEFAULT_SCENE: &str = "cantilever";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest: Vec<&str> = args.iter().skip(1).map(String::as_str).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu_command(&rest),
        Some("interfaces") => interfaces(rest.contains(&"--check")),
        Some("guid") => guids(),
        Some("demo") => demo(),
        Some("test") => test(),
        Some("stability") => stability(&rest),
        Some("venv") => venv().map(|p| println!("python: {}", p.display())),
        _ => Err(Error::Usage),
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
    let status = cmd.current_dir(root()).status().map_err(|error| Error::Start { shown: shown.clone(), error })?;
    if status.success() {
        Ok(())
    } else {
        Err(Error::Failed { shown, status })
    }
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(io("read", path))
}

/// Every scene file of `scenes/`, sorted.
fn scene_files() -> Result<Vec<PathBuf>> {
    let dir = root().join("scenes");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(io("list", &dir))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    v.sort();
    Ok(v)
}

/// A scene file by name (`scenes/<name>.xml`) or path.
fn scene_path(arg: &str) -> Result<PathBuf> {
    let p = PathBuf::from(arg);
    if arg.ends_with(".xml") && p.exists() {
        return Ok(p);
    }
    let named = root().join("scenes").join(format!("{arg}.xml"));
    if named.exists() {
        return Ok(named);
    }
    let known: Vec<String> =
        scene_files()?.iter().filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned())).collect();
    Err(Error::NoScene { arg: arg.to_owned(), known })
}

/// A scene compiled: its file text, its interface, the FMI 2.0 modelDescription.xml the
/// library writes for it, and that text read back by the independent reader.
struct Compiled {
    text: String,
    iface: Interface,
    xml: String,
    parsed: md::ModelDescription,
}

/// Compiles a scene with the library's scene compiler and FMI 2 writer (the code the FMU
/// runs), and checks the written text with the independent reader.
fn interface_of(path: &Path) -> Result<Compiled> {
    let text = read(path)?;
    let iface = Interface::from_scene_text(&text).map_err(|error| Error::Scene { path: path.to_path_buf(), error })?;
    let xml = model_description(&iface);
    let parsed = md::load(&xml, &iface.guid).map_err(|errors| Error::Inconsistent { path: path.to_path_buf(), errors })?;
    Ok(Compiled { text, iface, xml, parsed })
}

fn committed(name: &str) -> PathBuf {
    root().join("modelDescription").join(format!("{name}.xml"))
}

fn interfaces(check_only: bool) -> Result<()> {
    let mut stale = Vec::new();
    for path in scene_files()? {
        let Compiled { iface, xml, .. } = interface_of(&path)?;
        let out = committed(&iface.scene.name);
        if std::fs::read_to_string(&out).ok().as_deref() == Some(xml.as_str()) {
            println!("{} is up to date ({})", out.display(), iface.guid);
            continue;
        }
        if check_only {
            stale.push(out.display().to_string());
        } else {
            std::fs::write(&out, &xml).map_err(io("write", &out))?;
            println!("wrote {} ({})", out.display(), iface.guid);
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        Err(Error::Stale(stale))
    }
}

fn guids() -> Result<()> {
    for path in scene_files()? {
        let iface = interface_of(&path)?.iface;
        println!("{:<20} {}", iface.scene.name, iface.guid);
    }
    Ok(())
}

/// Packs one scene FMU into `target/fmu/<file_name>.fmu`.
fn pack(path: &Path, file_name: &str, binary: &[u8]) -> Result<PathBuf> {
    let Compiled { text, iface, xml, parsed } = interface_of(path)?;
    let name = &iface.scene.name;
    let in_repo = path.parent().is_some_and(|d| d.ends_with("scenes"));
    if in_repo && std::fs::read_to_string(committed(name)).ok().as_deref() != Some(xml.as_str()) {
        eprintln!("xtask: warning: {} is stale; run `cargo xtask interfaces`", committed(name).display());
    }
    // the packed copy carries its generation date (SOURCE_DATE_EPOCH when set), the committed one none
    let xml = model_description_generated(&iface, Some(&build::generation_date()?));
    md::load(&xml, &iface.guid).map_err(|errors| Error::Inconsistent { path: path.to_path_buf(), errors })?;
    let id = MODEL_IDENTIFIER;
    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(io("create", &out_dir))?;
    let out = out_dir.join(format!("{file_name}.fmu"));
    let tmp = out_dir.join(format!("{file_name}.fmu.partial"));
    let entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        (format!("binaries/linux64/{id}.so"), binary.to_vec()),
        ("resources/scene.xml".into(), text.into_bytes()),
        ("documentation/index.html".into(), md::html_documentation(&parsed).into_bytes()),
    ];
    write_zip(&tmp, &entries)?;
    std::fs::rename(&tmp, &out).map_err(|error| Error::Move { from: tmp.clone(), to: out.clone(), error })?;
    Ok(out)
}

/// `fmu` with its arguments; prints what it wrote.
fn fmu_command(args: &[&str]) -> Result<()> {
    for p in fmus(args)? {
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// Packs the FMUs `args` names (`--native`: the binary of the host's toolchain, see build.rs).
fn fmus(args: &[&str]) -> Result<Vec<PathBuf>> {
    let toolchain = if args.contains(&"--native") { build::Toolchain::Native } else { build::Toolchain::Portable };
    let args: Vec<&str> = args.iter().copied().filter(|a| *a != "--native").collect();
    // check every scene first: a broken scene fails before the long build
    let mut jobs: Vec<(PathBuf, String)> = Vec::new();
    match args.first().copied() {
        None => jobs.push((scene_path(DEFAULT_SCENE)?, "quatbeam".into())),
        Some("--all") => {
            jobs.push((scene_path(DEFAULT_SCENE)?, "quatbeam".into()));
            for p in scene_files()? {
                let name = interface_of(&p)?.iface.scene.name;
                jobs.push((p, name));
            }
        }
        Some(arg) => {
            let p = scene_path(arg)?;
            let name = interface_of(&p)?.iface.scene.name;
            jobs.push((p, name));
        }
    }
    for (p, _) in &jobs {
        interface_of(p)?;
    }
    let library = build::build_library(toolchain)?;
    eprintln!("xtask: binary {} ({} bytes, checked)", library.path.display(), library.bytes.len());
    let binary = library.bytes;
    let written = jobs.iter().map(|(p, n)| pack(p, n, &binary)).collect::<Result<Vec<_>>>()?;
    if args.first() == Some(&"--all") {
        remove_stale_scene_fmus(&written)?;
    }
    Ok(written)
}

/// Removes scene FMUs of `target/fmu/` that no scene file makes any more (a renamed or
/// deleted scene): hosts that look through the directory must not find them.
fn remove_stale_scene_fmus(current: &[PathBuf]) -> Result<()> {
    let dir = target_dir().join("fmu");
    let Ok(entries) = std::fs::read_dir(&dir) else { return Ok(()) };
    for p in entries.filter_map(|e| e.ok().map(|e| e.path())) {
        if p.extension().is_none_or(|x| x != "fmu") || current.contains(&p) {
            continue;
        }
        let ours = std::fs::File::open(&p)
            .ok()
            .and_then(|f| zip::ZipArchive::new(f).ok())
            .is_some_and(|mut z| z.by_name("resources/scene.xml").is_ok() && z.by_name("binaries/linux64/quatbeam.so").is_ok());
        if ours {
            std::fs::remove_file(&p).map_err(io("remove", &p))?;
            eprintln!("xtask: removed {} (its scene is gone)", p.display());
        }
    }
    Ok(())
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<()> {
    let file = std::fs::File::create(path).map_err(io("create", path))?;
    let mut zip = zip::ZipWriter::new(file);
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(zip_err(name))?;
        zip.write_all(bytes).map_err(|e| Error::Zip { name: name.clone(), error: e.into() })?;
    }
    zip.finish().map_err(zip_err(path.display().to_string()))?;
    Ok(())
}

/// The Python that venvs are made from.
fn base_python() -> Result<&'static str> {
    ["python3.11", "python3"]
        .into_iter()
        .find(|p| Command::new(p).arg("--version").output().is_ok_and(|o| o.status.success()))
        .ok_or(Error::NoPython)
}

fn venv_python() -> PathBuf {
    root().join(".venv").join("bin").join("python")
}

/// Creates `.venv` if missing and installs requirements.txt, then this checkout's Python packages
/// (`pip install -e .`, pyproject.toml), when either file changed since the last install (a stamp
/// file inside the venv remembers what was installed).
fn venv() -> Result<PathBuf> {
    let python = venv_python();
    if !python.exists() {
        run(Command::new(base_python()?).args(["-m", "venv", ".venv"]))?;
    }
    let req = read(&root().join("requirements.txt"))? + &read(&root().join("pyproject.toml"))?;
    let stamp = root().join(".venv").join("quatbeam-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(req.as_str()) {
        run(Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
            "requirements.txt",
        ]))?;
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-e", "."]))?;
        std::fs::write(&stamp, &req).map_err(io("write", &stamp))?;
    }
    Ok(python)
}

fn demo() -> Result<()> {
    let python = venv()?;
    let fmu = fmus(&[])?.remove(0);
    run(Command::new(python).arg("examples/default_scene.py").arg(&fmu))
}

/// Environment of the Python tests: where the FMUs and the library reference runs are.
fn python_env<'a>(cmd: &'a mut Command, fmu: &Path) -> &'a mut Command {
    let examples = target_dir().join("release").join("examples");
    cmd.env("QUATBEAM_FMU", fmu)
        .env("QUATBEAM_FMU_DIR", target_dir().join("fmu"))
        .env("QUATBEAM_LIBRARY_RUN", examples.join("library_run"))
        .env("QUATBEAM_SCENE_RUN", examples.join("scene_run"))
}

fn test() -> Result<()> {
    let python = venv()?;
    let fmu = fmus(&["--all"])?.remove(0);
    run(cargo().args(["test", "--release", "--workspace", "--no-fail-fast"]))?;
    run(cargo().args(["build", "--release", "--example", "library_run", "--example", "scene_run"]))?;
    run(python_env(Command::new(python).args(["-m", "pytest", "tests", "-q"]), &fmu))
}

fn stability(args: &[&str]) -> Result<()> {
    let python = venv()?;
    let fmu = fmus(&["--all"])?.remove(0);
    let mut cmd = Command::new(python);
    cmd.arg("report/stability.py").args(args);
    run(python_env(&mut cmd, &fmu))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The library's modelDescription of every scene passes the independent reader, and the
    /// committed copy is that text.
    #[test]
    fn every_scene_passes_the_independent_reader() {
        let files = scene_files().unwrap();
        assert!(files.len() >= 5, "{files:?}");
        for p in files {
            let c = interface_of(&p).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(read(&committed(&c.iface.scene.name)).unwrap(), c.xml, "{} is stale", p.display());
            assert!(md::html_documentation(&c.parsed).contains(&format!("<code>{}</code>", c.iface.guid)));
        }
    }

    /// The reader catches what it is there to catch.
    #[test]
    fn the_reader_refuses_a_broken_interface() {
        let c = interface_of(&root().join("scenes/cantilever.xml")).unwrap();
        let other_guid = "{00000000-0000-0000-0000-000000000000}";
        assert!(md::load(&c.xml, other_guid).unwrap_err().iter().any(|e| e.contains("is stale")));
        let vr = c.xml.replacen("valueReference=\"100\"", "valueReference=\"250\"", 1);
        assert!(md::load(&vr, &c.iface.guid).unwrap_err().iter().any(|e| e.contains("must have a value reference in 100..200")));
        let unit = c.xml.replacen("unit=\"m\"", "unit=\"furlong\"", 1);
        assert!(md::load(&unit, &c.iface.guid).unwrap_err().iter().any(|e| e.contains("is not in UnitDefinitions")));
        let initial = c.xml.replacen("initial=\"exact\"", "initial=\"approx\"", 1);
        assert!(md::load(&initial, &c.iface.guid)
            .unwrap_err()
            .iter()
            .any(|e| e.contains("initial = \"approx\", a parameter needs \"exact\"")));
    }
}

//! Developer commands (`cargo xtask <command>`, alias in `.cargo/config.toml`).
//!
//! - `fmu [--native] [SCENE | PATH.xml | --all] [--fmi3] [--out PATH]`  build the cdylib (portable,
//!   glibc 2.17, with cargo-zigbuild from PyPI; `--native`: the host's toolchain; `build.rs`) and
//!   pack scene FMUs (the library's packer, `quatbeam::fmi::pack`: start values checked as the FMU
//!   checks them):
//!   no argument → `target/fmu/quatbeam.fmu` (the default scene, `cantilever`);
//!   `SCENE` (a name in `scenes/`) or a scene file → `target/fmu/<scene>.fmu`;
//!   `--fmi3` → the FMI 3.0 FMU instead, `target/fmu/<scene>.fmi3.fmu` (`xtask/src/fmi3.rs`);
//!   `--all` → every scene of `scenes/` plus `quatbeam.fmu`, each as FMI 2.0 and FMI 3.0, and
//!   removes the FMUs an earlier `--all` wrote (listed in `<dir>/.xtask-all`) whose scene is
//!   gone — never another file;
//!   `--out PATH`: the FMU file (one scene) or the folder (`--all`, or a PATH without `.fmu`)
//! - `interfaces [--check]`  regenerate (or only check) `modelDescription/<scene>.xml` and
//!   `modelDescription/<scene>.fmi3.xml`
//! - `guid`            print every scene's GUID
//! - `wheel [--install]`  the toolkit wheel `target/wheels/quatbeam-<version>-py3-none-<platform>.whl`
//!   (setuptools, the release binary inside; `wheel.rs`); `--install`: into a fresh user venv
//!   `target/wheel/venv` (the wheel and its `[study]` dependencies only)
//! - `demo`            venv + fmu + examples/default_scene.py (summary + out/default_scene.png) +
//!   the animation out/default_scene.gif (`python -m quatbeam_fmu.animate`) + the toolkit wheel
//! - `test`            venv + all FMUs + `cargo test --release --workspace` + `pytest tests -q`
//! - `stability`       venv + all FMUs + the full-horizon stability suite → docs/stability.md
//! - `tune SCENE --error E[,E..] [--horizon T] [--input NAME=VALUE ..] [--point PORT] [--dry-run]`
//!   a convergence study of the scene at its nominal parameters (in-process, the scene
//!   runtime), the cheapest discretisation per error level written into the scene file's
//!   `<accuracy>` table (`tune.rs`, docs/tuning.md)
//!
//! Each command does its own set-up on a fresh clone: the only prerequisites are the Rust
//! toolchain and Python 3.11 with pip (network: crates.io and PyPI).

mod build;
mod fmi3;
mod md;
mod tune;
mod wheel;

use quatbeam::fmi::fmi2::model_description::model_description;
use quatbeam::fmi::pack::{describe_file, write_fmu, Described, FmiVersion, PackError};
use quatbeam_scene::interface::Interface;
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
    /// A scene file the packer refuses (a start value the FMU would refuse), or an FMU that
    /// cannot be written.
    Pack {
        path: PathBuf,
        error: PackError,
    },
    /// The written modelDescription fails the independent reader.
    Inconsistent {
        path: PathBuf,
        errors: Vec<String>,
    },
    Stale(Vec<String>),
    Platform,
    NoPython,
    /// `pip wheel` wrote no wheel with the expected platform tag.
    NoWheel {
        dir: PathBuf,
        tag: String,
    },
    /// A built binary that fails its checks (xtask/src/build.rs).
    Binary {
        path: PathBuf,
        problem: build::BinaryProblem,
    },
    /// The tools directory cannot go on PATH (a ':' in its path).
    ToolsPath,
    /// A convergence study that cannot be made or cannot meet a level (xtask/src/tune.rs).
    Tune(tune::TuneError),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Usage => f.write_str(
                "usage: cargo xtask <fmu [--native] [SCENE | PATH.xml | --all] [--fmi3] [--out PATH] | interfaces [--check] | guid | demo | test | stability [--quick] | venv | wheel [--install] | tune SCENE --error E[,E..] [--horizon T] [--input NAME=VALUE ..] [--point PORT] [--dry-run]>",
            ),
            Error::Io { what, path, error } => write!(f, "cannot {what} {}: {error}", path.display()),
            Error::Start { shown, error } => write!(f, "cannot start {shown}: {error}"),
            Error::Failed { shown, status } => write!(f, "{shown} failed ({status})"),
            Error::NoScene { arg, known } => write!(f, "no scene {arg:?}: not a file, and scenes/ has {}", known.join(", ")),
            Error::Scene { path, error } => write!(f, "{}: {error}", path.display()),
            Error::Pack { path, error } => write!(f, "{}: {error}", path.display()),
            Error::Inconsistent { path, errors } => {
                write!(f, "the interface generated from {} is inconsistent:\n  - {}", path.display(), errors.join("\n  - "))
            }
            Error::Stale(files) => write!(f, "stale: {}; run `cargo xtask interfaces`", files.join(", ")),
            Error::Platform => f.write_str("packaging supports linux64 (x86_64 Linux) only for now"),
            Error::NoPython => f.write_str("no python3.11 (or python3) on PATH"),
            Error::NoWheel { dir, tag } => write!(f, "pip wheel wrote no quatbeam wheel for the platform {tag} into {}", dir.display()),
            Error::Binary { path, problem } => write!(f, "the built library {} {problem}", path.display()),
            Error::ToolsPath => write!(f, "the tools directory {} cannot be put on PATH", target_dir().join("tools").display()),
            Error::Tune(e) => write!(f, "tune: {e}"),
        }
    }
}

/// `Error::Io` of `what` on `path`.
fn io(what: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> Error {
    let path = path.to_path_buf();
    move |error| Error::Io { what, path, error }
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
        Some("wheel") => wheel_command(rest.contains(&"--install")),
        Some("demo") => demo(),
        Some("test") => test(),
        Some("stability") => stability(&rest),
        Some("venv") => venv().map(|p| println!("python: {}", p.display())),
        Some("tune") => tune::tune_command(&rest),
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

/// A scene compiled: its interface and the FMI 2.0 modelDescription.xml the library writes
/// for it (checked by the independent reader).
struct Compiled {
    iface: Interface,
    xml: String,
}

/// Compiles a scene with the library's scene compiler and FMI 2 writer (the code the FMU
/// runs), and checks the written text with the independent reader.
fn interface_of(path: &Path) -> Result<Compiled> {
    let iface = Interface::from_scene_file(path).map_err(|error| Error::Scene { path: path.to_path_buf(), error })?;
    let xml = model_description(&iface);
    md::load(&xml, &iface.guid).map_err(|errors| Error::Inconsistent { path: path.to_path_buf(), errors })?;
    Ok(Compiled { iface, xml })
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
    fmi3::interfaces(&scene_files()?, check_only, &mut stale)?;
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

/// Packs the scene file `path` into `out` with the library's packer (which checks the start
/// values as the FMU does), after checking the written model description with the
/// independent reader.
fn pack(path: &Path, out: &Path, binary: &[u8]) -> Result<PathBuf> {
    let described: Described =
        describe_file(path, FmiVersion::Fmi2).map_err(|error| Error::Pack { path: path.to_path_buf(), error })?;
    let iface = &described.iface;
    let inconsistent = |errors| Error::Inconsistent { path: path.to_path_buf(), errors };
    let parsed = md::load(&described.model_description, &iface.guid).map_err(inconsistent)?;
    // the documentation the library wrote from the interface is the table the independent
    // reader finds in the model description
    let documentation = md::html_documentation(&parsed);
    if !described.files.iter().any(|(name, bytes)| name == "documentation/index.html" && *bytes == documentation.as_bytes()) {
        return Err(inconsistent(vec!["documentation/index.html differs from the model description's variables".into()]));
    }
    let name = &iface.scene.name;
    let in_repo = path.parent().is_some_and(|d| d.ends_with("scenes"));
    if in_repo && std::fs::read_to_string(committed(name)).ok().as_deref() != Some(described.model_description.as_str()) {
        eprintln!("xtask: warning: {} is stale; run `cargo xtask interfaces`", committed(name).display());
    }
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io("create", dir))?;
    }
    write_fmu(&described, binary, out).map_err(|error| Error::Pack { path: path.to_path_buf(), error })?;
    Ok(out.to_path_buf())
}

/// `fmu` with its arguments; prints what it wrote.
fn fmu_command(args: &[&str]) -> Result<()> {
    for p in fmus(args)? {
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// The arguments of `fmu`: what to pack and `--out`.
struct FmuArgs<'a> {
    what: Option<&'a str>,
    out: Option<PathBuf>,
}

fn fmu_args<'a>(args: &[&'a str]) -> Result<FmuArgs<'a>> {
    let mut parsed = FmuArgs { what: None, out: None };
    let mut it = args.iter();
    while let Some(&a) = it.next() {
        if a == "--out" || a == "-o" {
            parsed.out = Some(PathBuf::from(it.next().ok_or(Error::Usage)?));
        } else if let Some(p) = a.strip_prefix("--out=") {
            parsed.out = Some(PathBuf::from(p));
        } else if parsed.what.is_none() {
            parsed.what = Some(a);
        } else {
            return Err(Error::Usage);
        }
    }
    Ok(parsed)
}

/// File that lists the FMUs `fmu --all` wrote into a folder (one file name per line): the
/// only files a later `--all` may remove.
const ALL_MANIFEST: &str = ".xtask-all";

fn fmus(args: &[&str]) -> Result<Vec<PathBuf>> {
    let fmi3_only = args.contains(&"--fmi3");
    let toolchain = if args.contains(&"--native") { build::Toolchain::Native } else { build::Toolchain::Portable };
    let args: Vec<&str> = args.iter().copied().filter(|a| *a != "--fmi3" && *a != "--native").collect();
    let FmuArgs { what, out } = fmu_args(&args)?;
    let all = what == Some("--all");
    // the output folder, and the file for one scene (`--out x.fmu`)
    let (dir, file) = match &out {
        Some(p) if !all && p.extension().is_some_and(|x| x == "fmu") => {
            (p.parent().unwrap_or(Path::new(".")).to_path_buf(), Some(p.clone()))
        }
        Some(p) => (p.clone(), None),
        None => (target_dir().join("fmu"), None),
    };
    // check every scene first: a broken scene fails before the long build
    let mut jobs: Vec<(PathBuf, String)> = Vec::new();
    match what {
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
        for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
            describe_file(p, version).map_err(|error| Error::Pack { path: p.clone(), error })?;
        }
    }
    let library = build::build_library(toolchain)?;
    eprintln!("xtask: binary {} ({} bytes, checked)", library.path.display(), library.bytes.len());
    let binary = library.bytes;
    let mut written = Vec::new();
    for (p, n) in &jobs {
        if !fmi3_only {
            written.push(pack(p, &file.clone().unwrap_or_else(|| dir.join(format!("{n}.fmu"))), &binary)?);
        }
        if fmi3_only || all {
            written.push(fmi3::pack(p, &file.clone().unwrap_or_else(|| dir.join(format!("{n}.fmi3.fmu"))), &binary)?);
        }
    }
    if all {
        remove_stale_scene_fmus(&dir, &written)?;
    }
    Ok(written)
}

/// Removes the FMUs of `dir` that an earlier `fmu --all` wrote (its manifest) and this one
/// did not (a renamed or deleted scene: hosts that look through the folder must not find
/// them), then records what this one wrote. Files `--all` did not write are never touched.
fn remove_stale_scene_fmus(dir: &Path, current: &[PathBuf]) -> Result<()> {
    let manifest = dir.join(ALL_MANIFEST);
    let names: Vec<String> = current.iter().filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned())).collect();
    let before = std::fs::read_to_string(&manifest).unwrap_or_default();
    for old in before.lines().filter(|l| !l.is_empty() && !names.iter().any(|n| n == l)) {
        // only plain file names ending in .fmu, as this function writes them
        if old.contains('/') || !old.ends_with(".fmu") {
            continue;
        }
        let p = dir.join(old);
        if p.is_file() {
            std::fs::remove_file(&p).map_err(io("remove", &p))?;
            eprintln!("xtask: removed {} (an earlier `fmu --all` wrote it; its scene is gone)", p.display());
        }
    }
    let text: String = names.iter().map(|n| format!("{n}\n")).collect();
    std::fs::write(&manifest, text).map_err(io("write", &manifest))
}

/// The Python that makes the venvs.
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

/// The user venv of `cargo xtask wheel`: the wheel and its dependencies only.
fn wheel_venv() -> PathBuf {
    target_dir().join("wheel").join("venv")
}

/// Builds the wheel (the release binary inside) with the developer venv's setuptools.
fn build_wheel() -> Result<PathBuf> {
    let python = venv()?;
    let binary = build::build_library(build::Toolchain::Portable)?.bytes;
    wheel::build(&python, &binary)
}

/// `wheel`: builds the wheel and, with `install`, installs it into a fresh user venv.
fn wheel_command(install: bool) -> Result<()> {
    let whl = build_wheel()?;
    println!("wrote {}", whl.display());
    if !install {
        return Ok(());
    }
    let user = wheel_venv();
    if user.exists() {
        std::fs::remove_dir_all(&user).map_err(io("remove", &user))?;
    }
    run(Command::new(base_python()?).arg("-m").arg("venv").arg(&user))?;
    let requirement = format!("{}[study]", whl.display());
    run(Command::new(user.join("bin").join("python"))
        .args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-c", "requirements.txt"])
        .arg(&requirement))?;
    println!("installed into {} (try: {}/bin/quatbeam pack scenes/cantilever.xml -o out/)", user.display(), user.display());
    Ok(())
}

fn demo() -> Result<()> {
    let python = venv()?;
    let fmu = fmus(&[])?.remove(0);
    run(Command::new(&python).arg("examples/default_scene.py").arg(&fmu))?;
    // the deformed beam over time: the default scene's FMI 3 FMU with 21 shape points
    // (quatbeam_fmu/animate.py) → out/default_scene.gif
    run(Command::new(python).args([
        "-m",
        "quatbeam_fmu.animate",
        "scenes/cantilever.xml",
        "--points",
        "21",
        "--input",
        "tip.force.y=30",
        "--input",
        "tip.force.z=-80",
        "--stop-time",
        "1",
        "--output-interval",
        "0.01",
        "--out",
        "out/default_scene.gif",
        "--title",
        "default scene (S3), tip force (0, 30, -80) N",
    ]))?;
    // the toolkit wheel (the same binary inside) for users without a Rust toolchain
    println!("wrote {}", build_wheel()?.display());
    Ok(())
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
    // one generation date for every FMU this run packs (here and in the tests' own packing),
    // so that the tests can compare FMUs byte for byte
    if std::env::var_os("SOURCE_DATE_EPOCH").is_none() {
        let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0);
        std::env::set_var("SOURCE_DATE_EPOCH", now.to_string());
    }
    let python = venv()?;
    let fmu = fmus(&["--all"])?.remove(0);
    let wheel = build_wheel()?;
    run(cargo().args(["test", "--release", "--workspace", "--no-fail-fast"]))?;
    run(cargo().args(["build", "--release", "--example", "library_run", "--example", "scene_run"]))?;
    run(python_env(Command::new(python).args(["-m", "pytest", "tests", "-q"]), &fmu).env("QUATBEAM_WHEEL", wheel))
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
            let parsed = md::load(&c.xml, &c.iface.guid).unwrap();
            let doc = md::html_documentation(&parsed);
            assert!(doc.contains(&format!("<code>{}</code>", c.iface.guid)));
            // the FMU's documentation, written by the library from the interface, is the
            // table the independent reader finds in the model description
            assert_eq!(quatbeam::fmi::pack::documentation(&c.iface, FmiVersion::Fmi2), doc, "{}", p.display());
            let fmi3 = doc
                .replace("FMI 2.0 co-simulation", "FMI 3.0 co-simulation")
                .replace("GUID <code>", "instantiation token <code>");
            assert_eq!(quatbeam::fmi::pack::documentation(&c.iface, FmiVersion::Fmi3), fmi3, "{}", p.display());
        }
    }

    /// `--all` removes what an earlier `--all` wrote and nothing else.
    #[test]
    fn all_removes_only_what_it_wrote() {
        let dir = std::env::temp_dir().join(format!("xtask-all-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for f in ["kept.fmu", "gone.fmu", "users.fmu"] {
            std::fs::write(dir.join(f), b"x").unwrap();
        }
        std::fs::write(dir.join(ALL_MANIFEST), "kept.fmu\ngone.fmu\n../outside.fmu\n").unwrap();
        remove_stale_scene_fmus(&dir, &[dir.join("kept.fmu"), dir.join("new.fmu")]).unwrap();
        assert!(dir.join("kept.fmu").exists() && dir.join("users.fmu").exists());
        assert!(!dir.join("gone.fmu").exists());
        assert_eq!(read(&dir.join(ALL_MANIFEST)).unwrap(), "kept.fmu\nnew.fmu\n");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn fmu_arguments() {
        let a = fmu_args(&["--all", "--out", "x"]).unwrap();
        assert_eq!((a.what, a.out), (Some("--all"), Some(PathBuf::from("x"))));
        let a = fmu_args(&["--out=y.fmu", "my.xml"]).unwrap();
        assert_eq!((a.what, a.out), (Some("my.xml"), Some(PathBuf::from("y.fmu"))));
        assert!(fmu_args(&["a", "b"]).is_err() && fmu_args(&["--out"]).is_err());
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

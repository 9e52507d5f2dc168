//! Packing a scene into an FMU, once, for every packer: `cargo xtask fmu` calls it as a
//! library, the Python packer (`quatbeam pack`, `python -m quatbeam_fmu.pack`) through the C
//! exports of [`super::pack_abi`], so both write the same bytes for the same scene.
//!
//! [`describe`] compiles the scene text, checks its start values with the rules and messages
//! of the running FMU ([`SceneInterface::setup`] and [`Running::build`], exactly what
//! `fmi2ExitInitializationMode` does before it computes the initial state), and returns the
//! model description and the other files of the FMU. [`fmu_bytes`] / [`write_fmu`] zip them
//! with the binary. Scene files reference no other files, so the FMU's `resources/` holds the
//! scene file only.

use super::binding::{SceneInterface, Value, SCENE_FILE};
use super::{LOG_CATEGORIES, MODEL_IDENTIFIER};
use crate::runtime::{BuildError, ParamError, Running};
use crate::scene::interface::{Causality, Interface, Kind};
use crate::scene::{ParamValue, SceneError};
use std::fmt;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The FMI version of the model description and the exports the FMU is packed for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0 co-simulation.
    Fmi2,
    /// FMI 3.0 co-simulation.
    Fmi3,
}

impl FmiVersion {
    /// The version by its major number (2), or None if no front end writes it.
    pub fn from_major(major: i32) -> Option<FmiVersion> {
        match major {
            2 => Some(FmiVersion::Fmi2),
            3 => Some(FmiVersion::Fmi3),
            _ => None,
        }
    }

    /// Path of the binary inside the FMU (FMI 2's platform folder `linux64`, FMI 3's platform
    /// tuple `x86_64-linux`).
    pub fn binary_entry(self) -> String {
        match self {
            FmiVersion::Fmi2 => format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
            FmiVersion::Fmi3 => format!("binaries/x86_64-linux/{MODEL_IDENTIFIER}.so"),
        }
    }

    /// The standard's name and what it calls the interface's fingerprint.
    fn words(self) -> (&'static str, &'static str) {
        match self {
            FmiVersion::Fmi2 => ("FMI 2.0", "GUID"),
            FmiVersion::Fmi3 => ("FMI 3.0", "instantiation token"),
        }
    }
}

/// Why a scene cannot be packed.
#[derive(Debug)]
pub enum PackError {
    /// The scene file does not compile.
    Scene(SceneError),
    /// A start value breaks its parameter's rule: the FMU would refuse it at initialisation
    /// with this same message.
    Values(ParamError),
    /// The beam model of the start values cannot be built (as the FMU would fail at initialisation).
    Build(BuildError),
    /// No front end writes this FMI version.
    Version(i32),
    /// A file operation (`what`: read, write, rename) on `path`.
    Io { what: &'static str, path: PathBuf, error: std::io::Error },
    /// `SOURCE_DATE_EPOCH` is set but not whole seconds.
    SourceDateEpoch(String),
    /// The zip archive cannot be written.
    Zip { entry: String, error: zip::result::ZipError },
}

impl fmt::Display for PackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PackError::Scene(e) => write!(f, "{e}"),
            PackError::Values(e) => {
                write!(
                    f,
                    "{e} (a start value in the scene file: the FMU would refuse it at initialisation; correct the scene file)"
                )
            }
            PackError::Build(e) => write!(f, "{e} (with the scene file's start values: the FMU would fail at initialisation)"),
            PackError::Version(v) => {
                write!(f, "FMI version {v} cannot be packed: this packer writes FMI 2.0 (version 2) and FMI 3.0 (version 3)")
            }
            PackError::SourceDateEpoch(v) => {
                write!(f, "SOURCE_DATE_EPOCH = {v:?} must be whole seconds since 1970-01-01 (or unset: the packing time)")
            }
            PackError::Io { what, path, error } => write!(f, "cannot {what} {}: {error}", path.display()),
            PackError::Zip { entry, error } => write!(f, "cannot write {entry} into the FMU: {error}"),
        }
    }
}

impl std::error::Error for PackError {}

/// A scene ready to be packed.
#[derive(Debug)]
pub struct Described {
    /// The FMI version the model description is written for.
    pub version: FmiVersion,
    /// The scene's interface (name, GUID, variables).
    pub iface: Interface,
    /// `modelDescription.xml`.
    pub model_description: String,
    /// Every other file of the FMU except the binary, by its path inside the FMU:
    /// `resources/scene.xml` (the text as given), `documentation/index.html`.
    pub files: Vec<(String, Vec<u8>)>,
}

/// Compiles `scene_text`, checks its start values as the FMU does at initialisation, and
/// writes the model description (`version`) and the FMU's other files. A scene that refers to
/// files (section tables) needs their folder: [`describe_in`].
pub fn describe(scene_text: &str, version: FmiVersion) -> Result<Described, PackError> {
    let iface = Interface::from_scene_text(scene_text).map_err(PackError::Scene)?;
    described(scene_text, iface, Vec::new(), version)
}

/// [`describe`] of a scene whose referenced files (plain names) are in `dir`: each is packed
/// beside the scene as `resources/<name>`, where the FMU's scene compiler looks for it.
pub fn describe_in(scene_text: &str, dir: &Path, version: FmiVersion) -> Result<Described, PackError> {
    let iface = Interface::from_scene_text_in(scene_text, dir).map_err(PackError::Scene)?;
    let mut extra = Vec::new();
    for name in &iface.scene.files {
        let path = dir.join(name);
        let bytes = std::fs::read(&path).map_err(|error| PackError::Io { what: "read", path: path.clone(), error })?;
        extra.push((format!("resources/{name}"), bytes));
    }
    described(scene_text, iface, extra, version)
}

/// [`describe_in`] of the scene file `path` (its folder holds the files it refers to).
pub fn describe_file(path: &Path, version: FmiVersion) -> Result<Described, PackError> {
    let text = std::fs::read_to_string(path).map_err(|error| PackError::Io { what: "read", path: path.to_path_buf(), error })?;
    describe_in(&text, path.parent().unwrap_or(Path::new("")), version)
}

fn described(
    scene_text: &str,
    iface: Interface,
    extra: Vec<(String, Vec<u8>)>,
    version: FmiVersion,
) -> Result<Described, PackError> {
    check_start_values(&iface)?;
    let model_description = match version {
        FmiVersion::Fmi2 => super::fmi2::model_description::model_description(&iface),
        FmiVersion::Fmi3 => super::fmi3::model_description::model_description(&iface),
    };
    let mut files = vec![
        (format!("resources/{SCENE_FILE}"), scene_text.as_bytes().to_vec()),
        ("documentation/index.html".into(), documentation(&iface, version).into_bytes()),
    ];
    files.extend(extra);
    Ok(Described { version, iface, model_description, files })
}

/// The checks of `fmi2ExitInitializationMode` on the start values: every parameter by its
/// rule, the memory budget, then the model and solver built (the initial state, which
/// depends on the host's inputs, is not computed).
fn check_start_values(iface: &Interface) -> Result<(), PackError> {
    let si = SceneInterface::new(iface.clone());
    let values: Vec<Value> = si.variables().iter().map(Value::start_of).collect();
    let setup = si.setup(&values).map_err(PackError::Values)?;
    Running::build(&setup, iface.scene.experiment.start.unwrap_or(0.0)).map_err(PackError::Build)?;
    Ok(())
}

/// The FMU's entries in their order: model description (`model_description`: the dated
/// text), binary, then [`Described::files`].
fn entries<'a>(d: &'a Described, binary: &'a [u8], model_description: &'a str) -> Vec<(String, &'a [u8])> {
    let mut v = vec![("modelDescription.xml".to_owned(), model_description.as_bytes()), (d.version.binary_entry(), binary)];
    v.extend(d.files.iter().map(|(name, bytes)| (name.clone(), bytes.as_slice())));
    v
}

/// The model description a packed FMU carries: [`Described::model_description`] with its
/// `generationDateAndTime` (FMI 2.0; the FMI 3.0 text carries none). The committed copies in
/// `modelDescription/` are the undated text, so they stay reproducible.
pub fn dated_model_description(d: &Described, generation_date: &str) -> String {
    match d.version {
        FmiVersion::Fmi2 => super::fmi2::model_description::model_description_generated(&d.iface, Some(generation_date)),
        FmiVersion::Fmi3 => d.model_description.clone(),
    }
}

/// The FMU's `generationDateAndTime`: `SOURCE_DATE_EPOCH` (whole seconds, for reproducible
/// builds) when set, else now; ISO 8601 UTC.
pub fn generation_date() -> Result<String, PackError> {
    let secs = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(v) => v.trim().parse::<u64>().map_err(|_| PackError::SourceDateEpoch(v.clone()))?,
        Err(_) => std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0),
    };
    Ok(iso8601_utc(secs))
}

/// Seconds since 1970-01-01T00:00:00Z as `YYYY-MM-DDThh:mm:ssZ` (proleptic Gregorian calendar;
/// the days-to-civil conversion of H. Hinnant, "chrono-compatible low-level date algorithms").
pub fn iso8601_utc(secs: u64) -> String {
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem % 3600 / 60, rem % 60)
}

pub fn fmu_bytes(d: &Described, binary: &[u8], generation_date: &str) -> Result<Vec<u8>, PackError> {
    let model_description = dated_model_description(d, generation_date);
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644)
        .last_modified_time(zip::DateTime::default());
    for (name, bytes) in entries(d, binary, &model_description) {
        let zip_err = |error| PackError::Zip { entry: name.clone(), error };
        zip.start_file(name.as_str(), options).map_err(zip_err)?;
        zip.write_all(bytes).map_err(|e| zip_err(e.into()))?;
    }
    let cursor = zip.finish().map_err(|error| PackError::Zip { entry: "the archive's directory".into(), error })?;
    Ok(cursor.into_inner())
}

/// Writes the FMU to `out` (through `out.partial`, renamed when complete: a host never sees
/// half an FMU).
pub fn write_fmu(d: &Described, binary: &[u8], out: &Path) -> Result<(), PackError> {
    let bytes = fmu_bytes(d, binary, &generation_date()?)?;
    let mut partial = out.as_os_str().to_owned();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    std::fs::write(&partial, bytes).map_err(|error| PackError::Io { what: "write", path: partial.clone(), error })?;
    std::fs::rename(&partial, out).map_err(|error| PackError::Io { what: "rename", path: partial.clone(), error })
}

/// Reads the binary at `binary` and writes the FMU of `d` to `out`.
pub fn pack_file(d: &Described, binary: &Path, out: &Path) -> Result<(), PackError> {
    let bytes = std::fs::read(binary).map_err(|error| PackError::Io { what: "read", path: binary.to_path_buf(), error })?;
    write_fmu(d, &bytes, out)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Start value as the documentation shows it (reals in plain notation).
fn start_text(v: Option<ParamValue>) -> String {
    match v {
        Some(ParamValue::Real(x)) => format!("{x}"),
        Some(ParamValue::Integer(i)) => i.to_string(),
        Some(ParamValue::Boolean(b)) => b.to_string(),
        None => String::new(),
    }
}

/// `documentation/index.html`: the scene's variables by causality, its default experiment
/// and the log categories (the same table as the model description of `version`).
pub fn documentation(iface: &Interface, version: FmiVersion) -> String {
    let (standard, fingerprint) = version.words();
    let scene = &iface.scene;
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:72em;margin:2em auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:.25em .5em;text-align:left;vertical-align:top}}th{{background:#eee}}</style>\
         </head><body>\n<h1>{name} {version}</h1>\n<p>{desc}</p>\n\
         <p>{standard} co-simulation, model identifier <code>{id}</code>, {fingerprint} <code>{guid}</code>.</p>\n",
        name = html_escape(&format!("quatbeam.{}", scene.name)),
        version = html_escape(quatbeam_scene::VERSION),
        desc = html_escape(&scene.description),
        id = html_escape(MODEL_IDENTIFIER),
        guid = html_escape(&iface.guid),
    );
    let e = &scene.experiment;
    if e.start.is_some() || e.stop.is_some() || e.step.is_some() {
        let opt = |x: Option<f64>| x.map(|x| x.to_string()).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            "<p>Default experiment: start {} s, stop {} s, step {} s.</p>",
            e.start.unwrap_or(0.0),
            opt(e.stop),
            opt(e.step)
        );
    }
    for causality in [Causality::Parameter, Causality::Input, Causality::Output, Causality::Independent] {
        let vars: Vec<_> = iface.variables.iter().filter(|v| v.causality == causality).collect();
        if vars.is_empty() {
            continue;
        }
        let _ = writeln!(s, "<h2>{}s</h2>\n<table><tr><th>name</th><th>vr</th><th>type</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr>", causality.name());
        for v in vars {
            let unit = if v.kind == Kind::Real { v.unit.unwrap_or("") } else { "" };
            let _ = writeln!(
                s,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                html_escape(&v.name),
                v.vr,
                v.kind.name(),
                html_escape(v.variability.name()),
                html_escape(&start_text(v.start)),
                html_escape(unit),
                html_escape(&v.description)
            );
        }
        let _ = writeln!(s, "</table>");
    }
    let _ = writeln!(s, "<h2>Log categories</h2>\n<ul>");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(s, "<li><code>{}</code>: {}</li>", html_escape(name), html_escape(description));
    }
    let _ = writeln!(s, "</ul>\n</body></html>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    const DATE: &str = "2026-12-17T09:00:00Z";
    use crate::fmi::binding::DEFAULT_SCENE;

    /// `DEFAULT_SCENE` with one attribute value replaced (the first occurrence of `from`).
    fn edited(from: &str, to: &str) -> String {
        assert!(DEFAULT_SCENE.contains(from), "{from}");
        DEFAULT_SCENE.replacen(from, to, 1)
    }

    /// The message the FMU logs for the same start values (the runtime's own check).
    fn runtime_message(text: &str) -> String {
        let iface = Interface::from_scene_text(text).unwrap();
        let si = SceneInterface::new(iface);
        let values: Vec<Value> = si.variables().iter().map(Value::start_of).collect();
        si.setup(&values).unwrap_err().to_string()
    }

    #[test]
    fn dates_are_iso8601_utc() {
        assert_eq!(iso8601_utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(iso8601_utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(iso8601_utc(1_797_411_600), "2026-12-16T09:00:00Z");
    }

    #[test]
    fn the_default_scene_packs_with_its_committed_interface() {
        let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let fmi3 = describe(DEFAULT_SCENE, FmiVersion::Fmi3).unwrap();
        let committed = std::fs::read_to_string(root.join("modelDescription/cantilever.fmi3.xml")).unwrap();
        assert_eq!(fmi3.model_description, committed);
        assert!(String::from_utf8_lossy(&fmi3.files[1].1).contains("FMI 3.0 co-simulation"));
        let d = describe(DEFAULT_SCENE, FmiVersion::Fmi2).unwrap();
        let committed = std::fs::read_to_string(root.join("modelDescription/cantilever.xml")).unwrap();
        assert_eq!(d.model_description, committed);
        assert_eq!(d.files[0], ("resources/scene.xml".to_owned(), DEFAULT_SCENE.as_bytes().to_vec()));
        assert!(String::from_utf8_lossy(&d.files[1].1).contains(&format!("<code>{}</code>", d.iface.guid)));
    }

    /// Values the FMU refuses at initialisation are refused when packing, with its message.
    #[test]
    fn start_values_the_fmu_refuses_are_refused_when_packing() {
        let cases = [
            edited("length=\"1\"", "length=\"0\""),
            edited("EA=\"1.649336e7\"", "EA=\"-1\""),
            edited("order=\"2\"", "order=\"7\""),
            edited("tolerance=\"1e-8\"", "tolerance=\"2\""),
        ];
        for (text, name) in cases.iter().zip(["length", "EA", "order", "tolerance"]) {
            let e = describe(text, FmiVersion::Fmi2).unwrap_err();
            assert!(matches!(e, PackError::Values(_)), "{e}");
            let message = e.to_string();
            assert!(message.starts_with(&runtime_message(text)), "{message}");
            assert!(message.contains(name), "{message}");
        }
    }

    #[test]
    fn a_scene_that_does_not_compile_is_refused() {
        let e = describe("<scene>", FmiVersion::Fmi2).unwrap_err();
        assert!(matches!(e, PackError::Scene(_)), "{e}");
        assert_eq!(FmiVersion::from_major(4), None);
        assert_eq!(
            PackError::Version(4).to_string(),
            "FMI version 4 cannot be packed: this packer writes FMI 2.0 (version 2) and FMI 3.0 (version 3)"
        );
    }

    /// The same scene and binary give the same bytes, and the archive holds the entries in order.
    #[test]
    fn fmu_bytes_are_reproducible() {
        let d = describe(DEFAULT_SCENE, FmiVersion::Fmi2).unwrap();
        let a = fmu_bytes(&d, b"binary", DATE).unwrap();
        assert_eq!(a, fmu_bytes(&describe(DEFAULT_SCENE, FmiVersion::Fmi2).unwrap(), b"binary", DATE).unwrap());
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
        let names: Vec<String> = (0..z.len()).map(|i| z.by_index(i).unwrap().name().unwrap().into_owned()).collect();
        assert_eq!(
            names,
            ["modelDescription.xml", "binaries/linux64/quatbeam.so", "resources/scene.xml", "documentation/index.html"]
        );
        let mut bin = String::new();
        std::io::Read::read_to_string(&mut z.by_name("binaries/linux64/quatbeam.so").unwrap(), &mut bin).unwrap();
        assert_eq!(bin, "binary");
        let fmi3 = fmu_bytes(&describe(DEFAULT_SCENE, FmiVersion::Fmi3).unwrap(), b"binary", DATE).unwrap();
        let mut z3 = zip::ZipArchive::new(std::io::Cursor::new(fmi3)).unwrap();
        assert_eq!(z3.by_index(1).unwrap().name().unwrap(), "binaries/x86_64-linux/quatbeam.so");
    }
}

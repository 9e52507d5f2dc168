//! The FMI 3.0 side of `cargo xtask`: `modelDescription/<scene>.fmi3.xml` (written and checked
//! by `interfaces`) and `target/fmu/<scene>.fmi3.fmu` (packed by `fmu <scene> --fmi3`, and by
//! `fmu --all` beside every FMI 2.0 FMU) with the library's packer (`quatbeam::fmi::pack`). The
//! binary is the same cdylib as FMI 2's: it exports both APIs (their symbol names differ), so
//! one build serves both.

use super::{committed, interface_of, io, read, Compiled, Error, Result};
use quatbeam::fmi::fmi3::model_description::model_description;
use quatbeam::fmi::pack::{describe_file, write_fmu, FmiVersion};
use std::path::{Path, PathBuf};

/// The committed FMI 3 model description of a scene.
pub fn committed_fmi3(name: &str) -> PathBuf {
    let fmi2 = committed(name);
    fmi2.with_file_name(format!("{name}.fmi3.xml"))
}

/// The FMI 3 model description text of a scene (and its compiled FMI 2 side).
fn fmi3_of(path: &Path) -> Result<(Compiled, String)> {
    let c = interface_of(path)?;
    let xml = model_description(&c.iface);
    if !xml.contains(&format!("instantiationToken=\"{}\"", c.iface.guid)) {
        return Err(Error::Inconsistent {
            path: path.to_path_buf(),
            errors: vec![format!("the FMI 3 instantiationToken is not the interface's GUID {}", c.iface.guid)],
        });
    }
    Ok((c, xml))
}

/// `interfaces` for FMI 3: writes (or, `check_only`, lists as stale) each scene's
/// `modelDescription/<scene>.fmi3.xml`.
pub fn interfaces(scenes: &[PathBuf], check_only: bool, stale: &mut Vec<String>) -> Result<()> {
    for path in scenes {
        let (c, xml) = fmi3_of(path)?;
        let out = committed_fmi3(&c.iface.scene.name);
        if std::fs::read_to_string(&out).ok().as_deref() == Some(xml.as_str()) {
            println!("{} is up to date ({})", out.display(), c.iface.guid);
        } else if check_only {
            stale.push(out.display().to_string());
        } else {
            std::fs::write(&out, &xml).map_err(io("write", &out))?;
            println!("wrote {} ({})", out.display(), c.iface.guid);
        }
    }
    Ok(())
}

/// Packs the FMI 3.0 FMU of the scene file `path` into `out` with the library's packer (start
/// values checked as the FMU checks them), after the independent checks of `fmi3_of`.
pub fn pack(path: &Path, out: &Path, binary: &[u8]) -> Result<PathBuf> {
    let described = describe_file(path, FmiVersion::Fmi3).map_err(|error| Error::Pack { path: path.to_path_buf(), error })?;
    let (Compiled { iface, .. }, xml) = fmi3_of(path)?;
    if described.model_description != xml {
        let errors = vec!["the packer's FMI 3 model description is not the interface's".to_owned()];
        return Err(Error::Inconsistent { path: path.to_path_buf(), errors });
    }
    let name = &iface.scene.name;
    let in_repo = path.parent().is_some_and(|d| d.ends_with("scenes"));
    if in_repo && read(&committed_fmi3(name)).ok().as_deref() != Some(xml.as_str()) {
        eprintln!("xtask: warning: {} is stale; run `cargo xtask interfaces`", committed_fmi3(name).display());
    }
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io("create", dir))?;
    }
    write_fmu(&described, binary, out).map_err(|error| Error::Pack { path: path.to_path_buf(), error })?;
    Ok(out.to_path_buf())
}

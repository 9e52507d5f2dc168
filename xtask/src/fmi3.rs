//! The FMI 3.0 side of `cargo xtask`: `modelDescription/<scene>.fmi3.xml` (written and checked
//! by `interfaces`) and `target/fmu/<scene>.fmi3.fmu` (packed by `fmu <scene> --fmi3`, and by
//! `fmu --all` beside every FMI 2.0 FMU). The binary is the same cdylib as FMI 2's: it
//! exports both APIs (their symbol names differ), so one build serves both.

use super::{committed, interface_of, io, md, read, write_zip, Compiled, Error, Result};
use quatbeam::fmi::fmi3::model_description::model_description;
use quatbeam::fmi::MODEL_IDENTIFIER;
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

/// Packs the FMI 3.0 FMU of one scene into `<out_dir>/<file_name>.fmi3.fmu`.
pub fn pack(path: &Path, file_name: &str, binary: &[u8], out_dir: &Path) -> Result<PathBuf> {
    let (Compiled { text, iface, parsed, .. }, xml) = fmi3_of(path)?;
    let name = &iface.scene.name;
    let in_repo = path.parent().is_some_and(|d| d.ends_with("scenes"));
    if in_repo && read(&committed_fmi3(name)).ok().as_deref() != Some(xml.as_str()) {
        eprintln!("xtask: warning: {} is stale; run `cargo xtask interfaces`", committed_fmi3(name).display());
    }
    let documentation = md::html_documentation(&parsed)
        .replace("FMI 2.0 co-simulation", "FMI 3.0 co-simulation")
        .replace("GUID <code>", "instantiation token <code>");
    std::fs::create_dir_all(out_dir).map_err(io("create", out_dir))?;
    let out = out_dir.join(format!("{file_name}.fmi3.fmu"));
    let tmp = out_dir.join(format!("{file_name}.fmi3.fmu.partial"));
    let id = MODEL_IDENTIFIER;
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        // FMI 3 names the platform directory by its tuple
        (format!("binaries/x86_64-linux/{id}.so"), binary.to_vec()),
        ("resources/scene.xml".into(), text.into_bytes()),
        ("documentation/index.html".into(), documentation.into_bytes()),
    ];
    entries.extend(crate::resources::scene_resources(path, &iface).map_err(io("read the files of", path))?);
    write_zip(&tmp, &entries)?;
    std::fs::rename(&tmp, &out).map_err(|error| Error::Move { from: tmp.clone(), to: out.clone(), error })?;
    Ok(out)
}

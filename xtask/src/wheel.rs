//! `cargo xtask wheel`: the pip-installable toolkit (`quatbeam` on the command line,
//! `quatbeam_fmu`, `quatbeam_study`, `quatbeam_cosim`, `quatbeam_report`) with the compiled
//! binary inside, built by setuptools (`pip wheel`) from a staged copy of the Python sources.
//!
//! The binary is package data (`quatbeam_fmu/binaries/linux64/quatbeam.so`), loaded with
//! ctypes: the FMU binary itself, not a Python extension module, so the wheel is tagged
//! `py3-none-<platform>` — any CPython 3.11+, one platform. The platform tag is read from the
//! binary: `manylinux2014_x86_64` when it needs glibc 2.17 at most, else
//! `manylinux_2_<minor>_x86_64` of the highest glibc symbol version it needs.

use super::{io, root, run, target_dir, Error, Result};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Python sources of the wheel: (folder in the checkout, package folder in the wheel), as
/// `[tool.setuptools.package-dir]` of pyproject.toml maps them.
const PACKAGES: &[(&str, &str)] = &[
    ("quatbeam_fmu", "quatbeam_fmu"),
    ("quatbeam_study", "quatbeam_study"),
    ("report", "report"),
    ("examples/cosim", "examples/cosim"),
];
/// Files of the checkout the wheel's metadata names.
const FILES: &[&str] = &["pyproject.toml", "README.md", "LICENSE-MIT", "LICENSE-APACHE"];

/// The highest `GLIBC_2.N` symbol version named in an ELF binary's bytes (its version needs).
pub fn max_glibc_minor(binary: &[u8]) -> Option<u32> {
    const TAG: &[u8] = b"GLIBC_2.";
    let mut best = None;
    let mut i = 0;
    while let Some(at) = binary[i..].windows(TAG.len()).position(|w| w == TAG) {
        let start = i + at + TAG.len();
        let digits: String = binary[start..].iter().take_while(|b| b.is_ascii_digit()).map(|&b| b as char).collect();
        if let Ok(minor) = digits.parse::<u32>() {
            best = best.max(Some(minor));
        }
        i = start;
    }
    best
}

/// The wheel's platform tag for a linux x86_64 binary.
pub fn platform_tag(binary: &[u8]) -> String {
    match max_glibc_minor(binary) {
        Some(minor) if minor > 17 => format!("manylinux_2_{minor}_x86_64"),
        _ => "manylinux2014_x86_64".into(),
    }
}

/// Copies the `.py` files (and nothing else) of `from` into `to`, recursively.
fn copy_py(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).map_err(io("create", to))?;
    for entry in std::fs::read_dir(from).map_err(io("list", from))? {
        let p = entry.map_err(io("list", from))?.path();
        let name = p.file_name().unwrap_or_default();
        if p.is_dir() {
            if name != "__pycache__" && name != "binaries" {
                copy_py(&p, &to.join(name))?;
            }
        } else if p.extension().is_some_and(|x| x == "py") {
            std::fs::copy(&p, to.join(name)).map_err(io("copy", &p))?;
        }
    }
    Ok(())
}

/// Builds `target/wheels/quatbeam-<version>-py3-none-<platform>.whl` with the binary `binary`
/// using `python` (a venv with pip and setuptools); returns its path.
pub fn build(python: &Path, binary: &[u8]) -> Result<PathBuf> {
    let work = target_dir().join("wheel");
    let stage = work.join("stage");
    if stage.exists() {
        std::fs::remove_dir_all(&stage).map_err(io("remove", &stage))?;
    }
    for (from, to) in PACKAGES {
        copy_py(&root().join(from), &stage.join(to))?;
    }
    for f in FILES {
        let from = root().join(f);
        std::fs::copy(&from, stage.join(f)).map_err(io("copy", &from))?;
    }
    let bin_dir = stage.join("quatbeam_fmu").join("binaries").join("linux64");
    std::fs::create_dir_all(&bin_dir).map_err(io("create", &bin_dir))?;
    let so = bin_dir.join("quatbeam.so");
    std::fs::write(&so, binary).map_err(io("write", &so))?;
    let tag = platform_tag(binary);
    let out = target_dir().join("wheels");
    std::fs::create_dir_all(&out).map_err(io("create", &out))?;
    run(Command::new(python)
        .args(["-m", "pip", "wheel", "--quiet", "--disable-pip-version-check", "--no-deps", "--no-build-isolation"])
        .arg(format!("--config-settings=--build-option=--plat-name={tag}"))
        .arg("-w")
        .arg(&out)
        .arg(&stage))?;
    // setuptools leaves its build tree in the stage; the stage is rebuilt each time
    let made: Vec<PathBuf> = wheels_in(&out)?
        .into_iter()
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().ends_with(&format!("-py3-none-{tag}.whl"))))
        .collect();
    let newest = made
        .into_iter()
        .max_by_key(|p| p.metadata().and_then(|m| m.modified()).ok())
        .ok_or_else(|| Error::NoWheel { dir: out.clone(), tag: tag.clone() })?;
    Ok(newest)
}

fn wheels_in(dir: &Path) -> Result<Vec<PathBuf>> {
    Ok(std::fs::read_dir(dir)
        .map_err(io("list", dir))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "whl"))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_platform_tag_follows_the_highest_glibc_version() {
        assert_eq!(max_glibc_minor(b"\0GLIBC_2.2.5\0GLIBC_2.34\0GLIBC_2.14\0"), Some(34));
        assert_eq!(platform_tag(b"\0GLIBC_2.2.5\0GLIBC_2.34\0"), "manylinux_2_34_x86_64");
        assert_eq!(platform_tag(b"\0GLIBC_2.2.5\0GLIBC_2.17\0GLIBC_PRIVATE\0"), "manylinux2014_x86_64");
        assert_eq!(max_glibc_minor(b"no versions"), None);
    }
}

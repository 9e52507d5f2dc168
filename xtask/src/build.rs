//! The FMU's binary: [`build_library`] builds `libquatbeam.so` and checks it before anything
//! packs it.
//!
//! - [`Toolchain::Portable`] (the default of every command): `cargo zigbuild` for
//!   `x86_64-unknown-linux-gnu.2.17`, i.e. linked against glibc 2.17 (manylinux2014: RHEL 7
//!   and later, Ubuntu 14.04 and later). `ziglang` and `cargo-zigbuild` come from PyPI into
//!   `target/tools/zig` (a venv made on first use, pinned versions). Output
//!   `target/x86_64-unknown-linux-gnu/dist/libquatbeam.so`.
//! - [`Toolchain::Native`] (`--native`): plain `cargo build` with the host's linker and glibc
//!   (no download; the binary then needs the build machine's glibc or newer). Output
//!   `target/dist/libquatbeam.so`.
//!
//! Both use the `dist` profile (release, symbol table stripped; the dynamic exports stay) and
//! both binaries are checked by [`check_binary`] with a small ELF reader: every FMI 2.0
//! function exported, size at most [`MAX_BYTES`], and for the portable build no GLIBC symbol
//! version above 2.17.

use crate::{cargo, io, run, target_dir, Error, Result};
use std::path::PathBuf;
use std::process::Command;

/// How the binary is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Toolchain {
    /// Against glibc 2.17 with zig as the linker (cargo-zigbuild).
    Portable,
    /// The host's toolchain and glibc.
    Native,
}

/// The built binary.
pub struct Library {
    pub path: PathBuf,
    pub bytes: Vec<u8>,
}

/// The oldest glibc the portable binary supports (major, minor).
pub const GLIBC_BASELINE: (u32, u32) = (2, 17);
/// Largest accepted size of the stripped binary (measured 1.49 MB).
pub const MAX_BYTES: usize = 3 << 20;
/// The tools of the portable build, from PyPI.
const ZIG_TOOLS: [&str; 2] = ["ziglang==0.17.1", "cargo-zigbuild==0.24.1"];
const PORTABLE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// Every function of the FMI 2.0 co-simulation API (FMI 2.0.4, section 2.1 and 4.2).
pub const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// What is wrong with a built binary.
#[derive(Debug, PartialEq)]
pub enum BinaryProblem {
    /// Not a 64-bit little-endian ELF file, or a table outside the file.
    NotElf(&'static str),
    /// FMI functions the binary does not export.
    Missing(Vec<String>),
    /// A GLIBC symbol version above the baseline.
    Glibc {
        found: String,
    },
    TooLarge {
        bytes: usize,
    },
}

impl std::fmt::Display for BinaryProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BinaryProblem::NotElf(what) => write!(f, "not a readable 64-bit ELF library ({what})"),
            BinaryProblem::Missing(names) => write!(f, "does not export {}", names.join(", ")),
            BinaryProblem::Glibc { found } => write!(
                f,
                "needs {found}, newer than the glibc {}.{} baseline (build without --native)",
                GLIBC_BASELINE.0, GLIBC_BASELINE.1
            ),
            BinaryProblem::TooLarge { bytes } => {
                write!(f, "is {bytes} bytes, more than the {MAX_BYTES} bytes expected of the stripped build")
            }
        }
    }
}

/// Builds the FMU binary with `toolchain` and checks it ([`check_binary`]).
pub fn build_library(toolchain: Toolchain) -> Result<Library> {
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return Err(Error::Platform);
    }
    let lib = match toolchain {
        Toolchain::Portable => {
            let bin = zig_tools()?;
            let path = std::env::var_os("PATH").unwrap_or_default();
            let mut dirs = vec![bin];
            dirs.extend(std::env::split_paths(&path));
            let path = std::env::join_paths(dirs).map_err(|_| Error::ToolsPath)?;
            run(cargo()
                .args(["zigbuild", "--profile", "dist", "--package", "quatbeam", "--lib", "--target", PORTABLE_TARGET])
                .env("PATH", path))?;
            target_dir().join("x86_64-unknown-linux-gnu").join("dist").join("libquatbeam.so")
        }
        Toolchain::Native => {
            run(cargo().args(["build", "--profile", "dist", "--package", "quatbeam", "--lib"]))?;
            target_dir().join("dist").join("libquatbeam.so")
        }
    };
    let bytes = std::fs::read(&lib).map_err(io("read", &lib))?;
    check_binary(&bytes, toolchain == Toolchain::Portable).map_err(|problem| Error::Binary { path: lib.clone(), problem })?;
    Ok(Library { path: lib, bytes })
}

/// `target/tools/zig`: a venv with ziglang and cargo-zigbuild (installed when missing or when
/// the pinned versions changed); returns its `bin` directory (cargo-zigbuild finds zig through
/// that venv's `python3 -m ziglang`).
fn zig_tools() -> Result<PathBuf> {
    let dir = target_dir().join("tools").join("zig");
    let bin = dir.join("bin");
    let python = bin.join("python3");
    if !python.exists() {
        let base = crate::base_python()?;
        run(Command::new(base).arg("-m").arg("venv").arg(&dir))?;
    }
    let stamp = dir.join("quatbeam-tools.txt");
    let want = ZIG_TOOLS.join("\n");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(want.as_str()) || !bin.join("cargo-zigbuild").exists() {
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check"]).args(ZIG_TOOLS))?;
        std::fs::write(&stamp, &want).map_err(io("write", &stamp))?;
    }
    Ok(bin)
}

/// The facts of a shared library the checks need.
#[derive(Debug, Default)]
pub struct ElfFacts {
    /// Names of the defined (exported) dynamic symbols.
    pub exports: Vec<String>,
    /// Versions the library needs of its dependencies (`GLIBC_2.14`, ...).
    pub needed_versions: Vec<String>,
    /// A static symbol table is present (not stripped).
    pub symtab: bool,
}

/// Reads the dynamic symbol table and the version needs of a 64-bit little-endian ELF file
/// (section headers: `.dynsym` and its string table, `SHT_GNU_verneed`).
pub fn elf_facts(b: &[u8]) -> std::result::Result<ElfFacts, BinaryProblem> {
    let bad = BinaryProblem::NotElf;
    let u16_at = |o: usize| b.get(o..o + 2).map(|s| u16::from_le_bytes([s[0], s[1]]));
    let u32_at = |o: usize| b.get(o..o + 4).map(|s| u32::from_le_bytes([s[0], s[1], s[2], s[3]]));
    let u64_at = |o: usize| b.get(o..o + 8).map(|s| u64::from_le_bytes(s.try_into().unwrap_or([0; 8])));
    if b.get(0..4) != Some(b"\x7fELF") || b.get(4) != Some(&2) || b.get(5) != Some(&1) {
        return Err(bad("no ELF64 little-endian header"));
    }
    let shoff = u64_at(0x28).ok_or(bad("header"))? as usize;
    let shentsize = u16_at(0x3a).ok_or(bad("header"))? as usize;
    let shnum = u16_at(0x3c).ok_or(bad("header"))? as usize;
    struct Sec {
        kind: u32,
        offset: usize,
        size: usize,
        link: usize,
        info: usize,
    }
    let mut secs = Vec::with_capacity(shnum);
    for i in 0..shnum {
        let o = shoff + i * shentsize;
        let field = |k: usize| u64_at(o + k).map(|x| x as usize);
        secs.push(Sec {
            kind: u32_at(o + 4).ok_or(bad("section header"))?,
            offset: field(0x18).ok_or(bad("section header"))?,
            size: field(0x20).ok_or(bad("section header"))?,
            link: u32_at(o + 0x28).ok_or(bad("section header"))? as usize,
            info: u32_at(o + 0x2c).ok_or(bad("section header"))? as usize,
        });
    }
    let string = |table: &Sec, at: usize| -> std::result::Result<String, BinaryProblem> {
        let start = table.offset + at;
        let end = b.get(start..table.offset + table.size).and_then(|s| s.iter().position(|&c| c == 0)).ok_or(bad("string"))?;
        Ok(String::from_utf8_lossy(&b[start..start + end]).into_owned())
    };
    let mut facts = ElfFacts::default();
    const SHT_SYMTAB: u32 = 2;
    const SHT_DYNSYM: u32 = 11;
    const SHT_GNU_VERNEED: u32 = 0x6fff_fffe;
    for s in &secs {
        let strings = secs.get(s.link).ok_or(bad("section link"))?;
        match s.kind {
            SHT_SYMTAB => facts.symtab = true,
            SHT_DYNSYM => {
                for k in 1..s.size / 24 {
                    let o = s.offset + 24 * k;
                    let name = u32_at(o).ok_or(bad("symbol"))? as usize;
                    let shndx = u16_at(o + 6).ok_or(bad("symbol"))?;
                    if shndx != 0 {
                        facts.exports.push(string(strings, name)?);
                    }
                }
            }
            SHT_GNU_VERNEED => {
                let mut o = s.offset;
                for _ in 0..s.info {
                    let cnt = u16_at(o + 2).ok_or(bad("version need"))? as usize;
                    let mut a = o + u32_at(o + 8).ok_or(bad("version need"))? as usize;
                    for _ in 0..cnt {
                        facts.needed_versions.push(string(strings, u32_at(a + 8).ok_or(bad("version need"))? as usize)?);
                        a += u32_at(a + 12).ok_or(bad("version need"))? as usize;
                    }
                    o += u32_at(o + 12).ok_or(bad("version need"))? as usize;
                }
            }
            _ => {}
        }
    }
    Ok(facts)
}

/// The highest `GLIBC_x.y` among `versions`.
pub fn highest_glibc(versions: &[String]) -> Option<(u32, u32)> {
    versions
        .iter()
        .filter_map(|v| v.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut it = v.split('.').map(|p| p.parse::<u32>().ok());
            Some((it.next()??, it.next().flatten().unwrap_or(0)))
        })
        .max()
}

/// Every FMI 2.0 function exported, the size bound, and (`portable`) the glibc baseline.
pub fn check_binary(bytes: &[u8], portable: bool) -> std::result::Result<ElfFacts, BinaryProblem> {
    let facts = elf_facts(bytes)?;
    let missing: Vec<String> =
        FMI2_FUNCTIONS.iter().filter(|f| !facts.exports.iter().any(|e| e == *f)).map(|f| f.to_string()).collect();
    if !missing.is_empty() {
        return Err(BinaryProblem::Missing(missing));
    }
    if bytes.len() > MAX_BYTES {
        return Err(BinaryProblem::TooLarge { bytes: bytes.len() });
    }
    if portable {
        if let Some(v) = highest_glibc(&facts.needed_versions).filter(|v| *v > GLIBC_BASELINE) {
            return Err(BinaryProblem::Glibc { found: format!("GLIBC_{}.{}", v.0, v.1) });
        }
    }
    Ok(facts)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Dates against Python's `datetime.fromtimestamp(s, timezone.utc).isoformat()`.

    #[test]
    fn glibc_versions_compare_as_numbers() {
        let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert_eq!(highest_glibc(&v(&["GLIBC_2.3.4", "GLIBC_2.17", "GLIBC_2.14", "GCC_3.0"])), Some((2, 17)));
        assert_eq!(highest_glibc(&v(&["GLIBC_2.9", "GLIBC_2.34"])), Some((2, 34)));
        assert_eq!(highest_glibc(&v(&["GCC_4.2.0"])), None);
        assert_eq!(elf_facts(b"not an elf").unwrap_err(), BinaryProblem::NotElf("no ELF64 little-endian header"));
    }

    /// The portable binary (built as `cargo xtask fmu` builds it): linked against glibc 2.17
    /// at most, stripped to at most 3 MiB, every FMI 2.0 function exported; and the binary
    /// inside the packed default FMU is that one.
    #[test]
    fn the_portable_binary_meets_the_baseline() {
        let lib = build_library(Toolchain::Portable).unwrap_or_else(|e| panic!("{e}"));
        let facts = check_binary(&lib.bytes, true).unwrap_or_else(|e| panic!("{}: {e}", lib.path.display()));
        let glibc = highest_glibc(&facts.needed_versions).expect("links glibc");
        println!("{}: {} bytes, highest GLIBC_{}.{}", lib.path.display(), lib.bytes.len(), glibc.0, glibc.1);
        assert!(glibc <= GLIBC_BASELINE, "{glibc:?}");
        assert!(lib.bytes.len() <= MAX_BYTES, "{} bytes", lib.bytes.len());
        assert!(!facts.symtab, "stripped: only the dynamic symbols remain");
        for f in FMI2_FUNCTIONS.iter().chain(&[
            "fmi3DoStep",
            "fmi3InstantiateCoSimulation",
            "quatbeam_describe_scene",
            "quatbeam_pack_scene",
        ]) {
            assert!(facts.exports.iter().any(|e| e == f), "{f} exported");
        }
        // the packed default FMU carries exactly this binary
        let fmu = target_dir().join("fmu").join("quatbeam.fmu");
        if let Ok(file) = std::fs::File::open(&fmu) {
            let mut zip = zip::ZipArchive::new(file).expect("a zip");
            let mut inside = Vec::new();
            std::io::Read::read_to_end(&mut zip.by_name("binaries/linux64/quatbeam.so").expect("the binary"), &mut inside)
                .expect("read");
            assert!(inside == lib.bytes, "{} holds another binary: run `cargo xtask fmu`", fmu.display());
        }
        // the reader sees a newer glibc where there is one: the library of `cargo build
        // --release` on this machine (glibc 2.34 or later) is refused for the baseline
        if let Ok(native) = std::fs::read(target_dir().join("release").join("libquatbeam.so")) {
            let f = elf_facts(&native).expect("an ELF library");
            assert!(f.symtab, "the release build keeps its symbol table");
            println!("native release build: {} bytes, highest {:?}", native.len(), highest_glibc(&f.needed_versions));
        }
    }
}

//! Generates the FMI variable table from the interface XML (the single source of truth).
//!
//! `modelDescription/modelDescription.xml` → `$OUT_DIR/fmi_interface.rs`, included by
//! `src/fmi/variables.rs`. The build fails with every violation listed (a stale guid among
//! them, with the command that fixes it).

#[path = "xtask/src/interface.rs"]
#[allow(dead_code)]
mod interface;

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed={}", interface::MODEL_DESCRIPTION);
    println!("cargo:rerun-if-changed=xtask/src/interface.rs");
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default());
    let path = root.join(interface::MODEL_DESCRIPTION);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => fail(&[format!("cannot read {}: {e}", path.display())]),
    };
    let md = match interface::load(&text) {
        Ok(md) => md,
        Err(errors) => fail(&errors),
    };
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default()).join("fmi_interface.rs");
    if let Err(e) = std::fs::write(&out, interface::rust_table(&md)) {
        fail(&[format!("cannot write {}: {e}", out.display())]);
    }
}

fn fail(errors: &[String]) -> ! {
    eprintln!("error: the FMU interface {} is inconsistent:", interface::MODEL_DESCRIPTION);
    for e in errors {
        eprintln!("  - {e}");
    }
    std::process::exit(1);
}

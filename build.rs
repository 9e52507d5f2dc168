//! Compiles the default scene's interface into the library.
//!
//! `scenes/cantilever.xml` → (the scene code of `src/scene/`, the same files the library uses
//! at run time) → its `modelDescription.xml` text → checked by `xtask/src/md.rs` → the Rust
//! table `$OUT_DIR/fmi_interface.rs` (`VARIABLES`, `GUID`, `DEFAULT_SCENE`, ...), included by
//! `src/fmi/variables.rs`. The FMU uses that scene when its resources hold no scene file. The
//! build fails with every violation listed.

#[path = "src/scene/format.rs"]
#[allow(dead_code)]
mod format;
#[path = "src/scene/interface.rs"]
#[allow(dead_code)]
mod interface;
#[path = "xtask/src/md.rs"]
#[allow(dead_code)]
mod md;

use std::path::PathBuf;

const DEFAULT_SCENE: &str = "scenes/cantilever.xml";

fn main() {
    for f in [DEFAULT_SCENE, "src/scene/format.rs", "src/scene/interface.rs", "xtask/src/md.rs"] {
        println!("cargo:rerun-if-changed={f}");
    }
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default());
    let path = root.join(DEFAULT_SCENE);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => fail(&[format!("cannot read {}: {e}", path.display())]),
    };
    let iface = match interface::Interface::from_scene_text(&text) {
        Ok(i) => i,
        Err(e) => fail(&[e]),
    };
    let parsed = match md::load(&iface.xml) {
        Ok(m) => m,
        Err(errors) => fail(&errors),
    };
    let mut table = md::rust_table(&parsed);
    table.push_str("/// The default scene file (used when the FMU's resources hold none).\n");
    table.push_str(&format!("pub const DEFAULT_SCENE: &str = include_str!({:?});\n", path.display().to_string()));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default()).join("fmi_interface.rs");
    if let Err(e) = std::fs::write(&out, table) {
        fail(&[format!("cannot write {}: {e}", out.display())]);
    }
}

fn fail(errors: &[String]) -> ! {
    eprintln!("error: the default scene {DEFAULT_SCENE} does not give a consistent FMU interface:");
    for e in errors {
        eprintln!("  - {e}");
    }
    std::process::exit(1);
}

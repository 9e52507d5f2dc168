//! The files a scene refers to (section tables), packed beside `resources/scene.xml` so that
//! the FMU finds them where the scene compiler looks: next to the scene file.

use quatbeam_scene::interface::Interface;
use std::path::Path;

/// `resources/<name>` and the bytes of every file the scene at `path` refers to (plain names
/// in its folder; the compiler has read and checked each already).
pub fn scene_resources(path: &Path, iface: &Interface) -> std::io::Result<Vec<(String, Vec<u8>)>> {
    let dir = path.parent().unwrap_or(Path::new("."));
    iface.scene.files.iter().map(|name| Ok((format!("resources/{name}"), std::fs::read(dir.join(name))?))).collect()
}

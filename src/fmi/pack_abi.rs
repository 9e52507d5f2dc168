//! C exports of the packer ([`super::pack`]) for packers outside Rust: the Python toolkit
//! (`quatbeam_fmu.pack`) loads the same binary it puts into the FMU with ctypes and calls
//! these, so a scene is checked and packed by the code that runs it.
//!
//! Both functions are panic-safe (a caught panic is reported as text) and never write past
//! the buffer they are given; their answers are text a user can act on.
//!
//! # Safety (both exports)
//! Every non-NULL string argument is NUL-terminated; `out` / `message` is NULL or points to
//! `out_len` / `message_len` writable bytes.

use super::pack::{describe, describe_in, pack_file, FmiVersion, PackError};
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// Why an argument of an export is refused (before any packing).
#[derive(Debug)]
enum ArgError {
    Null(&'static str),
    NotUtf8(&'static str),
}

/// What an export answers: the packer's success text or a refusal in words.
enum Answer {
    Done(String),
    Refused(String),
}

impl From<ArgError> for Answer {
    fn from(e: ArgError) -> Answer {
        Answer::Refused(match e {
            ArgError::Null(what) => format!("{what} is NULL"),
            ArgError::NotUtf8(what) => format!("{what} is not UTF-8 text"),
        })
    }
}

impl From<PackError> for Answer {
    fn from(e: PackError) -> Answer {
        Answer::Refused(e.to_string())
    }
}

/// A NUL-terminated UTF-8 argument.
///
/// # Safety
/// `p` is NULL or NUL-terminated.
unsafe fn text<'a>(p: *const c_char, what: &'static str) -> Result<&'a str, ArgError> {
    if p.is_null() {
        return Err(ArgError::Null(what));
    }
    // SAFETY: non-NULL and NUL-terminated by the contract of the exports
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| ArgError::NotUtf8(what))
}

/// The folder of the files a scene refers to: NULL when it refers to none.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn folder<'a>(p: *const c_char) -> Result<Option<&'a Path>, ArgError> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: the contract of the exports
    unsafe { text(p, "scene_dir") }.map(|d| Some(Path::new(d)))
}

/// [`describe`] or, with the scene's folder, [`describe_in`].
fn described(t: &str, dir: Option<&Path>, v: FmiVersion) -> Result<super::pack::Described, PackError> {
    match dir {
        Some(dir) => describe_in(t, dir, v),
        None => describe(t, v),
    }
}

/// Copies `s` into `out` (at most `len - 1` bytes and a NUL; nothing if `out` is NULL or
/// `len` is 0) and returns its full length in bytes.
///
/// # Safety
/// `out` is NULL or points to `len` writable bytes.
unsafe fn give(s: &str, out: *mut c_char, len: usize) -> usize {
    if !out.is_null() && len > 0 {
        let n = s.len().min(len - 1);
        // SAFETY: `out` has `len` > n writable bytes; `s` does not overlap a host buffer
        unsafe {
            std::ptr::copy_nonoverlapping(s.as_ptr(), out.cast::<u8>(), n);
            *out.add(n) = 0;
        }
    }
    s.len()
}

/// Runs `body`, turning a panic into a refusal.
fn guarded(body: impl FnOnce() -> Answer) -> Answer {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or_else(|_| {
        Answer::Refused("internal error in the quatbeam packer (a bug: please report it with the scene file)".into())
    })
}

fn version(major: c_int) -> Result<FmiVersion, PackError> {
    FmiVersion::from_major(major).ok_or(PackError::Version(major))
}

/// Checks the scene text `scene_text` (whose referenced files are in the folder `scene_dir`,
/// or NULL when it refers to none) as [`quatbeam_pack_scene`] does and writes its
/// `modelDescription.xml` for FMI version `fmi_version` (2 or 3) into `out`.
///
/// Returns the length in bytes of the model description (written NUL-terminated if
/// `out_len` exceeds it; call again with a larger buffer otherwise), or, if the scene is
/// refused, minus the length of the message written into `out` instead.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn quatbeam_describe_scene(
    scene_text: *const c_char,
    scene_dir: *const c_char,
    fmi_version: c_int,
    out: *mut c_char,
    out_len: usize,
) -> isize {
    let answer = guarded(|| {
        // SAFETY: the exports' contract
        let (t, dir) = match unsafe { (text(scene_text, "the scene text"), folder(scene_dir)) } {
            (Ok(t), Ok(dir)) => (t, dir),
            (Err(e), _) | (_, Err(e)) => return e.into(),
        };
        match version(fmi_version).and_then(|v| described(t, dir, v)) {
            Ok(d) => Answer::Done(d.model_description),
            Err(e) => e.into(),
        }
    });
    match answer {
        // SAFETY: the exports' contract
        Answer::Done(s) => isize::try_from(unsafe { give(&s, out, out_len) }).unwrap_or(isize::MAX),
        Answer::Refused(s) => -isize::try_from(unsafe { give(&s, out, out_len) }).unwrap_or(isize::MAX),
    }
}

/// Checks the scene text `scene_text` (its referenced files, e.g. section tables, in the
/// folder `scene_dir`, NULL when it refers to none; they are packed into `resources/`; compiles it, checks its start values with the rules
/// and messages of the running FMU) and writes the FMU for FMI version `fmi_version` (2 or 3) to
/// `out_path`: its model description, the binary read from `binary_path`, the scene file and
/// the documentation, byte for byte as `cargo xtask fmu` writes them.
///
/// Returns 0 when the FMU is written (`message` then holds the scene's name), 1 when the
/// scene or an argument is refused or the file cannot be written (`message` says why).
/// `message` is truncated to `message_len - 1` bytes.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn quatbeam_pack_scene(
    scene_text: *const c_char,
    scene_dir: *const c_char,
    binary_path: *const c_char,
    out_path: *const c_char,
    fmi_version: c_int,
    message: *mut c_char,
    message_len: usize,
) -> c_int {
    let answer = guarded(|| {
        // SAFETY: the exports' contract
        let args = unsafe {
            (|| {
                Ok::<_, ArgError>((
                    text(scene_text, "the scene text")?,
                    folder(scene_dir)?,
                    text(binary_path, "binary_path")?,
                    text(out_path, "out_path")?,
                ))
            })()
        };
        let (t, dir, binary, out) = match args {
            Ok(a) => a,
            Err(e) => return e.into(),
        };
        let packed = version(fmi_version).and_then(|v| described(t, dir, v)).and_then(|d| {
            pack_file(&d, Path::new(binary), Path::new(out))?;
            Ok(d.iface.scene.name)
        });
        match packed {
            Ok(name) => Answer::Done(name),
            Err(e) => e.into(),
        }
    });
    match answer {
        Answer::Done(s) => {
            // SAFETY: the exports' contract
            unsafe { give(&s, message, message_len) };
            0
        }
        Answer::Refused(s) => {
            // SAFETY: the exports' contract
            unsafe { give(&s, message, message_len) };
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::binding::DEFAULT_SCENE;
    use std::ffi::CString;

    fn call_describe(text: &str, version: c_int, len: usize) -> (isize, String) {
        let t = CString::new(text).unwrap();
        let mut buf = vec![1 as c_char; len];
        // SAFETY: a NUL-terminated text and a buffer of `len` bytes
        let n = unsafe { quatbeam_describe_scene(t.as_ptr(), std::ptr::null(), version, buf.as_mut_ptr(), len) };
        let s = if len > 0 {
            // SAFETY: `give` NUL-terminates within the buffer
            unsafe { CStr::from_ptr(buf.as_ptr()) }.to_string_lossy().into_owned()
        } else {
            String::new()
        };
        (n, s)
    }

    #[test]
    fn describe_writes_the_model_description_or_says_why_not() {
        let (n, _) = call_describe(DEFAULT_SCENE, 2, 0);
        let (m, md) = call_describe(DEFAULT_SCENE, 2, n as usize + 1);
        assert_eq!((n, md.len()), (m, n as usize));
        assert!(md.contains("fmiVersion=\"2.0\""));
        let (n, short) = call_describe(DEFAULT_SCENE, 2, 10);
        assert!(n > 10 && short.len() == 9, "{n} {short}");
        let (n, why) = call_describe(&DEFAULT_SCENE.replacen("order=\"2\"", "order=\"7\"", 1), 2, 4096);
        assert!(n < 0 && why.len() == (-n) as usize && why.contains("order = 7"), "{n} {why}");
        let (n, why) = call_describe(DEFAULT_SCENE, 4, 4096);
        assert!(n < 0 && why.starts_with("FMI version 4 cannot be packed"), "{why}");
        let (n, md3) = call_describe(DEFAULT_SCENE, 3, 1 << 17);
        assert!(n > 0 && md3.contains("fmiVersion=\"3.0\""), "{n}");
        // SAFETY: NULL is allowed and refused
        let n = unsafe { quatbeam_describe_scene(std::ptr::null(), std::ptr::null(), 2, std::ptr::null_mut(), 0) };
        assert_eq!(n, -("the scene text is NULL".len() as isize));
    }

    #[test]
    fn pack_writes_the_fmu_of_the_library_packer() {
        let dir = std::env::temp_dir().join(format!("quatbeam-pack-abi-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let binary = dir.join("binary.so");
        std::fs::write(&binary, b"not a real binary").unwrap();
        let out = dir.join("cantilever.fmu");
        let c = |s: &str| CString::new(s).unwrap();
        let (t, b, o) = (c(DEFAULT_SCENE), c(binary.to_str().unwrap()), c(out.to_str().unwrap()));
        let mut msg = vec![0 as c_char; 256];
        // SAFETY: NUL-terminated texts and a buffer of 256 bytes
        let before = crate::fmi::pack::generation_date().unwrap();
        let rc =
            unsafe { quatbeam_pack_scene(t.as_ptr(), std::ptr::null(), b.as_ptr(), o.as_ptr(), 2, msg.as_mut_ptr(), msg.len()) };
        let after = crate::fmi::pack::generation_date().unwrap();
        // SAFETY: NUL-terminated by `give`
        let said = unsafe { CStr::from_ptr(msg.as_ptr()) }.to_string_lossy().into_owned();
        assert_eq!((rc, said.as_str()), (0, "cantilever"));
        let d = describe(DEFAULT_SCENE, FmiVersion::Fmi2).unwrap();
        // the FMU is dated when it is packed: the second before or after the call
        let written = std::fs::read(&out).unwrap();
        let dated = |date: &str| crate::fmi::pack::fmu_bytes(&d, b"not a real binary", date).unwrap();
        assert!(written == dated(&before) || written == dated(&after));
        let missing = c(dir.join("missing.so").to_str().unwrap());
        // SAFETY: as above
        let rc = unsafe {
            quatbeam_pack_scene(t.as_ptr(), std::ptr::null(), missing.as_ptr(), o.as_ptr(), 2, msg.as_mut_ptr(), msg.len())
        };
        // SAFETY: as above
        let said = unsafe { CStr::from_ptr(msg.as_ptr()) }.to_string_lossy().into_owned();
        assert!(rc == 1 && said.starts_with("cannot read") && said.contains("missing.so"), "{said}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

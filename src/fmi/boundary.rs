//! What every FMI front end needs at its C boundary, whatever its version: host pointers made
//! into references and slices with the checks the standards imply, the panic guard, and the
//! `resourceLocation` / `resourcePath` of an FMU as a path.
//!
//! Every raw pointer from a host becomes a reference or slice here and only here, with the
//! null and length checks (`nvr == 0` with NULL arrays is legal).

use super::failure::Failure;
use super::phase::Phase;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// What can be wrong with a pointer argument.
#[derive(Debug)]
pub struct PointerError {
    pub argument: &'static str,
    pub problem: &'static str,
}

impl std::fmt::Display for PointerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "argument {} {}", self.argument, self.problem)
    }
}

const NULL: &str = "is NULL";

/// A host array of `n` elements as a slice; NULL is accepted only for `n == 0`.
///
/// # Safety
/// If non-null, `ptr` must point to `n` initialised elements valid for the call.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, argument: &'static str) -> Result<&'a [T], PointerError> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(PointerError { argument, problem: NULL });
    }
    if !ptr.is_aligned() {
        return Err(PointerError { argument, problem: "is not aligned" });
    }
    // SAFETY: non-null, aligned, and the caller guarantees n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A host output array of `n` elements as a mutable slice; NULL only for `n == 0`.
///
/// # Safety
/// If non-null, `ptr` must point to `n` writable elements valid for the call, not aliased.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, argument: &'static str) -> Result<&'a mut [T], PointerError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(PointerError { argument, problem: NULL });
    }
    if !ptr.is_aligned() {
        return Err(PointerError { argument, problem: "is not aligned" });
    }
    // SAFETY: non-null, aligned, and the caller guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A single output argument.
///
/// # Safety
/// If non-null, `ptr` must be valid for writes of one `T`.
pub unsafe fn out<'a, T>(ptr: *mut T, argument: &'static str) -> Result<&'a mut T, PointerError> {
    if ptr.is_null() {
        return Err(PointerError { argument, problem: NULL });
    }
    if !ptr.is_aligned() {
        return Err(PointerError { argument, problem: "is not aligned" });
    }
    // SAFETY: checked non-null and aligned; validity is the caller's contract.
    Ok(unsafe { &mut *ptr })
}

/// A NUL-terminated host string (lossy UTF-8).
///
/// # Safety
/// If non-null, `ptr` must point to a NUL-terminated string valid for the call.
pub unsafe fn string(ptr: *const c_char, argument: &'static str) -> Result<String, PointerError> {
    if ptr.is_null() {
        return Err(PointerError { argument, problem: NULL });
    }
    // SAFETY: non-null, NUL-terminated by the caller's contract.
    Ok(unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned())
}

/// The words of a caught panic's payload.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_owned())
}

/// How a guarded call ended.
pub enum Guarded<S> {
    Done(S),
    Refused(Failure),
    /// A caught panic (its words); the instance's phase is [`Phase::Error`] now.
    Panicked(String),
}

/// The panic boundary of every instance-bound export: `allowed` (the function's mask of the
/// version's state machine, in the instance's current phase) first, then `body`, both inside
/// `catch_unwind`; a panic puts the instance into [`Phase::Error`] through `phase`.
pub fn guard<I, S>(
    inst: &mut I,
    phase: fn(&mut I) -> &mut Phase,
    allowed: impl FnOnce(Phase) -> bool,
    body: impl FnOnce(&mut I) -> Result<S, Failure>,
) -> Guarded<S> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if !allowed(*phase(inst)) {
            return Err(Failure::IllegalCall);
        }
        body(inst)
    }));
    match result {
        Ok(Ok(s)) => Guarded::Done(s),
        Ok(Err(failure)) => Guarded::Refused(failure),
        Err(payload) => {
            *phase(inst) = Phase::Error;
            Guarded::Panicked(panic_message(payload.as_ref()))
        }
    }
}

/// The file-system path of a `resourceLocation` URI (`file:///p`, `file:/p`,
/// `file://localhost/p`, or a plain path — FMI 3's `resourcePath`; percent-escapes decoded).
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = if let Some(r) = uri.strip_prefix("file://") {
        let r = r.strip_prefix("localhost").unwrap_or(r);
        if r.starts_with('/') {
            r
        } else {
            return None;
        }
    } else if let Some(r) = uri.strip_prefix("file:") {
        r
    } else if uri.contains("://") {
        return None;
    } else {
        uri
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            // A '%' must start a complete two-digit escape.
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(out).ok()?;
    (!path.is_empty()).then(|| PathBuf::from(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations() {
        assert_eq!(resource_path("file:///tmp/x%20y/resources"), Some(PathBuf::from("/tmp/x y/resources")));
        assert_eq!(resource_path("file:/tmp/r"), Some(PathBuf::from("/tmp/r")));
        assert_eq!(resource_path("file://localhost/tmp/r"), Some(PathBuf::from("/tmp/r")));
        assert_eq!(resource_path("/tmp/r"), Some(PathBuf::from("/tmp/r")));
        assert_eq!(resource_path("http://example/r"), None);
        assert_eq!(resource_path("file:///bad%zz"), None);
        assert_eq!(resource_path("file:///trunc%2"), None);
    }
}

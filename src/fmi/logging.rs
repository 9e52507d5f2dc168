//! The part of a host logger every front end shares: which categories are on, and the text
//! rules of a message (cut to a length, a host's input echoed short, no interior NUL). Each
//! front end calls its version's callback (FMI 2: a C variadic with the format `"%s"`;
//! FMI 3: a plain function of the message).
//!
//! Status categories (`logStatusWarning|Discard|Error|Fatal`) are on from instantiation, so
//! a refused call always says why; the debug categories (`logCalls`, `logSolver`) follow
//! `loggingOn` and SetDebugLogging.

use super::LOG_CATEGORIES;
use std::ffi::{c_void, CString};

/// SetDebugLogging named a category the FMU does not declare.
#[derive(Debug)]
pub struct UnknownCategory(pub String);

impl std::fmt::Display for UnknownCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let declared: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
        write!(f, "unknown log category \"{}\"; declared: {}", echo(&self.0), declared.join(", "))
    }
}

impl std::error::Error for UnknownCategory {}

/// One flag per entry of [`LOG_CATEGORIES`].
#[derive(Clone, Debug)]
pub struct Categories {
    enabled: Vec<bool>,
}

fn is_status_category(name: &str) -> bool {
    name.starts_with("logStatus")
}

impl Categories {
    pub fn new(logging_on: bool) -> Categories {
        Categories { enabled: LOG_CATEGORIES.iter().map(|(c, _)| is_status_category(c) || logging_on).collect() }
    }

    /// SetDebugLogging: no categories = all of them; `logAll` = all of them.
    pub fn set(&mut self, on: bool, categories: &[String]) -> Result<(), UnknownCategory> {
        if categories.is_empty() || categories.iter().any(|c| c == "logAll") {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(k, _)| k == c) {
                Some(i) => idx.push(i),
                None => return Err(UnknownCategory(c.clone())),
            }
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }

    pub fn enabled(&self, category: &str) -> bool {
        LOG_CATEGORIES.iter().position(|(k, _)| *k == category).is_some_and(|i| self.enabled[i])
    }
}

/// The category of a message of status `code` (0 OK, 1 Warning, 2 Discard, 3 Error, 4
/// Fatal: the same numbers in FMI 2 and 3).
pub fn status_category(code: i32) -> &'static str {
    match code {
        1 => "logStatusWarning",
        2 => "logStatusDiscard",
        3 => "logStatusError",
        4 => "logStatusFatal",
        _ => "logCalls",
    }
}

/// The host's environment pointer: opaque, only handed back to the logger.
pub struct Environment(pub *mut c_void);

// SAFETY: the pointer is never dereferenced by the FMU, only passed back to the host's
// logger on whatever thread the host calls us from (FMI hosts that step an instance from
// worker threads serialise the calls on that instance).
unsafe impl Send for Environment {}

/// Characters of a host's input echoed in a message.
pub const ECHO_CHARS: usize = 200;
/// Characters of a whole message (a longer one is cut: the echo of a long input somewhere).
pub const MESSAGE_CHARS: usize = 4000;

/// `s` cut to `max` characters, with "… (N characters)" if it was longer.
pub fn shorten(s: &str, max: usize) -> std::borrow::Cow<'_, str> {
    match s.char_indices().nth(max) {
        None => s.into(),
        Some((cut, _)) => format!("{}… ({} characters)", &s[..cut], s.chars().count()).into(),
    }
}

/// A host's input as echoed in a message: at most [`ECHO_CHARS`] characters of it.
pub fn echo(s: &str) -> std::borrow::Cow<'_, str> {
    shorten(s, ECHO_CHARS)
}

/// A CString of `s` with interior NULs replaced, so a message is never lost.
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// The message text as handed to a host: cut to [`MESSAGE_CHARS`], no interior NUL.
pub fn message_text(message: &str) -> CString {
    c_string(&shorten(message, MESSAGE_CHARS))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_input_is_shortened_in_messages() {
        assert_eq!(echo("abc"), "abc");
        let long = "é".repeat(ECHO_CHARS + 5);
        let e = echo(&long);
        assert!(e.starts_with(&"é".repeat(ECHO_CHARS)));
        assert!(e.ends_with(&format!("… ({} characters)", ECHO_CHARS + 5)), "{e}");
        assert_eq!(shorten(&long, MESSAGE_CHARS), long);
    }
}

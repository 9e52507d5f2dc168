//! The host's FMI 3 logger (`fmi3LogMessageCallback`: environment, status, category,
//! message; no format string, no instance name); categories and text rules are the
//! version-neutral ones of [`crate::fmi::logging`].

use super::ffi::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};
use crate::fmi::logging::{c_string, message_text, status_category, Categories, Environment, UnknownCategory};

/// The host side of an instance: its log callback and environment pointer.
pub struct Logger {
    callback: fmi3LogMessageCallback,
    environment: Environment,
    categories: Categories,
}

impl Logger {
    pub fn new(callback: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment, logging_on: bool) -> Self {
        Logger { callback, environment: Environment(environment), categories: Categories::new(logging_on) }
    }

    /// fmi3SetDebugLogging: no categories = all of them; `logAll` = all of them.
    pub fn set_categories(&mut self, on: bool, categories: &[String]) -> Result<(), UnknownCategory> {
        self.categories.set(on, categories)
    }

    pub fn enabled(&self, category: &str) -> bool {
        self.categories.enabled(category)
    }

    /// Logs `message` under the category that belongs to `status`.
    pub fn status(&self, status: fmi3Status, message: &str) {
        self.log(status, status_category(status as i32), message);
    }

    /// Logs `message` if `category` is enabled.
    pub fn log(&self, status: fmi3Status, category: &str, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else { return };
        let category = c_string(category);
        let message = message_text(message);
        // SAFETY: the host gave this callback for this instance; both strings are valid,
        // NUL-terminated CStrings that outlive the call.
        unsafe { callback(self.environment.0, status, category.as_ptr(), message.as_ptr()) }
    }
}

//! The host's FMI 2 logger, called with the format `"%s"` so a `%` in a message is harmless;
//! the categories and the text rules are the version-neutral ones of
//! [`crate::fmi::logging`].

use super::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use crate::fmi::logging::{c_string, message_text, status_category, Categories, Environment, UnknownCategory};
use std::ffi::CString;

/// The host side of an instance: logger, its environment pointer, the instance name.
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: Environment,
    instance_name: CString,
    categories: Categories,
}

impl Logger {
    pub fn new(callback: fmi2CallbackLogger, environment: fmi2ComponentEnvironment, name: &str, logging_on: bool) -> Self {
        Logger {
            callback,
            environment: Environment(environment),
            instance_name: c_string(name),
            categories: Categories::new(logging_on),
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: no categories = all of them; `logAll` = all of them.
    pub fn set_categories(&mut self, on: bool, categories: &[String]) -> Result<(), UnknownCategory> {
        self.categories.set(on, categories)
    }

    pub fn enabled(&self, category: &str) -> bool {
        self.categories.enabled(category)
    }

    /// Logs `message` under the category that belongs to `status`.
    pub fn status(&self, status: fmi2Status, message: &str) {
        self.log(status, status_category(status as i32), message);
    }

    /// Logs `message` if `category` is enabled.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else { return };
        let category = c_string(category);
        let message = message_text(message);
        // SAFETY: the host gave this logger for this instance; every string is a valid,
        // NUL-terminated CString that outlives the call, and the format is "%s" with exactly
        // one string argument.
        unsafe {
            callback(
                self.environment.0,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

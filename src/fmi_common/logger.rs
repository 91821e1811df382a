//! Messages to the host through its logger callback, with the instance name and a category:
//! the FMI 2.0 callback (printf-style, with the instance name) or the FMI 3.0 one (plain
//! message; the host knows the instance by its environment pointer).

#![allow(non_camel_case_types)]

use super::status::Status;
use std::ffi::{c_void, CString};
use std::os::raw::{c_char, c_int};

/// FMI 2.0's logger. The message is a printf format; we always pass "%s" and the text as the
/// single argument, so that a '%' in a message can never be misread.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...),
>;

/// FMI 3.0's `fmi3LogMessageCallback` (environment, status, category, message).
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// The host's callback, of either standard.
#[derive(Clone, Copy)]
pub enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

impl Sink {
    fn is_none(self) -> bool {
        match self {
            Sink::Fmi2(c) => c.is_none(),
            Sink::Fmi3(c) => c.is_none(),
        }
    }
}

/// Log categories every model description declares, in this order.
pub const CATEGORIES: [&str; 5] = [
    "logEvents",
    "logStatusWarning",
    "logStatusError",
    "logStatusFatal",
    "logCalls",
];
pub const EVENTS: usize = 0;
pub const WARNING: usize = 1;
pub const ERROR: usize = 2;
pub const FATAL: usize = 3;
pub const CALLS: usize = 4;

/// Sends messages to the host. Errors and fatal errors are always sent (a user must learn why a
/// call failed); the other categories only while debug logging is on for them.
pub struct Logger {
    callback: Sink,
    environment: *mut c_void,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

// SAFETY: the environment pointer is opaque to us; it is only handed back to the host's logger,
// which the standard requires to be callable from whatever thread uses the instance.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self::with_sink(Sink::Fmi2(callback), environment, instance_name, logging_on)
    }

    pub fn with_sink(
        callback: Sink,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let name = CString::new(instance_name.replace('\0', "")).unwrap_or_default();
        Logger {
            callback,
            environment,
            instance_name: name,
            enabled: [logging_on; CATEGORIES.len()],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    pub fn is_enabled(&self, category: usize) -> bool {
        category == ERROR || category == FATAL || self.enabled[category]
    }

    /// fmi2SetDebugLogging: `categories` empty means all of them. Switching on a list means
    /// exactly those categories (FMI 2.0: "only the listed categories shall be output");
    /// switching off a list switches off those and leaves the others.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let mut indices = Vec::new();
        for c in categories {
            match CATEGORIES.iter().position(|k| k == c) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "unknown log category \"{c}\"; the categories are {}",
                        CATEGORIES.join(", ")
                    ))
                }
            }
        }
        if indices.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
        } else {
            if on {
                self.enabled = [false; CATEGORIES.len()];
            }
            for i in indices {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    pub fn log(&self, status: Status, category: usize, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        if self.callback.is_none() {
            // No logger callback: errors must still reach someone.
            if status >= Status::Error {
                eprintln!(
                    "[{}] {}: {message}",
                    self.instance_name(),
                    CATEGORIES[category]
                );
            }
            return;
        }
        let category = CString::new(CATEGORIES[category]).unwrap_or_default();
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        match self.callback {
            // SAFETY: the host gave us this callback for this purpose; every pointer passed is
            // a valid NUL-terminated string that outlives the call, and the format "%s"
            // consumes exactly the one vararg we pass.
            Sink::Fmi2(Some(callback)) => unsafe {
                callback(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status.c(),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                );
            },
            // SAFETY: as above; the FMI 3.0 callback takes the message itself, no format.
            Sink::Fmi3(Some(callback)) => unsafe {
                callback(
                    self.environment,
                    status.c(),
                    category.as_ptr(),
                    message.as_ptr(),
                );
            },
            Sink::Fmi2(None) | Sink::Fmi3(None) => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, ERROR, message);
    }

    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, WARNING, message);
    }
}

//! Log categories and the bridge to the master's logger callback.

use super::sys as fmi2;
use std::ffi::{c_char, CString};

/// A log category of the model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LogCategory {
    /// Name as declared in `<LogCategories>` and passed to fmi2SetDebugLogging.
    pub name: &'static str,
    /// What the category logs.
    pub description: &'static str,
    /// Whether it logs when the master has not called fmi2SetDebugLogging.
    pub on_by_default: bool,
}

/// Steps that could not be completed (fmi2Discard).
pub const DISCARD: usize = 0;
/// Errors (fmi2Error): bad values, illegal call sequences.
pub const ERROR: usize = 1;
/// Fatal errors (fmi2Fatal): an internal failure.
pub const FATAL: usize = 2;
/// A trace of every fmi2 call (debug logging).
pub const CALLS: usize = 3;

/// The log categories every FMU of this crate declares; the constants above index it.
pub const LOG_CATEGORIES: [LogCategory; 4] = [
    LogCategory {
        name: "logStatusDiscard",
        description: "Steps that could not be completed (fmi2Discard)",
        on_by_default: true,
    },
    LogCategory {
        name: "logStatusError",
        description: "Errors: refused values, illegal call sequences, failed checks",
        on_by_default: true,
    },
    LogCategory {
        name: "logStatusFatal",
        description: "Fatal errors: an internal failure of the FMU",
        on_by_default: true,
    },
    LogCategory {
        name: "logCalls",
        description: "Debug trace of every fmi2 function call",
        on_by_default: false,
    },
];

/// The master's logger callback (`fmi2CallbackLogger` without its NULL case).
pub type Callback = unsafe extern "C" fn(
    fmi2::fmi2ComponentEnvironment,
    fmi2::fmi2String,
    fmi2::fmi2Status,
    fmi2::fmi2String,
    fmi2::fmi2String,
    ...
);

/// The master's logger callback, with the instance name it is called with.
#[derive(Debug)]
pub struct Logger {
    callback: Callback,
    environment: fmi2::fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LOG_CATEGORIES.len()],
}

/// Which categories the logger calls, and the status each category reports.
const STATUS_OF_CATEGORY: [fmi2::fmi2Status; LOG_CATEGORIES.len()] = [
    fmi2::fmi2Status_fmi2Discard,
    fmi2::fmi2Status_fmi2Error,
    fmi2::fmi2Status_fmi2Fatal,
    fmi2::fmi2Status_fmi2OK,
];

/// A category name passed to fmi2SetDebugLogging that is not declared.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

impl Logger {
    /// A logger that calls `callback` with `environment` and `instance_name`; debug
    /// categories follow `logging_on`.
    pub fn new(
        callback: Callback,
        environment: fmi2::fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut logger = Self {
            callback,
            environment,
            instance_name: c_string(instance_name),
            enabled: [false; LOG_CATEGORIES.len()],
        };
        logger.reset(logging_on);
        logger
    }

    /// Back to the defaults: status categories on, debug categories as `logging_on`.
    pub fn reset(&mut self, logging_on: bool) {
        for (on, c) in self.enabled.iter_mut().zip(LOG_CATEGORIES) {
            *on = c.on_by_default || logging_on;
        }
    }

    /// fmi2SetDebugLogging: switch the named categories (all when `names` is empty).
    pub fn set_categories(&mut self, on: bool, names: &[String]) -> Result<(), UnknownCategory> {
        if let Some(bad) = names
            .iter()
            .find(|n| !LOG_CATEGORIES.iter().any(|c| c.name == n.as_str()))
        {
            return Err(UnknownCategory(bad.clone()));
        }
        for (enabled, c) in self.enabled.iter_mut().zip(LOG_CATEGORIES) {
            if names.is_empty() || names.iter().any(|n| n == c.name) {
                *enabled = on;
            }
        }
        Ok(())
    }

    /// Whether `category` (an index into [`LOG_CATEGORIES`]) is logged.
    pub fn is_enabled(&self, category: usize) -> bool {
        self.enabled[category]
    }

    /// Send `message` to the master under `category`, if that category is on.
    pub fn log(&self, category: usize, message: &str) {
        if !self.enabled[category] {
            return;
        }
        let category_name = c_string(LOG_CATEGORIES[category].name);
        let message = c_string(message);
        // SAFETY: `callback` is the logger the master passed to fmi2Instantiate, which the
        // standard requires to stay valid for the instance's lifetime. Every string is a
        // NUL-terminated CString that outlives the call, and the message goes through a
        // "%s" format so that a '%' in it is never read as a conversion.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                STATUS_OF_CATEGORY[category],
                category_name.as_ptr(),
                c"%s".as_ptr() as *const c_char,
                message.as_ptr(),
            );
        }
    }
}

/// A CString of `text`, with interior NUL bytes replaced so nothing is lost silently.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

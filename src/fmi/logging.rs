//! Log categories, which of them are on, and the bridge to the master's logger callback
//! (a [`Sink`] of the API layer: FMI 2.0 and 3.0 callbacks differ).

use super::instance::Status;
use std::ffi::{CStr, CString};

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
/// Model Exchange events the importer must know of: a request to end the simulation.
pub const EVENTS: usize = 4;

/// The log categories every FMU of this crate declares; the constants above index it.
pub const LOG_CATEGORIES: [LogCategory; 5] = [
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
    LogCategory {
        name: "logEvents",
        description: "Model Exchange: why the FMU asks to end the simulation (terminateSimulation)",
        on_by_default: true,
    },
];

/// The master's logger callback as an API layer calls it.
pub trait Sink: std::fmt::Debug {
    /// Hand `message`, logged under `category` with `status`, to the master.
    fn emit(&self, status: Status, category: &CStr, message: &CStr);
}

/// The master's logger, and which categories it is called for.
#[derive(Debug)]
pub struct Logger {
    sink: Box<dyn Sink>,
    enabled: [bool; LOG_CATEGORIES.len()],
    status_by_default: bool,
}

/// Which categories are on before SetDebugLogging.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Defaults {
    /// FMI 2.0: the status categories (Discard, Error, Fatal) always, the debug ones as
    /// `loggingOn` says.
    StatusAlways,
    /// FMI 3.0: with `loggingOn = false` no logging at all; the logMessage callback is
    /// not called.
    AsLoggingOn,
}

/// The status each category reports.
const STATUS_OF_CATEGORY: [Status; LOG_CATEGORIES.len()] = [
    Status::Discard,
    Status::Error,
    Status::Fatal,
    Status::Ok,
    Status::Ok,
];

/// A category name passed to fmi2/fmi3SetDebugLogging that is not declared.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

impl Logger {
    /// A logger that sends to `sink`, its categories on as `defaults` and `logging_on` say.
    pub fn new(sink: Box<dyn Sink>, logging_on: bool, defaults: Defaults) -> Self {
        let mut logger = Self {
            sink,
            enabled: [false; LOG_CATEGORIES.len()],
            status_by_default: defaults == Defaults::StatusAlways,
        };
        logger.reset(logging_on);
        logger
    }

    /// Back to the defaults (of the API's [`Defaults`]) for `logging_on`.
    pub fn reset(&mut self, logging_on: bool) {
        for (on, c) in self.enabled.iter_mut().zip(LOG_CATEGORIES) {
            *on = (c.on_by_default && self.status_by_default) || logging_on;
        }
    }

    /// fmi2/fmi3SetDebugLogging: switch the named categories (all when `names` is empty).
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
        self.sink.emit(
            STATUS_OF_CATEGORY[category],
            &category_name,
            &c_string(message),
        );
    }
}

/// A CString of `text`, with interior NUL bytes replaced so nothing is lost silently.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

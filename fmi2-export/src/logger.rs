//! Messages to the host's logger: always with an instance name and a category, the text
//! passed as the argument of a "%s" format, never as the format itself (FMI 2.0), or as the
//! message of FMI 3.0's non-variadic fmi3LogMessageCallback. The logger is shared by both
//! versions' layers (fmi3-export builds on this crate), so a model logs the same way in both.

use std::ffi::{CStr, CString, c_char, c_int, c_void};

use crate::callbacks::{call_log_message, call_logger};
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// Log categories, declared in every modelDescription.xml: one for events (OK-level
/// messages) and one per failing status. A model says what each carries ([`crate::Info`]).
pub const CATEGORIES: [&str; 5] =
    ["logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal"];

/// The category index of a status.
fn category(status: fmi2Status) -> usize {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => 0,
        fmi2Status::fmi2Warning => 1,
        fmi2Status::fmi2Discard => 2,
        fmi2Status::fmi2Error => 3,
        fmi2Status::fmi2Fatal => 4,
    }
}

/// FMI 3.0's fmi3LogMessageCallback: (instanceEnvironment, status, category, message), the
/// status as the C enum's int.
pub type LogMessageCallback = Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// Which host callback a logger calls.
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(LogMessageCallback),
}

impl Sink {
    fn is_none(self) -> bool {
        match self {
            Sink::Fmi2(c) => c.is_none(),
            Sink::Fmi3(c) => c.is_none(),
        }
    }
}

/// The host's logger, copied out of fmi2CallbackFunctions (or fmi3InstantiateCoSimulation's
/// arguments) at instantiation.
pub struct Logger {
    callback: Sink,
    environment: fmi2ComponentEnvironment,
    instance: CString,
    /// Debug logging on, per category. Warnings and errors are always reported.
    enabled: [bool; CATEGORIES.len()],
    category_names: [CString; CATEGORIES.len()],
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance: &CStr,
        debug: bool,
    ) -> Self {
        Self::with_sink(Sink::Fmi2(callback), environment, instance, debug)
    }

    /// A logger calling FMI 3.0's fmi3LogMessageCallback.
    pub fn fmi3(callback: LogMessageCallback, environment: *mut c_void, instance: &CStr, debug: bool) -> Self {
        Self::with_sink(Sink::Fmi3(callback), environment, instance, debug)
    }

    fn with_sink(callback: Sink, environment: fmi2ComponentEnvironment, instance: &CStr, debug: bool) -> Self {
        Self {
            callback,
            environment,
            instance: instance.to_owned(),
            enabled: [debug; CATEGORIES.len()],
            category_names: CATEGORIES.map(|name| CString::new(name).expect("category names have no NUL")),
        }
    }

    /// A logger that drops everything (for instances made without FFI).
    pub fn silent(instance: &str) -> Self {
        let name = CString::new(instance.replace('\0', " ")).unwrap_or_default();
        Self::new(None, std::ptr::null_mut(), &name, false)
    }

    pub fn instance_name(&self) -> &CStr {
        &self.instance
    }

    /// fmi2SetDebugLogging: `categories` empty sets all of them.
    pub fn set_debug(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
            return Ok(());
        }
        for c in categories {
            let i = CATEGORIES
                .iter()
                .position(|name| name == c)
                .ok_or_else(|| format!("unknown log category {c:?}; known: {}", CATEGORIES.join(", ")))?;
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Reports `message` with `status`; OK-level messages only when their category is on.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let cat = category(status);
        if status == fmi2Status::fmi2OK && !self.enabled[cat] {
            return;
        }
        if self.callback.is_none() {
            return;
        }
        let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let category = &self.category_names[cat];
        match self.callback {
            Sink::Fmi2(c) => call_logger(c, self.environment, &self.instance, status, category, &text),
            Sink::Fmi3(c) => call_log_message(c, self.environment, status, category, &text),
        }
    }

    pub fn event(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, message);
    }

    /// Is any debug logging on? (Lets callers skip formatting.)
    pub fn events_on(&self) -> bool {
        self.enabled[0] && !self.callback.is_none()
    }
}

//! Calls into the host: its logger, FMI 2.0's variadic one or FMI 3.0's
//! fmi3LogMessageCallback. Apart from [`crate::ffi`], the layer's only unsafe code.

use std::ffi::{CStr, c_int};

use crate::logger::LogMessageCallback;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// Calls the host's logger with "%s" and the text as its argument.
pub(crate) fn call_logger(
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance: &CStr,
    status: fmi2Status,
    category: &CStr,
    text: &CStr,
) {
    let Some(callback) = callback else { return };
    // SAFETY: the host's own logger with its own environment; every string is NUL-terminated
    // and outlives the call; "%s" makes the message plain data, never a format.
    unsafe { callback(environment, instance.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), text.as_ptr()) }
}

/// Calls FMI 3.0's logger (not variadic, no instance name): the text is plain data.
pub(crate) fn call_log_message(
    callback: LogMessageCallback,
    environment: fmi2ComponentEnvironment,
    status: fmi2Status,
    category: &CStr,
    text: &CStr,
) {
    let Some(callback) = callback else { return };
    // SAFETY: the host's own logger with its own environment; both strings are NUL-terminated
    // and outlive the call; fmi3Status has fmi2Status's values for OK … Fatal.
    unsafe { callback(environment, status as c_int, category.as_ptr(), text.as_ptr()) }
}

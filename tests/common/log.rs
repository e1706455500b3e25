//! The logger an importer gives `fmi2Instantiate`, recording every call per instance. Shared by
//! the importer tests (`tests/common`) and the library's own fault-injection test
//! (`src/fmi/fault_tests.rs`, through `#[path]`), so there is one copy.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

use fmi_sys::fmi2::*;

/// One logger call: status, category, the format string, the message argument.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub message: String,
}

/// Logger calls of one instance (the `componentEnvironment`).
#[derive(Default)]
pub struct Log(pub Mutex<Vec<LogLine>>);

impl Log {
    pub fn lines(&self) -> Vec<LogLine> {
        self.0.lock().unwrap().clone()
    }
    pub fn has(&self, needle: &str) -> bool {
        self.lines().iter().any(|l| l.message.contains(needle))
    }
    pub fn clear(&self) {
        self.0.lock().unwrap().clear();
    }
}

/// The FMU calls the logger as `logger(env, name, status, category, "%s", message)`. On the
/// x86-64 and AArch64 Linux ABIs a variadic call with six pointer-sized arguments passes them
/// exactly like this non-variadic function receives them, so the test sees the format string
/// and its one argument separately (and can check that the format is "%s").
unsafe extern "C" fn record_log(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let s = |p| unsafe { text(p) };
    let log = unsafe { &*(env as *const Log) };
    let format = s(format);
    let message = if format == "%s" {
        s(message)
    } else {
        format.clone()
    };
    log.0.lock().unwrap().push(LogLine {
        status,
        category: s(category),
        format,
        message,
    });
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    callbacks_with(record_log, log as *const Log as *mut c_void)
}

/// A logger called as the FMU calls it: `(env, name, status, category, "%s", message)`.
pub type Logger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// The callbacks with `logger` (see [`record_log`] for why a six-argument function will do) and
/// the environment `env`.
pub fn callbacks_with(logger: Logger, env: *mut c_void) -> fmi2CallbackFunctions {
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    fmi2CallbackFunctions {
        // SAFETY: see record_log.
        logger: Some(unsafe { std::mem::transmute::<Logger, Variadic>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env,
    }
}

/// The FMI 3 `logMessage` callback (no format string: the message itself), recording into the
/// [`Log`] passed as `instanceEnvironment`; the format is recorded as "" .
pub unsafe extern "C" fn record_log3(
    env: fmi_sys::fmi3::fmi3InstanceEnvironment,
    status: fmi_sys::fmi3::fmi3Status,
    category: fmi_sys::fmi3::fmi3String,
    message: fmi_sys::fmi3::fmi3String,
) {
    let log = unsafe { &*(env as *const Log) };
    log.0.lock().unwrap().push(LogLine {
        status,
        category: unsafe { text(category) },
        format: String::new(),
        message: unsafe { text(message) },
    });
}

/// A C string argument of a logger call as text ("<NULL>" for NULL).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_string()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

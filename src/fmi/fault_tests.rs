//! Fault injection (test builds only, never in the shipped library): a panic inside `fmi2DoStep`
//! is caught by the guard, reported as `fmi2Error` with a log line, and the instance is then
//! refused until it is reset. The exported C functions are called directly, as an importer would.

use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use fmi_sys::fmi2::*;

use super::export::*;
use super::model_description::guid;

thread_local! {
    /// While set, `Instance::do_step` panics (see [`inject_panic`]).
    static PANIC_IN_DO_STEP: Cell<bool> = const { Cell::new(false) };
}

/// Called at the start of `Instance::do_step` in test builds.
pub fn inject_panic() {
    if PANIC_IN_DO_STEP.with(Cell::get) {
        panic!("injected panic (fault_tests)");
    }
}

/// (status, category, message) of every logger call.
type Lines = Mutex<Vec<(fmi2Status, String, String)>>;

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    _format: fmi2String,
    message: *const c_char,
) {
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let lines = unsafe { &*(env as *const Lines) };
    lines
        .lock()
        .unwrap()
        .push((status, s(category), s(message)));
}

fn callbacks(lines: &Lines) -> fmi2CallbackFunctions {
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    let f: unsafe extern "C" fn(_, _, _, _, _, _) = record;
    fmi2CallbackFunctions {
        // SAFETY: the FMU always calls the logger with "%s" and one string argument, which the
        // x86-64 and AArch64 Linux ABIs pass to this six-argument function unchanged.
        logger: Some(unsafe {
            std::mem::transmute::<unsafe extern "C" fn(_, _, _, _, _, _), Variadic>(f)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: lines as *const Lines as *mut c_void,
    }
}

#[test]
fn a_panic_in_do_step_is_an_error_with_a_log_line_and_the_instance_is_then_refused() {
    let lines = Lines::default();
    let cb = callbacks(&lines);
    let (name, g) = (
        CString::new("panic").unwrap(),
        CString::new(guid()).unwrap(),
    );
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2Status_fmi2OK);
    }
    PANIC_IN_DO_STEP.with(|p| p.set(true));
    let status = unsafe { fmi2DoStep(c, 1e-4, 1e-4, 1) };
    PANIC_IN_DO_STEP.with(|p| p.set(false));
    assert_eq!(status, fmi2Status_fmi2Error);
    let logged = lines.lock().unwrap().clone();
    assert!(
        logged.iter().any(|(s, cat, m)| *s == fmi2Status_fmi2Error
            && cat == "logStatusError"
            && m.contains("fmi2DoStep")
            && m.contains("panic caught")
            && m.contains("injected panic")),
        "{logged:?}"
    );
    // The instance is in the error state: a further step is refused (and says why), and with
    // the panic switched off it still does not run.
    lines.lock().unwrap().clear();
    assert_eq!(
        unsafe { fmi2DoStep(c, 1e-4, 1e-4, 1) },
        fmi2Status_fmi2Error
    );
    assert!(
        lines
            .lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.contains("illegal call sequence")),
        "{:?}",
        lines.lock().unwrap()
    );
    // fmi2Reset recovers it; the same steps then run again.
    unsafe {
        assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2Status_fmi2OK);
        fmi2FreeInstance(c);
        // Freed: the handle is dead, and a call on it is refused without touching memory.
        assert_eq!(fmi2DoStep(c, 1e-4, 1e-4, 1), fmi2Status_fmi2Error);
        fmi2FreeInstance(c);
    }
}

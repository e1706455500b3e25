//! The built `librotordrop.so` driven as an FMI 2.0 importer would: call sequences, every error
//! path, several instances and threads, FMU state and serialization, reset.

mod common;

use std::ffi::CStr;

use common::*;
use fmi_sys::fmi2::*;

/// Communication step of the default experiment [s].
const H: f64 = 1e-4;
/// Steps per short run (2 ms after the drop at t = 0: the rotor is falling and hits RB2 within
/// a few ms with the paper's parameters).
const N: usize = 20;

/// An initialized instance with a small modal basis, so that runs stay short in debug builds.
fn ready(name: &str) -> Fmu {
    let f = Fmu::new(name);
    assert_eq!(
        f.set_integer("modes.flexible", 8),
        OK,
        "{:?}",
        f.log.lines()
    );
    f.init(None);
    f
}

#[test]
fn types_platform_is_default_and_version_is_2_0() {
    let p = unsafe { CStr::from_ptr(lib().fmi2GetTypesPlatform()) };
    let v = unsafe { CStr::from_ptr(lib().fmi2GetVersion()) };
    assert_eq!(p.to_str().unwrap(), "default");
    assert_eq!(v.to_str().unwrap(), "2.0");
}

#[test]
fn a_full_call_sequence_runs_and_every_output_is_finite() {
    let f = Fmu::new("full");
    assert_eq!(f.setup(0.0, Some(N as f64 * H)), OK);
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_real("amb1.Fx", 0.0), OK);
    // outputs are readable in initialization mode
    assert!(f.real_outputs().iter().all(|x| x.is_finite()));
    assert_eq!(f.exit_init(), OK, "{:?}", f.log.lines());
    let out = run(&f, N, H);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { lib().fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
        OK
    );
    assert!((t - N as f64 * H).abs() < 1e-12, "{t}");
    assert_eq!(unsafe { lib().fmi2Terminate(f.c) }, OK);
    // everything is still readable after terminate
    assert!(f.real_outputs().iter().all(|x| x.is_finite()));
}

#[test]
fn free_instance_of_null_does_nothing() {
    unsafe { lib().fmi2FreeInstance(std::ptr::null_mut()) };
    assert_eq!(
        unsafe { lib().fmi2DoStep(std::ptr::null_mut(), 0.0, H, 1) },
        ERROR
    );
}

#[test]
fn wrong_guid_returns_null_and_logs_both_guids() {
    let (c, log) = instantiate_raw(
        "g",
        fmi2Type_fmi2CoSimulation,
        "{0000}",
        Some(&resources_uri()),
        false,
    );
    assert!(c.is_null());
    assert!(log.has("{0000}") && log.has(&guid()), "{:?}", log.lines());
}

#[test]
fn model_exchange_is_refused_with_a_logged_reason() {
    let (c, log) = instantiate_raw(
        "me",
        fmi2Type_fmi2ModelExchange,
        &guid(),
        Some(&resources_uri()),
        false,
    );
    assert!(c.is_null());
    assert!(log.has("co-simulation"), "{:?}", log.lines());
}

#[test]
fn empty_name_returns_null_and_an_unusable_resource_location_is_a_warning() {
    let (c, log) = instantiate_raw(
        "",
        fmi2Type_fmi2CoSimulation,
        &guid(),
        Some(&resources_uri()),
        false,
    );
    assert!(c.is_null() && log.has("instanceName"), "{:?}", log.lines());
    // An unusable resource location instantiates with a warning naming it (issue 12): the
    // built-in rotors still work, a rotor file only in the resources is then not found.
    let dir = root().join("resources/rotors");
    let double_encoded = file_uri(&dir).replace("resources", "res%2575rces");
    for bad in [
        "http://example.org/r",
        "file://server/share/r",
        "file:///tmp/%zz",
        "relative/path",
        "file:///nonexistent/",
        double_encoded.as_str(),
    ] {
        let (c, log) = instantiate_raw("u", fmi2Type_fmi2CoSimulation, &guid(), Some(bad), false);
        assert!(!c.is_null(), "{bad} refused: {:?}", log.lines());
        assert!(
            log.lines()
                .iter()
                .any(|l| l.message.contains("resource location")
                    && l.message.contains("no resources folder")
                    && l.category == "logStatusWarning"
                    && l.status == fmi2Status_fmi2Warning),
            "{bad}: {:?}",
            log.lines()
        );
        unsafe { lib().fmi2FreeInstance(c) };
    }
}

#[test]
fn the_three_file_uri_forms_and_no_resource_location_all_instantiate() {
    let dir = root().join("resources/rotors");
    let abs = dir.to_str().unwrap().replace(' ', "%20");
    for uri in [
        file_uri(&dir),
        format!("file:{abs}"),
        format!("file://localhost{abs}"),
    ] {
        let (c, log) = instantiate_raw("uri", fmi2Type_fmi2CoSimulation, &guid(), Some(&uri), true);
        assert!(!c.is_null(), "{uri}: {:?}", log.lines());
        unsafe { lib().fmi2FreeInstance(c) };
    }
    let (c, _log) = instantiate_raw("none", fmi2Type_fmi2CoSimulation, &guid(), None, false);
    assert!(!c.is_null());
    unsafe { lib().fmi2FreeInstance(c) };
}

#[test]
fn unknown_value_reference_is_an_error_and_the_instance_stays_usable() {
    let f = ready("vr");
    let bad = 100_000u32;
    let mut x = 0.0;
    assert_eq!(unsafe { lib().fmi2GetReal(f.c, &bad, 1, &mut x) }, ERROR);
    assert!(
        f.last_error().contains("unknown value reference 100000"),
        "{}",
        f.last_error()
    );
    assert_eq!(unsafe { lib().fmi2SetReal(f.c, &bad, 1, &x) }, ERROR);
    // a Real value reference through the Integer getter
    let v = vr("rb2.rotor.y");
    let mut i = 0;
    assert_eq!(unsafe { lib().fmi2GetInteger(f.c, &v, 1, &mut i) }, ERROR);
    assert!(f.last_error().contains("rb2.rotor.y"), "{}", f.last_error());
    // NULL arrays with n > 0
    assert_eq!(
        unsafe { lib().fmi2GetReal(f.c, std::ptr::null(), 1, &mut x) },
        ERROR
    );
    assert_eq!(f.step(0.0, H), OK, "{:?}", f.log.lines());
}

#[test]
fn outputs_and_calculated_parameters_cannot_be_set() {
    let f = Fmu::new("ro");
    assert_eq!(f.set_real("rb2.rotor.y", 1.0), ERROR);
    assert!(
        f.last_error().contains("'rb2.rotor.y' is an output"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_real("rotor.mass", 1.0), ERROR);
    assert!(
        f.last_error().contains("calculatedParameter"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_boolean("dropped", true), ERROR);
}

#[test]
fn fixed_parameters_cannot_be_set_after_initialization_but_inputs_can() {
    let f = ready("fixed");
    assert_eq!(f.set_real("friction.mu", 0.2), ERROR);
    assert!(f.last_error().contains("friction.mu"), "{}", f.last_error());
    assert_eq!(f.set_real("amb2.Fy", 120.0), OK);
    assert_eq!(f.real("amb2.Fy"), 120.0);
    assert_eq!(f.set_boolean("drop", true), OK);
    assert_eq!(f.step(0.0, H), OK);
}

#[test]
fn nan_or_infinite_inputs_are_errors_naming_the_input_and_keep_the_old_value() {
    let f = ready("nan");
    assert_eq!(f.set_real("amb1.Fy", 5.0), OK);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set_real("amb1.Fy", bad), ERROR);
        assert!(f.last_error().contains("amb1.Fy"), "{}", f.last_error());
    }
    assert_eq!(f.real("amb1.Fy"), 5.0);
    assert_eq!(f.step(0.0, H), OK);
}

#[test]
fn out_of_range_parameters_are_errors_naming_the_parameter() {
    let f = Fmu::new("range");
    assert_eq!(f.set_real("friction.mu", -0.1), ERROR);
    assert!(f.last_error().contains("friction.mu"), "{}", f.last_error());
    assert_eq!(f.set_real("contact.airGap", f64::NAN), ERROR);
    assert!(
        f.last_error().contains("contact.airGap"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_integer("modes.flexible", -2), ERROR);
    assert!(
        f.last_error().contains("modes.flexible"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_integer("friction.model", 9), ERROR);
    assert!(
        f.last_error().contains("friction.model"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_string("rotor.file", ""), ERROR);
    assert!(f.last_error().contains("rotor.file"), "{}", f.last_error());
    // a batch with one bad value changes nothing
    let vrs = [vr("friction.mu"), vr("solver.tolerance")];
    let vals = [0.3, 2.0];
    assert_eq!(
        unsafe { lib().fmi2SetReal(f.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        ERROR
    );
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.real("friction.mu"), 0.15);
}

#[test]
fn calls_in_the_wrong_state_are_errors_logged_as_illegal_call_sequence() {
    let f = Fmu::new("state");
    assert_eq!(f.step(0.0, H), ERROR);
    assert!(
        f.last_error().contains("fmi2DoStep: illegal call sequence"),
        "{}",
        f.last_error()
    );
    let (s, _) = f.get_real("rb2.rotor.y");
    assert_eq!(s, ERROR);
    assert_eq!(f.exit_init(), ERROR);
    assert_eq!(unsafe { lib().fmi2Terminate(f.c) }, ERROR);
    // still usable: the proper sequence works
    f.init(None);
    assert_eq!(f.setup(0.0, None), ERROR);
    assert_eq!(f.enter_init(), ERROR);
    assert_eq!(f.step(0.0, H), OK);
    assert_eq!(unsafe { lib().fmi2Terminate(f.c) }, OK);
    assert_eq!(f.step(H, H), ERROR);
    assert_eq!(unsafe { lib().fmi2CancelStep(f.c) }, ERROR);
}

#[test]
fn do_step_rejects_non_positive_h_and_a_wrong_communication_point_but_accepts_drift() {
    let f = ready("step");
    for h in [0.0, -H, f64::NAN] {
        assert_eq!(f.step(0.0, h), ERROR, "h = {h}");
        assert!(
            f.last_error().contains("communicationStepSize"),
            "{}",
            f.last_error()
        );
    }
    assert_eq!(f.step(1e-3, H), ERROR);
    assert!(
        f.last_error().contains("does not match"),
        "{}",
        f.last_error()
    );
    // floating-point drift of a master summing steps is within the tolerance
    assert_eq!(f.step(1e-13, H), OK, "{:?}", f.log.lines());
    assert_eq!(f.step(H - 1e-13, H), OK, "{:?}", f.log.lines());
    let mut t = 0.0;
    unsafe { lib().fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
    assert!(
        (t - 2.0 * H).abs() < 1e-12,
        "the FMU follows the master's t: {t}"
    );
}

#[test]
fn stepping_past_the_stop_time_is_an_error_but_reaching_it_is_not() {
    let f = Fmu::new("stop");
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    f.init(Some(2.0 * H));
    assert_eq!(f.step(0.0, H), OK);
    assert_eq!(f.step(H, 2.0 * H), ERROR);
    assert!(f.last_error().contains("stop time"), "{}", f.last_error());
    assert_eq!(f.step(H, H), OK);
}

#[test]
fn status_functions_answer_last_successful_time_and_terminated() {
    let f = ready("status");
    assert_eq!(f.step(0.0, H), OK);
    let (mut t, mut term, mut st) = (0.0, 1, fmi2Status_fmi2Fatal);
    assert_eq!(
        unsafe { lib().fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
        OK
    );
    assert_eq!(
        unsafe { lib().fmi2GetBooleanStatus(f.c, fmi2StatusKind_fmi2Terminated, &mut term) },
        OK
    );
    assert_eq!(
        unsafe { lib().fmi2GetStatus(f.c, fmi2StatusKind_fmi2DoStepStatus, &mut st) },
        OK
    );
    assert_eq!((t, term, st), (H, 0, OK));
    // kinds that do not exist for this FMU are "not available": fmi2Discard
    let mut i = 0;
    assert_eq!(
        unsafe { lib().fmi2GetIntegerStatus(f.c, fmi2StatusKind_fmi2PendingStatus, &mut i) },
        DISCARD
    );
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(
        unsafe { lib().fmi2GetStringStatus(f.c, fmi2StatusKind_fmi2PendingStatus, &mut s) },
        DISCARD
    );
}

#[test]
fn unsupported_functions_return_error_with_a_log_line() {
    let f = ready("unsupported");
    let v = vr("amb1.Fx");
    let order = 1;
    let x = 1.0;
    let mut y = 0.0;
    assert_eq!(
        unsafe { lib().fmi2SetRealInputDerivatives(f.c, &v, 1, &order, &x) },
        ERROR
    );
    assert!(f
        .last_error()
        .contains("fmi2SetRealInputDerivatives: not supported"));
    assert_eq!(
        unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &v, 1, &order, &mut y) },
        ERROR
    );
    assert!(f
        .last_error()
        .contains("fmi2GetRealOutputDerivatives: not supported"));
    assert_eq!(
        unsafe { lib().fmi2GetDirectionalDerivative(f.c, &v, 1, &v, 1, &x, &mut y) },
        ERROR
    );
    assert!(f
        .last_error()
        .contains("fmi2GetDirectionalDerivative: not supported"));
}

#[test]
fn logger_gets_declared_categories_percent_s_format_and_only_enabled_categories() {
    let xml = model_description();
    let f = Fmu::new("logging");
    // logging off: an error is still reported, nothing else
    assert_eq!(f.step(0.0, H), ERROR);
    let lines = f.log.lines();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0].category, "logStatusError");
    // all categories on
    assert_eq!(
        unsafe { lib().fmi2SetDebugLogging(f.c, 1, 0, std::ptr::null()) },
        OK
    );
    f.init(None);
    assert_eq!(f.step(0.0, H), OK);
    let lines = f.log.lines();
    assert!(lines.iter().any(|l| l.category == "logCalls"), "{lines:?}");
    assert!(lines.iter().any(|l| l.category == "logEvents"), "{lines:?}");
    for l in &lines {
        assert_eq!(l.format, "%s");
        assert!(
            xml.contains(&format!("<Category name=\"{}\"", l.category)),
            "undeclared {}",
            l.category
        );
    }
    // only logEvents on
    let cat = cstr("logEvents");
    let all = cstr("logAll");
    let p = [all.as_ptr()];
    assert_eq!(
        unsafe { lib().fmi2SetDebugLogging(f.c, 0, 1, p.as_ptr()) },
        OK
    );
    let p = [cat.as_ptr()];
    assert_eq!(
        unsafe { lib().fmi2SetDebugLogging(f.c, 1, 1, p.as_ptr()) },
        OK
    );
    f.log.clear();
    assert_eq!(f.step(H, H), OK);
    assert!(
        f.log.lines().iter().all(|l| l.category == "logEvents"),
        "{:?}",
        f.log.lines()
    );
    let bad = cstr("logNoSuchThing");
    let p = [bad.as_ptr()];
    assert_eq!(
        unsafe { lib().fmi2SetDebugLogging(f.c, 1, 1, p.as_ptr()) },
        ERROR
    );
}

#[test]
fn calculated_parameters_are_readable_in_initialization_mode() {
    let f = Fmu::new("calc");
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter_init(), OK);
    let names: Vec<String> = [
        "rotor.mass",
        "rotor.Ip",
        "rotor.Id",
        "rotor.freeFree.f1",
        "rotor.freeFree.f8",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let before = f.reals(&names);
    assert!(before.iter().all(|x| x.is_finite()));
    assert_eq!(f.exit_init(), OK);
    assert_eq!(f.reals(&names), before);
}

#[test]
fn string_and_enumeration_parameters_read_back_what_was_set() {
    let f = Fmu::new("strings");
    assert_eq!(f.set_string("rotor.file", "rotor_default.json"), OK);
    assert_eq!(f.set_integer("friction.model", 2), OK);
    assert_eq!(f.enter_init(), OK);
    let v = vr("rotor.file");
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(unsafe { lib().fmi2GetString(f.c, &v, 1, &mut s) }, OK);
    assert_eq!(
        unsafe { CStr::from_ptr(s) }.to_str().unwrap(),
        "rotor_default.json"
    );
    let v = vr("friction.model");
    let mut i = 0;
    assert_eq!(unsafe { lib().fmi2GetInteger(f.c, &v, 1, &mut i) }, OK);
    assert_eq!(i, 2);
}

fn reference_run() -> Vec<f64> {
    let f = ready("reference");
    run(&f, N, H)
}

#[test]
fn several_instances_at_once_give_the_results_of_one_alone() {
    let alone = reference_run();
    let a = ready("a");
    let b = ready("b");
    // interleaved stepping; b with different inputs must not disturb a
    assert_eq!(b.set_real("amb1.Fx", 1e3), OK);
    for k in 0..N {
        let t = k as f64 * H;
        assert_eq!(a.step(t, H), OK);
        assert_eq!(b.step(t, H), OK);
    }
    assert_eq!(a.real_outputs(), alone);
    drop(b);
    assert_eq!(a.real_outputs(), alone, "freeing b changed a");
}

#[test]
fn instances_stepped_from_different_threads_match_one_instance() {
    let alone = reference_run();
    let results: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|i| {
                s.spawn(move || {
                    let f = ready(&format!("thread{i}"));
                    run(&f, N, H)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for r in results {
        assert_eq!(r, alone);
    }
    // one instance handed from thread to thread between steps
    let mut f = ready("handed");
    for k in 0..N {
        f = std::thread::spawn(move || {
            assert_eq!(f.step(k as f64 * H, H), OK);
            f
        })
        .join()
        .unwrap();
    }
    assert_eq!(f.real_outputs(), alone);
}

#[test]
fn get_and_set_fmu_state_continue_bit_identically() {
    let alone = reference_run();
    let f = ready("state");
    run(&f, N / 2, H);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    assert!(!s.is_null());
    for k in N / 2..N {
        assert_eq!(f.step(k as f64 * H, H), OK);
    }
    assert_eq!(f.real_outputs(), alone);
    // back to the middle and on again: the same end
    assert_eq!(unsafe { lib().fmi2SetFMUstate(f.c, s) }, OK);
    for k in N / 2..N {
        assert_eq!(f.step(k as f64 * H, H), OK, "{:?}", f.log.lines());
    }
    assert_eq!(f.real_outputs(), alone);
    // re-getting into the same slot reuses it
    let before = s;
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    assert_eq!(s, before);
    assert_eq!(unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) }, OK);
    assert!(s.is_null());
}

#[test]
fn serialized_state_continues_bit_identically_in_another_instance() {
    let alone = reference_run();
    let f = ready("ser");
    run(&f, N / 2, H);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { lib().fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) },
        OK
    );
    unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) };
    drop(f);

    let g = Fmu::new("deser"); // fresh, not even initialized
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { lib().fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut s2) },
        OK,
        "{:?}",
        g.log.lines()
    );
    assert_eq!(
        unsafe { lib().fmi2SetFMUstate(g.c, s2) },
        OK,
        "{:?}",
        g.log.lines()
    );
    for k in N / 2..N {
        assert_eq!(g.step(k as f64 * H, H), OK, "{:?}", g.log.lines());
    }
    assert_eq!(g.real_outputs(), alone);
    unsafe { lib().fmi2FreeFMUstate(g.c, &mut s2) };
}

#[test]
fn deserialize_treats_its_fmu_state_argument_as_output_only() {
    // FMI 2.0: fmi2DeSerializeFMUstate constructs a new copy and returns it; what the pointer
    // held on entry is neither read nor overwritten (the reuse rule is fmi2GetFMUstate's).
    let f = ready("deser-out");
    run(&f, 3, H);
    let mut a: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut a) }, OK);
    let serialize = |s: fmi2FMUstate| {
        let mut size = 0usize;
        assert_eq!(
            unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            unsafe { lib().fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) },
            OK
        );
        bytes
    };
    let a_bytes = serialize(a);
    for k in 3..5 {
        assert_eq!(f.step(k as f64 * H, H), OK);
    }
    let mut later: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut later) }, OK);
    let later_bytes = serialize(later);
    // Deserialize into a variable that still holds the live state A: a new handle, A intact.
    let mut slot = a;
    assert_eq!(
        unsafe {
            lib().fmi2DeSerializeFMUstate(f.c, later_bytes.as_ptr(), later_bytes.len(), &mut slot)
        },
        OK
    );
    assert_ne!(slot, a);
    assert_eq!(serialize(a), a_bytes);
    // A garbage (dangling) pointer in the slot is not dereferenced.
    let mut garbage = 0x10 as fmi2FMUstate;
    assert_eq!(
        unsafe {
            lib().fmi2DeSerializeFMUstate(f.c, a_bytes.as_ptr(), a_bytes.len(), &mut garbage)
        },
        OK
    );
    assert_ne!(garbage, 0x10 as fmi2FMUstate);
    for mut s in [a, later, slot, garbage] {
        assert_eq!(unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) }, OK);
    }
}

#[test]
fn serialized_states_of_wrong_size_or_version_are_rejected_with_a_log_line() {
    let f = ready("badser");
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        OK
    );
    let mut small = vec![0 as fmi2Byte; size - 1];
    assert_eq!(
        unsafe { lib().fmi2SerializeFMUstate(f.c, s, small.as_mut_ptr(), size - 1) },
        ERROR
    );
    assert!(
        f.last_error().contains(&format!("the state needs {size}")),
        "{}",
        f.last_error()
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { lib().fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) },
        OK
    );
    let mut out: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { lib().fmi2DeSerializeFMUstate(f.c, bytes.as_ptr(), size - 3, &mut out) },
        ERROR
    );
    assert!(
        f.last_error().contains("serialized FMU state rejected"),
        "{}",
        f.last_error()
    );
    let mut v2 = bytes.clone();
    v2[8] = 99;
    assert_eq!(
        unsafe { lib().fmi2DeSerializeFMUstate(f.c, v2.as_ptr(), size, &mut out) },
        ERROR
    );
    assert!(f.last_error().contains("version 99"), "{}", f.last_error());
    assert!(out.is_null());
    assert_eq!(
        unsafe { lib().fmi2SetFMUstate(f.c, std::ptr::null_mut()) },
        ERROR
    );
    unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) };
    assert_eq!(f.step(0.0, H), OK, "the instance stays usable");
}

#[test]
fn reset_then_rerun_equals_a_fresh_run_with_parameters_back_at_start() {
    let alone = reference_run();
    let f = Fmu::new("reset");
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    assert_eq!(f.set_real("friction.mu", 0.3), OK);
    assert_eq!(f.set_real("amb1.Fx", 50.0), OK);
    f.init(None);
    run(&f, N / 2, H);
    assert_eq!(unsafe { lib().fmi2Reset(f.c) }, OK);
    assert_eq!(
        f.step(0.0, H),
        ERROR,
        "after reset the instance is in the instantiated state"
    );
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    f.init(None);
    assert_eq!(
        f.real("friction.mu"),
        0.15,
        "parameters are back at their start values"
    );
    assert_eq!(
        f.real("amb1.Fx"),
        0.0,
        "inputs are back at their start values"
    );
    assert_eq!(run(&f, N, H), alone);
}

#[test]
fn set_fmu_state_recovers_an_instance_from_the_error_state() {
    let f = Fmu::new("recover");
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    assert_eq!(f.enter_init(), OK);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    assert_eq!(f.exit_init(), OK);
    assert_eq!(unsafe { lib().fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(f.exit_init(), OK, "restored to initialization mode");
    unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) };
}

#[test]
fn missing_or_malformed_rotor_files_fail_initialization_naming_the_file() {
    let f = Fmu::new("missing");
    assert_eq!(f.set_string("rotor.file", "no_such_rotor.json"), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(
        f.last_error().contains("no_such_rotor.json"),
        "{}",
        f.last_error()
    );
    assert_eq!(
        unsafe { lib().fmi2Reset(f.c) },
        OK,
        "reset recovers from the error state"
    );
    let dir = std::env::temp_dir().join(format!("rotordrop-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("malformed.json");
    std::fs::write(&bad, "{ \"not\": a rotor").unwrap();
    assert_eq!(f.set_string("rotor.file", bad.to_str().unwrap()), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(
        f.last_error().contains("malformed.json"),
        "{}",
        f.last_error()
    );
    // Rotor files that read but are not physical (issue 11): a disk with Ip > 2 Id, a layer inside
    // the shaft. fmi2Error with the key in the log; the instance (and the host) survive.
    let rotor: serde_json::Value =
        serde_json::from_str(rotordrop::rotor::DEFAULT_ROTOR_JSON).unwrap();
    let mut bad_disk = rotor.clone();
    bad_disk["disks"][0]["polar_inertia"] = serde_json::json!(1.0);
    let mut bad_layer = rotor.clone();
    bad_layer["layers"][0]["inner_diameter"] = serde_json::json!(0.05);
    let mut no_stations = rotor.clone();
    no_stations.as_object_mut().unwrap().remove("stations");
    let mut overlap = rotor.clone();
    overlap["layers"][1]["start"] = serde_json::json!(0.25);
    for (file, v, key) in [
        ("disk.json", bad_disk, "polar_inertia"),
        ("layer.json", bad_layer, "inner_diameter"),
        ("no_stations.json", no_stations, "stations"),
        ("overlap.json", overlap, "overlaps"),
    ] {
        let path = dir.join(file);
        std::fs::write(&path, v.to_string()).unwrap();
        assert_eq!(unsafe { lib().fmi2Reset(f.c) }, OK);
        assert_eq!(f.set_string("rotor.file", path.to_str().unwrap()), OK);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.enter_init(), OK);
        assert_eq!(f.exit_init(), ERROR);
        assert!(f.last_error().contains(key), "{}", f.last_error());
    }
    // A layer of a stiff material is accepted, with a warning in the log that it adds no
    // stiffness.
    let mut stiff = rotor.clone();
    stiff["layers"][0]["material"] = serde_json::json!("steel");
    let path = dir.join("stiff.json");
    std::fs::write(&path, stiff.to_string()).unwrap();
    assert_eq!(unsafe { lib().fmi2Reset(f.c) }, OK);
    assert_eq!(f.set_string("rotor.file", path.to_str().unwrap()), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), OK);
    assert!(
        f.log
            .lines()
            .iter()
            .any(|l| l.category == "logStatusWarning" && l.message.contains("no stiffness")),
        "{:?}",
        f.log.lines()
    );
    // too many modes for the mesh (56 flexible modes), and above the parameter's maximum
    assert_eq!(unsafe { lib().fmi2Reset(f.c) }, OK);
    assert_eq!(f.set_integer("modes.flexible", 100_000), ERROR);
    assert!(
        f.last_error().contains("above its maximum 200"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_integer("modes.flexible", 200), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(f.last_error().contains("modes"), "{}", f.last_error());
    let _ = std::fs::remove_dir_all(dir);
}

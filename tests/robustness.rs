//! Issue 12's reproductions through the built library, each returning its documented status in
//! bounded time: allocation bombs and endless meshes in rotor files, corrupt FMU states, huge
//! communication steps and tiny solver steps, a large start time, stale handles, escaping paths,
//! long numbers in log lines. Every call that could hang runs under a wall-clock bound
//! ([`within`]), so a regression fails the test instead of stopping the suite.

mod common;

use std::sync::mpsc;
use std::time::{Duration, Instant};

use common::*;
use fmi_sys::fmi2::*;

/// Runs `f` on another thread and fails if it takes longer than `secs` (a hang is a failure,
/// not a stuck test run; the thread is abandoned then).
fn within<T: Send + 'static>(secs: f64, what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    let t0 = Instant::now();
    let worker = std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(Duration::from_secs_f64(secs)) {
        Ok(v) => v,
        // The closure panicked (an assertion): report that panic, not a timeout.
        Err(mpsc::RecvTimeoutError::Disconnected) => match worker.join() {
            Err(panic) => std::panic::resume_unwind(panic),
            Ok(()) => unreachable!("the worker ended without sending"),
        },
        Err(mpsc::RecvTimeoutError::Timeout) => panic!(
            "{what}: no return within {secs} s ({:.1} s)",
            t0.elapsed().as_secs_f64()
        ),
    }
}

/// An instance with a small modal basis (short runs in debug builds), not yet initialized.
fn small(name: &str) -> Fmu {
    let f = Fmu::new(name);
    assert_eq!(f.set_integer("modes.flexible", 8), OK);
    f
}

fn default_rotor() -> serde_json::Value {
    serde_json::from_str(
        &std::fs::read_to_string(root().join("resources/rotors/rotor_default.json")).unwrap(),
    )
    .unwrap()
}

/// A rotor file in a fresh temporary folder; its absolute path.
fn rotor_file(tag: &str, v: &serde_json::Value) -> String {
    let dir = std::env::temp_dir().join(format!("rotordrop-robust-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("rotor.json");
    std::fs::write(&p, serde_json::to_string(v).unwrap()).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn rotor_files_that_would_exhaust_memory_or_time_are_errors_naming_the_key_and_limit() {
    // (edit, key the error names, limit the error states)
    type Edit = fn(&mut serde_json::Value);
    let cases: [(&str, Edit, &str, &str); 5] = [
        (
            "mesh1e-5",
            |v| v["mesh"] = serde_json::json!({ "max_element_length": 1e-5 }),
            "mesh.max_element_length",
            "limit of 256",
        ),
        (
            "mesh1e-300",
            |v| v["mesh"] = serde_json::json!({ "max_element_length": 1e-300 }),
            "mesh.max_element_length",
            "limit of 256",
        ),
        (
            "section1e9",
            |v| v["shaft"][0]["length"] = serde_json::json!(1e9),
            "shaft[0].length",
            "100.0",
        ),
        (
            "section1e300",
            |v| v["shaft"][0]["length"] = serde_json::json!(1e300),
            "shaft[0].length",
            "100.0",
        ),
        (
            "sections",
            |v| {
                let s = v["shaft"][0].clone();
                v["shaft"] = serde_json::Value::Array(vec![s; 300]);
            },
            "shaft",
            "limit of 256",
        ),
    ];
    for (tag, edit, key, limit) in cases {
        let mut v = default_rotor();
        edit(&mut v);
        let path = rotor_file(tag, &v);
        let (key, limit) = (key.to_string(), limit.to_string());
        within(20.0, tag, move || {
            // Reading a calculated parameter in initialization mode builds the rotor too.
            let f = small(tag);
            assert_eq!(f.set_string("rotor.file", &path), OK);
            assert_eq!(f.setup(0.0, None), OK);
            assert_eq!(f.enter_init(), OK);
            assert_eq!(f.get_real("rotor.mass").0, ERROR);
            let e = f.last_error();
            assert!(e.contains(&key) && e.contains(&limit), "{e}");
            assert_eq!(f.exit_init(), ERROR);
            let e = f.last_error();
            assert!(e.contains(&key) && e.contains(&limit), "{e}");
        });
    }
}

#[test]
fn rotor_file_must_be_a_small_regular_file_inside_the_resources_when_relative() {
    let big = std::env::temp_dir().join(format!("rotordrop-big-{}.json", std::process::id()));
    std::fs::write(&big, vec![b' '; (1 << 20) + 1]).unwrap();
    let big = big.to_str().unwrap().to_string();
    for (file, needle) in [
        ("/dev/zero", "not a regular file"),
        ("/tmp", "not a regular file"),
        (big.as_str(), "above the limit of 1048576 bytes"),
        ("../../../etc/passwd", "leaves the resources folder"),
        (
            "sub/../../rotors/rotor_default.json",
            "leaves the resources folder",
        ),
    ] {
        let (file, needle) = (file.to_string(), needle.to_string());
        within(10.0, &file.clone(), move || {
            let f = small("file");
            assert_eq!(f.set_string("rotor.file", &file), OK);
            assert_eq!(f.setup(0.0, None), OK);
            assert_eq!(f.enter_init(), OK);
            assert_eq!(f.exit_init(), ERROR);
            assert!(
                f.last_error().contains(&needle),
                "{file}: {}",
                f.last_error()
            );
        });
    }
    std::fs::remove_file(&big).unwrap();
}

#[test]
fn tiny_solver_steps_and_huge_communication_steps_are_refused_at_once() {
    within(20.0, "step limits", || {
        let f = small("limits");
        // Below the smallest solver.step: refused when set, naming the minimum.
        assert_eq!(f.set_real("solver.step", 1e-12), ERROR);
        assert!(
            f.last_error().contains("below its minimum 1e-9"),
            "{}",
            f.last_error()
        );
        // At the minimum a 1 ms step needs 1e6 + 2 steps, one more than the default budget.
        assert_eq!(f.set_real("solver.step", 1e-9), OK);
        f.init(None);
        let t0 = Instant::now();
        assert_eq!(f.step(0.0, 1e-3), ERROR);
        assert!(
            f.last_error().contains("solver.maxStepsPerCall = 1000000"),
            "{}",
            f.last_error()
        );
        // Refused before any work: the instance is unchanged and a short step still runs.
        assert_eq!(f.step(0.0, 1e-7), OK);
        // fmi2DoStep(h = 1e300) without a stop time: refused at once too.
        assert_eq!(f.step(1e-7, 1e300), ERROR);
        assert!(f.last_error().contains("solver.maxStepsPerCall"));
        assert!(t0.elapsed().as_secs_f64() < 5.0, "{:?}", t0.elapsed());
    });
}

#[test]
fn the_adaptive_method_stops_where_its_step_budget_runs_out_with_a_discard() {
    within(60.0, "adaptive budget", || {
        let f = small("adaptive");
        assert_eq!(f.set_integer("solver.method", 2), OK);
        // The largest step 1 ms: the precheck counts at least h / 1 ms steps, while accuracy
        // keeps the actual steps near 1e-5 s.
        assert_eq!(f.set_real("solver.step", 1e-3), OK);
        assert_eq!(f.set_integer("solver.maxStepsPerCall", 200), OK);
        f.init(None);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
        // A step that needs more than 200 of the largest steps is refused before any work ...
        assert_eq!(f.step(0.0, 1e300), ERROR);
        assert!(
            f.last_error().contains("solver.maxStepsPerCall = 200"),
            "{}",
            f.last_error()
        );
        // ... one that might fit (100 of the largest) but does not stops where the budget runs
        // out, with a discard.
        assert_eq!(f.step(0.0, 0.1), DISCARD);
        assert!(
            f.last_error()
                .contains("more than solver.maxStepsPerCall = 200 integration steps"),
            "{}",
            f.last_error()
        );
        let mut last = 0.0;
        assert_eq!(
            unsafe {
                lib().fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last)
            },
            OK
        );
        // Consistent, partway.
        assert!(last > 0.0 && last < 0.1, "{last}");
        assert!(f.real("rb2.rotor.y").is_finite());
        // The saved state recovers the instance.
        assert_eq!(unsafe { lib().fmi2SetFMUstate(f.c, s) }, OK);
        assert_eq!(f.step(0.0, 1e-3), OK);
        assert_eq!(unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) }, OK);
    });
}

/// The serialized state of `f`.
fn serialized(f: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(f.c, &mut s) }, OK);
    let mut size = 0;
    assert_eq!(
        unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        OK
    );
    let mut b = vec![0u8; size];
    assert_eq!(
        unsafe { lib().fmi2SerializeFMUstate(f.c, s, b.as_mut_ptr() as *mut fmi2Byte, size) },
        OK
    );
    assert_eq!(unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) }, OK);
    b
}

/// Deserializes and sets `bytes` into `f`; the statuses of the two calls.
fn restore(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2Status) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let d = unsafe {
        lib().fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
    };
    if d != OK {
        return (d, ERROR);
    }
    let set = unsafe { lib().fmi2SetFMUstate(f.c, s) };
    assert_eq!(unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) }, OK);
    (d, set)
}

#[test]
fn a_corrupt_grid_origin_is_refused_and_every_restorable_mutation_steps_in_bounded_time() {
    within(240.0, "state mutations", || {
        let f = small("mutate");
        f.init(None);
        assert_eq!(f.step(0.0, 2e-3), OK);
        let good = serialized(&f);
        // The RK4 grid origin: the first of the integrator's two values, just before the
        // severity metrics at the end of the simulation state.
        let metrics = rotordrop::sim::metrics::Severity::SAVED_LEN;
        let origin_at = good.len() - 8 * (metrics + 2);
        assert_eq!(
            f64::from_le_bytes(good[origin_at..origin_at + 8].try_into().unwrap()),
            0.0,
            "the grid origin of a run from t = 0"
        );
        let mut bad = good.clone();
        bad[origin_at..origin_at + 8].copy_from_slice(&1e300f64.to_le_bytes());
        let (d, set) = restore(&f, &bad);
        assert_eq!((d, set), (OK, ERROR));
        assert!(
            f.last_error().contains("RK4 grid origin 1e300"),
            "{}",
            f.last_error()
        );
        // Refused with nothing lost: the instance steps on from where it was, as a twin does.
        let twin = small("twin");
        twin.init(None);
        assert_eq!(twin.step(0.0, 2e-3), OK);
        assert_eq!(f.step(2e-3, 1e-3), OK);
        assert_eq!(twin.step(2e-3, 1e-3), OK);
        assert_eq!(f.real_outputs(), twin.real_outputs());
        // Every 8-byte field of the simulation state overwritten with hostile values: each is
        // refused, or restores a state from which a step returns (any status) in bounded time.
        let fields = (good.len() - 20) / 8;
        let mut restored = 0;
        let mut trials = 0;
        for k in 1..=fields.min(400) {
            for x in [1e300, -1e300, f64::NAN, 5e-324, -1.0, 1e12] {
                let at = good.len() - 8 * k;
                let mut m = good.clone();
                m[at..at + 8].copy_from_slice(&f64::to_le_bytes(x));
                trials += 1;
                if restore(&f, &m) == (OK, OK) {
                    restored += 1;
                    let t = f.real("rb2.rotor.x").is_finite(); // any answer, no hang
                    let _ = t;
                    let mut now = 0.0;
                    unsafe {
                        lib().fmi2GetRealStatus(
                            f.c,
                            fmi2StatusKind_fmi2LastSuccessfulTime,
                            &mut now,
                        )
                    };
                    let t0 = Instant::now();
                    let _ = f.step(now, 1e-3);
                    assert!(t0.elapsed().as_secs_f64() < 5.0, "field {k} = {x:e}");
                }
            }
        }
        println!("{trials} mutations, {restored} restored and stepped");
        // The good state still restores after all that.
        assert_eq!(restore(&f, &good), (OK, OK));
        assert!(restored > 0 && restored < trials);
    });
}

#[test]
fn a_start_time_of_1e12_gives_the_trajectory_of_a_start_at_0() {
    let h = 1e-4;
    let run = |start: f64| {
        let f = small("start");
        assert_eq!(f.setup(start, None), OK);
        assert_eq!(f.enter_init(), OK);
        assert_eq!(f.exit_init(), OK);
        (0..100)
            .map(|k| {
                assert_eq!(f.step(start + k as f64 * h, h), OK, "{:?}", f.log.lines());
                f.real("rb2.rotor.y")
            })
            .collect::<Vec<_>>()
    };
    let zero = run(0.0);
    // The rotor has fallen onto RB2 by the end: the trajectory is not trivially zero.
    assert!(zero.last().unwrap().abs() > 1e-4, "{:?}", zero.last());
    for start in [1e10, 1e12, 1e15] {
        // Bit for bit: the model integrates in time since the start, with the step h itself.
        assert_eq!(run(start), zero, "start {start:e}");
    }
}

#[test]
fn a_stale_handle_never_reaches_a_new_instance() {
    let a = small("a");
    let stale = a.c;
    unsafe { lib().fmi2FreeInstance(stale) };
    std::mem::forget(a);
    let b = small("b");
    assert_ne!(b.c, stale, "handles are never reused");
    // A second free of the stale handle, a step on it: refused, b untouched.
    unsafe { lib().fmi2FreeInstance(stale) };
    assert_eq!(unsafe { lib().fmi2DoStep(stale, 0.0, 1e-4, 1) }, ERROR);
    b.init(None);
    assert_eq!(b.step(0.0, 1e-4), OK);
    // A state handle is not an instance, nor a state of another instance.
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(b.c, &mut s) }, OK);
    assert_eq!(
        unsafe { lib().fmi2DoStep(s as fmi2Component, 0.0, 1e-4, 1) },
        ERROR
    );
    let c = small("c");
    assert_eq!(unsafe { lib().fmi2SetFMUstate(c.c, s) }, ERROR);
    assert!(c.last_error().contains("belongs to another instance"));
    // Freed with its instance when the importer forgets it (valgrind sees no leak).
    drop(b);
    assert_eq!(unsafe { lib().fmi2SetFMUstate(c.c, s) }, ERROR);
    assert!(
        c.last_error().contains("not a live state"),
        "{}",
        c.last_error()
    );
}

#[test]
fn log_lines_print_numbers_in_shortest_form() {
    let f = small("short");
    f.init(None);
    assert_eq!(f.step(0.0, -5e-324), ERROR);
    assert_eq!(f.set_real("friction.mu", -5e-324), ERROR);
    let long: Vec<_> = f
        .log
        .lines()
        .into_iter()
        .filter(|l| l.message.len() > 300)
        .collect();
    assert!(long.is_empty(), "{long:?}");
    assert!(f.log.has("5e-324"), "{:?}", f.log.lines());
}

#[test]
fn a_timed_drop_after_a_start_of_1e12_happens_at_its_time_since_the_start() {
    // drop.time = start + 5 ms: the drop comes at the communication point nearest 5 ms after the
    // start (the absolute time carries ~1e-4 s of round-off at 1e12 s), not at once.
    let h = 1e-4;
    for start in [0.0, 1e12] {
        let f = small("timed");
        assert_eq!(f.set_real("drop.time", start + 5e-3), OK);
        assert_eq!(f.setup(start, None), OK);
        assert_eq!(f.enter_init(), OK);
        assert_eq!(f.exit_init(), OK);
        assert!(!f.boolean("dropped"), "start {start:e}: dropped at once");
        let first = (1..=100)
            .find(|&k| {
                assert_eq!(f.step(start + (k - 1) as f64 * h, h), OK);
                f.boolean("dropped")
            })
            .expect("dropped within 10 ms");
        // 5 ms is step 50; at 1e12 s the drop time's round-off (ulp 1.2e-4 s) moves it by one.
        assert!(
            (49..=52).contains(&first),
            "start {start:e}: dropped at step {first}"
        );
    }
}

#[test]
fn a_timed_drop_inside_a_step_does_not_double_the_adaptive_budget() {
    use rotordrop::sim::vars::{ParamValues, Value};
    use rotordrop::sim::{SimError, Simulation};
    // Held until 30 ms, then dropped: one call to 60 ms with the drop inside it runs as two
    // integration legs. Count each leg's attempts with a large budget first.
    let params = |budget: i32| {
        let mut p = ParamValues::default();
        for (name, v) in [
            ("modes.flexible", Value::Integer(8)),
            ("solver.method", Value::String("adaptive".into())),
            ("solver.step", Value::Real(1e-3)),
            ("drop.time", Value::Real(0.03)),
            ("solver.maxStepsPerCall", Value::Integer(budget)),
        ] {
            p.set(name, v).unwrap();
        }
        p
    };
    let attempts = |s: &Simulation| s.stats().steps + s.stats().rejected;
    let mut sim = Simulation::new(&params(1_000_000), None, 0.0).unwrap();
    sim.step_elapsed_to(0.03).unwrap();
    let held = attempts(&sim);
    sim.step_elapsed_to(0.06).unwrap();
    let dropped = attempts(&sim) - held;
    println!("attempts: {held} held, {dropped} after the drop");
    // A budget each leg fits in alone, but not both together: the call stops at the budget.
    let budget = held.max(dropped) + held.min(dropped) / 2;
    let mut sim = Simulation::new(&params(budget as i32), None, 0.0).unwrap();
    let e = sim.step_elapsed_to(0.06).unwrap_err();
    assert!(matches!(e, SimError::Integration { .. }), "{e}");
    assert!(
        e.to_string()
            .contains(&format!("solver.maxStepsPerCall = {budget}")),
        "{e}"
    );
    assert!(
        attempts(&sim) <= budget,
        "{} attempts, budget {budget}",
        attempts(&sim)
    );
    assert!(sim.dropped() && sim.elapsed() < 0.06, "{}", sim.elapsed());
}

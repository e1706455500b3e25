//! RotorDrop's FMI 3.0 API as an importer sees it: the built library loaded with fmi-sys's
//! `Fmi3Binding` (libloading), value references and the instantiation token read from the
//! committed `modelDescription/fmi3/modelDescription.xml`. The call sequences, the error paths,
//! the structural parameter and its arrays, FMU states, several instances, and the paper drop
//! equal to the FMI 2 API's bit for bit.

mod common;

use std::ffi::{c_void, CString};
use std::sync::OnceLock;

use common::{cstr, record_log3, Log};
use fmi_sys::fmi3::*;

const XML: &str = "modelDescription/fmi3/modelDescription.xml";

fn lib3() -> &'static Fmi3Binding {
    static LIB: OnceLock<Fmi3Binding> = OnceLock::new();
    // The FMI 2 binding's freshness check (a stale cdylib fails with the GUID) runs first.
    let _ = common::lib();
    LIB.get_or_init(|| {
        unsafe { Fmi3Binding::new(common::library_path()) }.expect("load the library")
    })
}

fn xml() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| std::fs::read_to_string(common::root().join(XML)).expect(XML))
}

fn token() -> String {
    let x = xml();
    let i = x.find(" instantiationToken=\"").unwrap() + 21;
    x[i..].split('"').next().unwrap().to_string()
}

/// The value reference of `name` (FMI 3 elements: `<Float64 name=".." valueReference="..">`).
fn vr(name: &str) -> fmi3ValueReference {
    let key = format!(" name=\"{name}\" valueReference=\"");
    let x = xml();
    let i = x
        .find(&key)
        .unwrap_or_else(|| panic!("no variable '{name}'"))
        + key.len();
    x[i..].split('"').next().unwrap().parse().unwrap()
}

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// An FMI 3 instance with its log; freed on drop.
struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log>,
}

unsafe impl Send for Fmu3 {}

/// fmi3InstantiateCoSimulation with explicit arguments: the instance (may be NULL) and its log.
fn instantiate(token: &str, resources: Option<&str>, event_mode: bool) -> (fmi3Instance, Box<Log>) {
    let log = Box::<Log>::default();
    let name = cstr("fmi3");
    let token = cstr(token);
    let res = resources.map(cstr);
    let c = unsafe {
        lib3().fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
            false,
            false,
            event_mode,
            false,
            std::ptr::null(),
            0,
            &*log as *const Log as *mut c_void,
            Some(record_log3),
            None,
        )
    };
    (c, log)
}

fn resources() -> String {
    // FMI 3: a native path of the resources folder, ending in a separator.
    format!("{}/", common::root().join("resources/rotors").display())
}

impl Fmu3 {
    fn new() -> Fmu3 {
        let (c, log) = instantiate(&token(), Some(&resources()), false);
        assert!(!c.is_null(), "instantiate failed: {:?}", log.lines());
        Fmu3 { c, log }
    }
    fn init(&self, stop: Option<f64>) {
        let s = unsafe {
            lib3().fmi3EnterInitializationMode(
                self.c,
                false,
                0.0,
                0.0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        assert_eq!(s, OK, "{:?}", self.log.lines());
        assert_eq!(self.exit_init(), OK, "{:?}", self.log.lines());
    }
    fn exit_init(&self) -> fmi3Status {
        unsafe { lib3().fmi3ExitInitializationMode(self.c) }
    }
    fn set(&self, name: &str, x: f64) -> fmi3Status {
        let v = vr(name);
        unsafe { lib3().fmi3SetFloat64(self.c, &v, 1, &x, 1) }
    }
    fn set_int32(&self, name: &str, x: i32) -> fmi3Status {
        let v = vr(name);
        unsafe { lib3().fmi3SetInt32(self.c, &v, 1, &x, 1) }
    }
    fn set_uint64(&self, name: &str, x: u64) -> fmi3Status {
        let v = vr(name);
        unsafe { lib3().fmi3SetUInt64(self.c, &v, 1, &x, 1) }
    }
    fn set_string(&self, name: &str, s: &str) -> fmi3Status {
        let v = vr(name);
        let c = CString::new(s).unwrap();
        let p = c.as_ptr();
        unsafe { lib3().fmi3SetString(self.c, &v, 1, &p, 1) }
    }
    fn get(&self, name: &str) -> f64 {
        let v = vr(name);
        let mut x = f64::NAN;
        let s = unsafe { lib3().fmi3GetFloat64(self.c, &v, 1, &mut x, 1) };
        assert_eq!(s, OK, "{name}: {:?}", self.log.lines());
        x
    }
    fn reals(&self, vrs: &[fmi3ValueReference]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            lib3().fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        assert_eq!(s, OK, "{:?}", self.log.lines());
        out
    }
    fn array(&self, name: &str, n: usize) -> Vec<f64> {
        let v = vr(name);
        let mut out = vec![f64::NAN; n];
        let s = unsafe { lib3().fmi3GetFloat64(self.c, &v, 1, out.as_mut_ptr(), n) };
        assert_eq!(s, OK, "{name}: {:?}", self.log.lines());
        out
    }
    fn boolean(&self, name: &str) -> bool {
        let v = vr(name);
        let mut b = false;
        assert_eq!(
            unsafe { lib3().fmi3GetBoolean(self.c, &v, 1, &mut b, 1) },
            OK
        );
        b
    }
    /// fmi3DoStep; the status and (eventHandlingNeeded, terminateSimulation, earlyReturn,
    /// lastSuccessfulTime).
    fn step(&self, t: f64, h: f64) -> (fmi3Status, (bool, bool, bool, f64)) {
        let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            lib3().fmi3DoStep(self.c, t, h, true, &mut e, &mut term, &mut early, &mut last)
        };
        (s, (e, term, early, last))
    }
    fn last_error(&self) -> String {
        self.log
            .lines()
            .iter()
            .rev()
            .find(|l| l.status == ERROR)
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { lib3().fmi3FreeInstance(self.c) };
    }
}

/// The Real outputs of the FMI 2 description, by name (every one is in FMI 3 with its number).
fn fmi2_real_outputs() -> Vec<String> {
    common::real_output_names()
}

#[test]
fn the_paper_drop_through_fmi3_equals_fmi2_bit_for_bit() {
    // The same library, the same parameters and steps: every Real output at every one of 250
    // communication points of 100 µs (the drop at t = 0, first contact near 7.8 ms) is the
    // same f64 through either API.
    let names = fmi2_real_outputs();
    let vrs3: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    for (n, v3) in names.iter().zip(&vrs3) {
        assert_eq!(
            common::vr(n),
            *v3,
            "'{n}' has another value reference in FMI 3"
        );
    }
    let f2 = common::Fmu::new("fmi2");
    assert_eq!(f2.set_integer("modes.flexible", 8), common::OK);
    f2.init(None);
    let f3 = Fmu3::new();
    assert_eq!(f3.set_int32("modes.flexible", 8), OK);
    f3.init(None);
    assert_eq!(f2.reals(&names), f3.reals(&vrs3));
    let h = 1e-4;
    let mut contact = false;
    for k in 0..250 {
        let t = k as f64 * h;
        assert_eq!(f2.step(t, h), common::OK);
        let (s, flags) = f3.step(t, h);
        assert_eq!(s, OK, "{:?}", f3.log.lines());
        assert!(!flags.0, "eventHandlingNeeded");
        assert!(!flags.1, "terminateSimulation");
        assert!(!flags.2, "earlyReturn");
        assert!(
            (flags.3 - (t + h)).abs() < 1e-12,
            "lastSuccessfulTime {}",
            flags.3
        );
        let (a, b) = (f2.reals(&names), f3.reals(&vrs3));
        for (i, n) in names.iter().enumerate() {
            assert_eq!(a[i].to_bits(), b[i].to_bits(), "'{n}' at t = {}", t + h);
        }
        contact |= f3.get("rb2.contact.force") > 0.0;
    }
    assert!(
        f3.boolean("dropped") && contact,
        "the run never reached contact"
    );
    assert!((f3.get("time") - 0.025).abs() < 1e-12);
}

#[test]
fn the_call_sequence_follows_the_fmi3_state_machine() {
    let f = Fmu3::new();
    // Instantiated: no getter, no step.
    let v = vr("rotor.mass");
    let mut x = 0.0;
    assert_eq!(
        unsafe { lib3().fmi3GetFloat64(f.c, &v, 1, &mut x, 1) },
        ERROR
    );
    assert_eq!(f.step(0.0, 1e-4).0, ERROR);
    assert!(
        f.last_error().contains("not allowed in state Instantiated"),
        "{}",
        f.last_error()
    );
    // Initialization: the calculated parameters are readable before the model runs.
    let s = unsafe { lib3().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, true, 0.01) };
    assert_eq!(s, OK);
    assert!((f.get("rotor.mass") - 53.337).abs() < 0.01);
    assert_eq!(f.exit_init(), OK);
    // Step Mode: steps to the stop time, not beyond; a wrong communication point is refused.
    assert_eq!(f.step(0.0, 5e-3).0, OK);
    assert_eq!(f.step(1.0, 1e-3).0, ERROR);
    assert!(
        f.last_error().contains("does not match"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.step(5e-3, 1e-2).0, ERROR);
    assert!(f.last_error().contains("stop time"), "{}", f.last_error());
    assert_eq!(f.step(5e-3, 5e-3).0, OK);
    assert_eq!(unsafe { lib3().fmi3Terminate(f.c) }, OK);
    assert_eq!(f.step(1e-2, 1e-3).0, ERROR);
    // Reset: instantiated again, and the whole sequence runs again.
    assert_eq!(unsafe { lib3().fmi3Reset(f.c) }, OK);
    f.init(None);
    assert_eq!(f.step(0.0, 1e-3).0, OK);
    assert!((f.get("time") - 1e-3).abs() < 1e-15);
    // Configuration Mode: only the structural parameters are read there (a Float64 output is
    // not: reading it would build the model before the start time is known); a start at 5 s
    // then steps from 5 s.
    let g = Fmu3::new();
    assert_eq!(unsafe { lib3().fmi3EnterConfigurationMode(g.c) }, OK);
    let (v, mut y, mut n) = (vr("rb2.rotor.y"), 0.0, 0u64);
    assert_eq!(
        unsafe { lib3().fmi3GetFloat64(g.c, &v, 1, &mut y, 1) },
        ERROR
    );
    let vn = vr("rotor.nodeCount");
    assert_eq!(unsafe { lib3().fmi3GetUInt64(g.c, &vn, 1, &mut n, 1) }, OK);
    assert_eq!(unsafe { lib3().fmi3ExitConfigurationMode(g.c) }, OK);
    let s = unsafe { lib3().fmi3EnterInitializationMode(g.c, false, 0.0, 5.0, false, 0.0) };
    assert_eq!(s, OK);
    assert_eq!(g.exit_init(), OK);
    assert_eq!(g.step(5.0, 1e-4).0, OK, "{:?}", g.log.lines());
    assert!((g.get("time") - (5.0 + 1e-4)).abs() < 1e-12);
}

#[test]
fn what_the_fmu_does_not_offer_is_an_error_that_says_so() {
    // A wrong token: NULL, and the log names the FMI 3 model and its token.
    let (c, log) = instantiate("{not-a-token}", None, false);
    assert!(c.is_null());
    assert!(
        log.has("RotorDrop3") && log.has(&token()),
        "{:?}",
        log.lines()
    );
    // The FMI 2 GUID is not an FMI 3 token.
    let (c, log) = instantiate(&common::guid(), None, false);
    assert!(c.is_null(), "{:?}", log.lines());
    // Event mode asked for: NULL (hasEventMode="false").
    let (c, log) = instantiate(&token(), None, true);
    assert!(c.is_null());
    assert!(log.has("no event mode"), "{:?}", log.lines());
    // Model Exchange and Scheduled Execution: NULL with a reason.
    let log = Box::<Log>::default();
    let env = &*log as *const Log as *mut c_void;
    let (name, tok) = (cstr("me"), cstr(&token()));
    let me = unsafe {
        lib3().fmi3InstantiateModelExchange(
            name.as_ptr(),
            tok.as_ptr(),
            std::ptr::null(),
            false,
            false,
            env,
            Some(record_log3),
        )
    };
    assert!(
        me.is_null() && log.has("co-simulation only"),
        "{:?}",
        log.lines()
    );

    let f = Fmu3::new();
    f.init(None);
    // Each call, then its log line (the calls run one at a time, in order).
    type Case<'a> = (&'a str, Box<dyn Fn() -> fmi3Status + 'a>, &'a str);
    let cases: Vec<Case> = vec![
        (
            "fmi3EnterEventMode",
            Box::new(|| unsafe { lib3().fmi3EnterEventMode(f.c) }),
            "no event mode",
        ),
        (
            "fmi3EnterStepMode",
            Box::new(|| unsafe { lib3().fmi3EnterStepMode(f.c) }),
            "no event mode",
        ),
        (
            "fmi3GetFloat32 of a value reference",
            Box::new(|| unsafe {
                let (v, mut x) = (0u32, 0f32);
                lib3().fmi3GetFloat32(f.c, &v, 1, &mut x, 1)
            }),
            "no Float32 variables",
        ),
        (
            "fmi3GetDirectionalDerivative",
            Box::new(|| unsafe {
                lib3().fmi3GetDirectionalDerivative(
                    f.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    0,
                )
            }),
            "no derivatives",
        ),
        (
            "fmi3SetTime",
            Box::new(|| unsafe { lib3().fmi3SetTime(f.c, 0.0) }),
            "co-simulation only",
        ),
        (
            "fmi3SetFloat64 of an output",
            Box::new(|| f.set("rb2.rotor.x", 1.0)),
            "is an output and cannot be set",
        ),
        (
            "fmi3SetFloat64 of the independent variable",
            Box::new(|| f.set("time", 1.0)),
            "independent",
        ),
        (
            "fmi3GetFloat64 with nValues != nValueReferences for scalars",
            Box::new(|| unsafe {
                let v = vr("rb2.rotor.x");
                let mut x = [0.0; 2];
                lib3().fmi3GetFloat64(f.c, &v, 1, x.as_mut_ptr(), 2)
            }),
            "nValues = 2",
        ),
        (
            "fmi3GetInt64 of an Int32",
            Box::new(|| unsafe {
                let v = vr("modes.flexible");
                let mut x = 0i64;
                lib3().fmi3GetInt64(f.c, &v, 1, &mut x, 1)
            }),
            "not Int64",
        ),
    ];
    for (what, call, needle) in cases {
        assert_eq!(call(), ERROR, "{what}");
        assert!(
            f.last_error().contains(needle),
            "{what}: {}",
            f.last_error()
        );
    }
    // No value references of a type without variables: nothing to do, fmi3OK.
    assert_eq!(
        unsafe { lib3().fmi3GetFloat32(f.c, std::ptr::null(), 0, std::ptr::null_mut(), 0) },
        OK
    );
    // The enumerations are Int64 in FMI 3: solver.method reads 1 (rk4).
    let (v, mut m) = (vr("solver.method"), 0i64);
    assert_eq!(unsafe { lib3().fmi3GetInt64(f.c, &v, 1, &mut m, 1) }, OK);
    assert_eq!(m, 1);
}

#[test]
fn the_deflection_line_has_the_structural_length_and_meets_the_bearing_output() {
    let f = Fmu3::new();
    assert_eq!(f.set_int32("modes.flexible", 8), OK);
    f.init(None);
    let (v, mut n) = (vr("rotor.nodeCount"), 0u64);
    assert_eq!(unsafe { lib3().fmi3GetUInt64(f.c, &v, 1, &mut n, 1) }, OK);
    assert_eq!(n, 15);
    let n = n as usize;
    let z = f.array("rotor.nodes.z", n);
    // From the left end (0) to the rotor length, increasing (the rotor file's mesh).
    assert_eq!(z[0], 0.0);
    assert!(z.windows(2).all(|w| w[1] > w[0]));
    assert!((z[n - 1] - 1.308636).abs() < 1e-9, "length {}", z[n - 1]);
    // RB2 sits at a node (1.215162 m in rotor_default.json): the array there is the
    // station's output exactly (the same mode-shape row times the same modal state).
    let rb2 = z
        .iter()
        .position(|&zi| (zi - 1.215162).abs() < 1e-9)
        .expect("a node at RB2");
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-4, 1e-4).0, OK);
    }
    let (x, y) = (f.array("rotor.nodes.x", n), f.array("rotor.nodes.y", n));
    assert_eq!(y[rb2], f.get("rb2.rotor.y"));
    assert_eq!(x[rb2], f.get("rb2.rotor.x"));
    assert!(
        y[rb2] < -1e-5,
        "10 ms after the drop the rotor has fallen: {}",
        y[rb2]
    );
    // Several variables in one call: the scalars and the arrays in order, nValues their sum.
    let vrs = [vr("rb2.rotor.y"), vr("rotor.nodes.y"), vr("time")];
    let mut all = vec![0.0; n + 2];
    let s = unsafe { lib3().fmi3GetFloat64(f.c, vrs.as_ptr(), 3, all.as_mut_ptr(), n + 2) };
    assert_eq!(s, OK);
    assert_eq!(&all[1..n + 1], &y[..]);
    assert_eq!(all[0], y[rb2]);
    assert!((all[n + 1] - 0.01).abs() < 1e-12, "time {}", all[n + 1]);
    // nValues that does not add up is refused.
    let s = unsafe { lib3().fmi3GetFloat64(f.c, vrs.as_ptr(), 3, all.as_mut_ptr(), n + 1) };
    assert_eq!(s, ERROR);
    assert!(f.last_error().contains("too small"), "{}", f.last_error());
}

#[test]
fn a_structural_parameter_that_misses_the_mesh_names_the_right_value() {
    // Another mesh: the default rotor at half the element length.
    let dir = std::env::temp_dir().join(format!("rotordrop-fmi3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(common::root().join("resources/rotors/rotor_default.json"))
        .unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["mesh"]["max_element_length"] = serde_json::json!(0.05);
    let file = dir.join("fine.json");
    std::fs::write(&file, json.to_string()).unwrap();

    let f = Fmu3::new();
    assert_eq!(f.set_string("rotor.file", file.to_str().unwrap()), OK);
    // Structural parameters: in Configuration Mode (or Instantiated), not in initialization.
    assert_eq!(unsafe { lib3().fmi3EnterConfigurationMode(f.c) }, OK);
    assert_eq!(f.set_uint64("rotor.nodeCount", 1000), ERROR);
    assert!(
        f.last_error().contains("rotor.nodeCount"),
        "{}",
        f.last_error()
    );
    assert_eq!(unsafe { lib3().fmi3ExitConfigurationMode(f.c) }, OK);
    let s = unsafe { lib3().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0) };
    assert_eq!(s, OK);
    assert_eq!(f.set_uint64("rotor.nodeCount", 20), ERROR);
    assert!(f
        .last_error()
        .contains("cannot be set in state InitializationMode"));
    // 15 (the default) does not fit the finer mesh: the error names the node count.
    assert_eq!(f.exit_init(), ERROR);
    let e = f.last_error();
    let right: u64 = e
        .split("has ")
        .nth(1)
        .and_then(|r| r.split(':').next())
        .and_then(|n| n.trim().parse().ok())
        .unwrap_or_else(|| panic!("no node count in: {e}"));
    assert!(e.contains("rotor.nodeCount") && right > 15, "{e}");
    // Set to it, the same instance (after a reset) builds and its arrays have that length.
    assert_eq!(unsafe { lib3().fmi3Reset(f.c) }, OK);
    assert_eq!(f.set_string("rotor.file", file.to_str().unwrap()), OK);
    assert_eq!(unsafe { lib3().fmi3EnterConfigurationMode(f.c) }, OK);
    assert_eq!(f.set_uint64("rotor.nodeCount", right), OK);
    assert_eq!(unsafe { lib3().fmi3ExitConfigurationMode(f.c) }, OK);
    assert_eq!(f.set_int32("modes.flexible", 8), OK);
    f.init(None);
    let z = f.array("rotor.nodes.z", right as usize);
    assert!((z[right as usize - 1] - 1.308636).abs() < 1e-9);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn states_round_trip_serialize_and_belong_to_the_fmi3_fmu() {
    let f = Fmu3::new();
    assert_eq!(f.set_int32("modes.flexible", 8), OK);
    f.init(None);
    let h = 1e-4;
    for k in 0..40 {
        assert_eq!(f.step(k as f64 * h, h).0, OK);
    }
    let mut s: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { lib3().fmi3GetFMUState(f.c, &mut s) }, OK);
    let vrs: Vec<u32> = fmi2_real_outputs().iter().map(|n| vr(n)).collect();
    let run = |fmu: &Fmu3| -> Vec<Vec<f64>> {
        (40..80)
            .map(|k| {
                assert_eq!(fmu.step(k as f64 * h, h).0, OK);
                fmu.reals(&vrs)
            })
            .collect()
    };
    let first = run(&f);
    assert_eq!(unsafe { lib3().fmi3SetFMUState(f.c, s) }, OK);
    assert_eq!(run(&f), first);
    let mut size = 0usize;
    assert_eq!(
        unsafe { lib3().fmi3SerializedFMUStateSize(f.c, s, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { lib3().fmi3SerializeFMUState(f.c, s, bytes.as_mut_ptr(), size) },
        OK
    );
    let g = Fmu3::new();
    let mut s2: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { lib3().fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut s2) },
        OK
    );
    assert_eq!(unsafe { lib3().fmi3SetFMUState(g.c, s2) }, OK);
    assert_eq!(run(&g), first);
    // An FMI 2 instance's state is not the FMI 3 FMU's (another token), nor the reverse.
    let f2 = common::Fmu::new("fmi2");
    let mut s3 = std::ptr::null_mut();
    let status = unsafe {
        common::lib().fmi2DeSerializeFMUstate(f2.c, bytes.as_ptr() as *const _, size, &mut s3)
    };
    assert_eq!(status, common::ERROR);
    assert!(f2.last_error().contains("GUID"), "{}", f2.last_error());
    unsafe {
        assert_eq!(lib3().fmi3FreeFMUState(f.c, &mut s), OK);
        assert_eq!(lib3().fmi3FreeFMUState(g.c, &mut s2), OK);
    }
    assert!(s.is_null() && s2.is_null());
}

#[test]
fn several_instances_on_several_threads_step_like_one_alone() {
    let solo = |mu: f64| -> f64 {
        let f = Fmu3::new();
        assert_eq!(f.set_int32("modes.flexible", 8), OK);
        assert_eq!(f.set("friction.mu", mu), OK);
        f.init(None);
        for k in 0..120 {
            assert_eq!(f.step(k as f64 * 1e-4, 1e-4).0, OK);
        }
        f.get("rb2.rotor.y")
    };
    let alone: Vec<f64> = [0.1, 0.3].iter().map(|&m| solo(m)).collect();
    let together: Vec<f64> = std::thread::scope(|s| {
        let hs: Vec<_> = [0.1, 0.3]
            .iter()
            .map(|&m| s.spawn(move || solo(m)))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(alone, together);
    assert_ne!(alone[0], alone[1], "friction changes the drop");
}

#[test]
fn variable_dependencies_are_the_model_structures() {
    let f = Fmu3::new();
    f.init(None);
    let mut n = 99usize;
    let dropped = vr("dropped");
    assert_eq!(
        unsafe { lib3().fmi3GetNumberOfVariableDependencies(f.c, dropped, &mut n) },
        OK
    );
    assert_eq!(n, 1);
    let (mut e1, mut ind, mut e2, mut kind) = (9usize, 0u32, 9usize, 99);
    let s = unsafe {
        lib3().fmi3GetVariableDependencies(f.c, dropped, &mut e1, &mut ind, &mut e2, &mut kind, 1)
    };
    assert_eq!(s, OK);
    assert_eq!(
        (e1, ind, e2, kind),
        (0, vr("drop"), 0, fmi3DependencyKind_fmi3Dependent)
    );
    assert_eq!(
        unsafe { lib3().fmi3GetNumberOfVariableDependencies(f.c, vr("rb2.rotor.y"), &mut n) },
        OK
    );
    assert_eq!(n, 0);
    assert_eq!(
        unsafe { lib3().fmi3GetNumberOfVariableDependencies(f.c, vr("friction.mu"), &mut n) },
        ERROR
    );
}

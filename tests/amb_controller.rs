//! The AMB controller through the FMI 2.0 C API of the same library as RotorDrop: the library
//! serves the model whose GUID `fmi2Instantiate` is given, both at once in one process; the
//! controller's calculated parameters, FMU states, and its errors. Value references and GUIDs are
//! read from the committed modelDescription.xml files, as an importer would.

mod common;

use common::*;
use fmi_sys::fmi2::*;

const CONTROLLER_XML: &str = "modelDescription/AmbController/modelDescription.xml";

fn xml() -> String {
    std::fs::read_to_string(root().join(CONTROLLER_XML)).expect(CONTROLLER_XML)
}

fn ctrl_guid() -> String {
    guid_in(&xml())
}

fn cvr(name: &str) -> u32 {
    vr_in(&xml(), name)
}

/// A controller instance (freed on drop).
struct Ctrl {
    c: fmi2Component,
    log: Box<Log>,
}

impl Ctrl {
    fn new() -> Ctrl {
        let (c, log) =
            instantiate_raw("ctrl", fmi2Type_fmi2CoSimulation, &ctrl_guid(), None, false);
        assert!(!c.is_null(), "{:?}", log.lines());
        Ctrl { c, log }
    }
    fn set(&self, name: &str, x: f64) -> fmi2Status {
        let v = cvr(name);
        unsafe { lib().fmi2SetReal(self.c, &v, 1, &x) }
    }
    fn get(&self, name: &str) -> f64 {
        let v = cvr(name);
        let mut x = f64::NAN;
        let s = unsafe { lib().fmi2GetReal(self.c, &v, 1, &mut x) };
        assert_eq!(s, OK, "{name}: {:?}", self.log.lines());
        x
    }
    fn init(&self) -> fmi2Status {
        unsafe {
            assert_eq!(lib().fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(lib().fmi2EnterInitializationMode(self.c), OK);
            lib().fmi2ExitInitializationMode(self.c)
        }
    }
    /// n steps of 100 µs from `t0` with the sensors at e(t); amb1.Fx, amb2.iy after each.
    fn run(&self, t0: f64, n: usize, e: impl Fn(f64) -> f64) -> Vec<[f64; 2]> {
        (0..n)
            .map(|k| {
                let t = t0 + k as f64 * 1e-4;
                for s in [
                    "amb1.sensor.x",
                    "amb1.sensor.y",
                    "amb2.sensor.x",
                    "amb2.sensor.y",
                ] {
                    assert_eq!(self.set(s, e(t)), OK);
                }
                assert_eq!(unsafe { lib().fmi2DoStep(self.c, t, 1e-4, 1) }, OK);
                [self.get("amb1.Fx"), self.get("amb2.iy")]
            })
            .collect()
    }
}

impl Drop for Ctrl {
    fn drop(&mut self) {
        unsafe { lib().fmi2FreeInstance(self.c) };
    }
}

#[test]
fn one_library_serves_both_models_chosen_by_guid() {
    assert_ne!(ctrl_guid(), guid());
    let plant = Fmu::new("plant");
    let ctrl = Ctrl::new();
    plant.init(None);
    assert_eq!(ctrl.init(), OK);
    // The same value reference means another variable in each: the controller's 0 is kp
    // (6000 A/m), RotorDrop's 0 is the String rotor.file (a Real read of it is refused).
    let mut x = 0.0;
    let v0 = 0;
    assert_eq!(unsafe { lib().fmi2GetReal(ctrl.c, &v0, 1, &mut x) }, OK);
    assert_eq!(x, 6000.0);
    assert_eq!(unsafe { lib().fmi2GetReal(plant.c, &v0, 1, &mut x) }, ERROR);
    assert!(
        plant.last_error().contains("rotor.file"),
        "{}",
        plant.last_error()
    );
    // Both step side by side.
    assert_eq!(plant.step(0.0, 1e-4), OK);
    ctrl.run(0.0, 3, |_| 1e-6);
    // A GUID of neither: NULL, and the log names both models and their GUIDs.
    let (c, log) = instantiate_raw(
        "neither",
        fmi2Type_fmi2CoSimulation,
        "{00000000-0000-0000-0000-000000000000}",
        None,
        false,
    );
    assert!(c.is_null());
    let text = format!("{:?}", log.lines());
    assert!(
        text.contains("RotorDrop") && text.contains("AmbController") && text.contains(&ctrl_guid()),
        "{text}"
    );
}

#[test]
fn the_calculated_loop_stiffness_and_damping_match_the_hand_values() {
    // k_i kp - k_s = 200 N/A · 6000 A/m - 2e5 N/m = 1.0e6 N/m; k_i kd = 200 · 12 = 2400 N s/m
    // (the numbers scripts/amb/amb_controller.py states for its defaults). Then with kp = 7000:
    // 1.2e6 N/m, readable in initialization mode before any step.
    for (kp, stiffness) in [(None, 1.0e6), (Some(7000.0), 1.2e6)] {
        let ctrl = Ctrl::new();
        if let Some(kp) = kp {
            assert_eq!(ctrl.set("kp", kp), OK);
        }
        unsafe {
            assert_eq!(lib().fmi2SetupExperiment(ctrl.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(lib().fmi2EnterInitializationMode(ctrl.c), OK);
        }
        assert_eq!(ctrl.get("loop.stiffness"), stiffness);
        assert_eq!(ctrl.get("loop.damping"), 2400.0);
    }
}

#[test]
fn controller_states_restore_and_serialize_exactly_and_belong_to_their_model() {
    let ctrl = Ctrl::new();
    assert_eq!(ctrl.set("powerFail.time", 8e-3), OK);
    assert_eq!(ctrl.set("powerFail.decayTime", 1e-3), OK);
    assert_eq!(ctrl.init(), OK);
    let e = |t: f64| 1e-5 * (2.0 * std::f64::consts::PI * 200.0 * t).sin();
    ctrl.run(0.0, 50, e);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib().fmi2GetFMUstate(ctrl.c, &mut s) }, OK);
    // Past the power failure at 8 ms, so the restored decay is checked too.
    let first = ctrl.run(5e-3, 50, e);
    assert_eq!(unsafe { lib().fmi2SetFMUstate(ctrl.c, s) }, OK);
    assert_eq!(ctrl.run(5e-3, 50, e), first);
    // Serialized, read back into a fresh instance of the controller: the same sequence.
    let mut size = 0usize;
    assert_eq!(
        unsafe { lib().fmi2SerializedFMUstateSize(ctrl.c, s, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe {
            lib().fmi2SerializeFMUstate(ctrl.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size)
        },
        OK
    );
    let other = Ctrl::new();
    assert_eq!(other.init(), OK);
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    let p = bytes.as_ptr() as *const fmi2Byte;
    assert_eq!(
        unsafe { lib().fmi2DeSerializeFMUstate(other.c, p, size, &mut s2) },
        OK
    );
    assert_eq!(unsafe { lib().fmi2SetFMUstate(other.c, s2) }, OK);
    assert_eq!(other.run(5e-3, 50, e), first);
    // A controller's state is not RotorDrop's: refused, naming the GUIDs.
    let plant = Fmu::new("plant");
    let mut s3: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { lib().fmi2DeSerializeFMUstate(plant.c, p, size, &mut s3) },
        ERROR
    );
    assert!(
        plant.last_error().contains("GUID"),
        "{}",
        plant.last_error()
    );
    unsafe {
        assert_eq!(lib().fmi2FreeFMUstate(ctrl.c, &mut s), OK);
        assert_eq!(lib().fmi2FreeFMUstate(other.c, &mut s2), OK);
    }
}

#[test]
fn inconsistent_controller_parameters_are_errors_naming_them() {
    // Out of range at once.
    let ctrl = Ctrl::new();
    assert_eq!(ctrl.set("kp", -1.0), ERROR);
    assert!(ctrl.log.lines().iter().any(|l| l.message.contains("'kp'")));
    assert_eq!(ctrl.set("samplePeriod", 0.0), ERROR);
    // Inconsistent pairs when the model is built, naming both sides.
    for (name, x, needles) in [
        (
            "currentLimit",
            6.0,
            ["currentLimit", "actuator.biasCurrent"],
        ),
        (
            "lowpass.frequency",
            5000.0,
            ["lowpass.frequency", "Nyquist"],
        ),
    ] {
        let ctrl = Ctrl::new();
        assert_eq!(ctrl.set(name, x), OK);
        assert_eq!(ctrl.init(), ERROR);
        let text = format!("{:?}", ctrl.log.lines());
        assert!(needles.iter().all(|n| text.contains(n)), "{text}");
    }
}

//! An FMI 2.0 importer for the tests: loads the built `librotordrop.so` with fmi-sys's
//! `Fmi2Binding` (libloading), reads value references and the GUID from the committed
//! `modelDescription/modelDescription.xml` (as an importer would), and records every logger
//! call per instance.
#![allow(dead_code)]

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use fmi_sys::fmi2::*;

mod log;
pub use log::*;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The cdylib cargo built next to this test (target/<profile>/librotordrop.so), or
/// `$ROTORDROP_LIB`.
pub fn library_path() -> PathBuf {
    if let Some(p) = std::env::var_os("ROTORDROP_LIB") {
        return PathBuf::from(p);
    }
    let exe = std::env::current_exe().expect("test executable path");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>");
    let lib = profile_dir.join("librotordrop.so");
    assert!(
        lib.exists(),
        "{} not built (cargo builds the cdylib with the tests)",
        lib.display()
    );
    lib
}

pub fn lib() -> &'static Fmi2Binding {
    static LIB: OnceLock<Fmi2Binding> = OnceLock::new();
    LIB.get_or_init(|| {
        let path = library_path();
        let lib = unsafe { Fmi2Binding::new(&path) }.expect("load librotordrop.so");
        check_fresh(&lib, &path);
        lib
    })
}

/// `cargo test` rebuilds the rlib but not always the cdylib: a library whose GUID differs from
/// the committed modelDescription.xml is stale (or the XML is), and every test would fail.
fn check_fresh(lib: &Fmi2Binding, path: &Path) {
    let log = Log::default();
    let cb = callbacks(&log);
    let (name, g) = (cstr("freshness"), cstr(&guid()));
    let c = unsafe {
        lib.fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    if c.is_null() {
        panic!(
            "{} does not accept the GUID of modelDescription/modelDescription.xml: build the library first \
             (cargo build --lib; scripts/test.sh does) or regenerate the XML \
             (cargo run -p fmu-build -- --write-model-description). Log: {:?}",
            path.display(),
            log.lines()
        );
    }
    unsafe { lib.fmi2FreeInstance(c) };
}

pub fn model_description() -> String {
    std::fs::read_to_string(root().join("modelDescription/modelDescription.xml"))
        .expect("modelDescription/modelDescription.xml")
}

/// The value reference of RotorDrop's `name`, from modelDescription.xml.
pub fn vr(name: &str) -> u32 {
    static XML: OnceLock<String> = OnceLock::new();
    vr_in(XML.get_or_init(model_description), name)
}

/// The value reference of `name` in a modelDescription.xml text.
pub fn vr_in(xml: &str, name: &str) -> u32 {
    let key = format!("<ScalarVariable name=\"{name}\" valueReference=\"");
    let i = xml
        .find(&key)
        .unwrap_or_else(|| panic!("no variable '{name}'"))
        + key.len();
    xml[i..].split('"').next().unwrap().parse().unwrap()
}

/// RotorDrop's GUID, from modelDescription.xml.
pub fn guid() -> String {
    guid_in(&model_description())
}

/// The GUID in a modelDescription.xml text.
pub fn guid_in(xml: &str) -> String {
    let i = xml.find(" guid=\"").unwrap() + 7;
    xml[i..].split('"').next().unwrap().to_string()
}

/// Names of all outputs, in modelDescription order.
/// The Real outputs, from the model description.
pub fn real_output_names() -> Vec<String> {
    model_description()
        .split("<ScalarVariable name=\"")
        .skip(1)
        .filter(|s| {
            let head = s.split("</ScalarVariable>").next().unwrap();
            head.split('>')
                .next()
                .unwrap()
                .contains("causality=\"output\"")
                && head.contains("<Real")
        })
        .map(|s| s.split('"').next().unwrap().to_string())
        .collect()
}

pub fn output_names() -> Vec<String> {
    model_description()
        .split("<ScalarVariable name=\"")
        .skip(1)
        .filter(|s| {
            s.split('>')
                .next()
                .unwrap()
                .contains("causality=\"output\"")
        })
        .map(|s| s.split('"').next().unwrap().to_string())
        .collect()
}

/// Percent-encodes a path into a `file:///` URI (as Python's `Path.as_uri()` does).
pub fn file_uri(p: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut s = String::from("file://");
    for &b in p.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

pub fn resources_uri() -> String {
    file_uri(&root().join("resources/rotors"))
}

/// An instance with its log; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

// The importer hands an instance to another thread (one at a time).
unsafe impl Send for Fmu {}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// fmi2Instantiate with explicit arguments; returns the component (may be NULL) and the log.
pub fn instantiate_raw(
    name: &str,
    ty: fmi2Type,
    guid: &str,
    resources: Option<&str>,
    logging_on: bool,
) -> (fmi2Component, Box<Log>) {
    let log = Box::<Log>::default();
    let cb = callbacks(&log);
    let name = cstr(name);
    let guid = cstr(guid);
    let res = resources.map(cstr);
    let c = unsafe {
        lib().fmi2Instantiate(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
            &cb,
            0,
            logging_on as fmi2Boolean,
        )
    };
    (c, log)
}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        let (c, log) = instantiate_raw(
            name,
            fmi2Type_fmi2CoSimulation,
            &guid(),
            Some(&resources_uri()),
            false,
        );
        assert!(!c.is_null(), "instantiate failed: {:?}", log.lines());
        Fmu { c, log }
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            lib().fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { lib().fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { lib().fmi2ExitInitializationMode(self.c) }
    }
    /// Setup (0..stop), enter and exit initialization, all asserted OK.
    pub fn init(&self, stop: Option<f64>) {
        assert_eq!(self.setup(0.0, stop), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.log.lines());
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { lib().fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn set_real(&self, name: &str, x: f64) -> fmi2Status {
        let v = vr(name);
        unsafe { lib().fmi2SetReal(self.c, &v, 1, &x) }
    }
    pub fn set_integer(&self, name: &str, x: i32) -> fmi2Status {
        let v = vr(name);
        unsafe { lib().fmi2SetInteger(self.c, &v, 1, &x) }
    }
    pub fn set_boolean(&self, name: &str, x: bool) -> fmi2Status {
        let v = vr(name);
        let b = x as fmi2Boolean;
        unsafe { lib().fmi2SetBoolean(self.c, &v, 1, &b) }
    }
    pub fn set_string(&self, name: &str, s: &str) -> fmi2Status {
        let v = vr(name);
        let c = cstr(s);
        let p = c.as_ptr();
        unsafe { lib().fmi2SetString(self.c, &v, 1, &p) }
    }
    pub fn get_real(&self, name: &str) -> (fmi2Status, f64) {
        let v = vr(name);
        let mut x = f64::NAN;
        let s = unsafe { lib().fmi2GetReal(self.c, &v, 1, &mut x) };
        (s, x)
    }
    pub fn real(&self, name: &str) -> f64 {
        let (s, x) = self.get_real(name);
        assert_eq!(s, OK, "get {name}: {:?}", self.log.lines());
        x
    }
    pub fn reals(&self, names: &[String]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { lib().fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, OK, "{:?}", self.log.lines());
        out
    }
    /// All Real outputs.
    pub fn real_outputs(&self) -> Vec<f64> {
        self.reals(&real_output_names())
    }
    pub fn boolean(&self, name: &str) -> bool {
        let v = vr(name);
        let mut b = 0;
        assert_eq!(unsafe { lib().fmi2GetBoolean(self.c, &v, 1, &mut b) }, OK);
        b != 0
    }
    pub fn last_error(&self) -> String {
        self.log
            .lines()
            .iter()
            .rev()
            .find(|l| l.status == ERROR || l.status == DISCARD)
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { lib().fmi2FreeInstance(self.c) };
    }
}

/// Runs the default experiment's grid: `n` steps of `h` from 0, returning the outputs at the end.
pub fn run(fmu: &Fmu, n: usize, h: f64) -> Vec<f64> {
    for k in 0..n {
        assert_eq!(
            fmu.step(k as f64 * h, h),
            OK,
            "step {k}: {:?}",
            fmu.log.lines()
        );
    }
    fmu.real_outputs()
}

//! One FMU instance in safe Rust, whatever the model: the copied callbacks and log settings, the
//! model's kind (chosen by GUID), the parameter values (`sim::vars::ParamValues`), the inputs,
//! the mode, and the model built from them (a [`Model`]: RotorDrop's `sim::Simulation` or the
//! AMB controller).
//!
//! Lifecycle: values are set while instantiated or in initialization mode; the model is built
//! lazily when an output is read in initialization mode, and at the latest at
//! `fmi2ExitInitializationMode` (a parameter set afterwards in initialization mode discards it).
//! Calculated parameters are computed with `sim::calculated_parameters` and cached.
//! `fmi2Reset` replaces everything but the callbacks and log settings by a fresh instantiation.

use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi_sys::fmi2::*;

use super::guard::{FmiError, FmiResult};
use super::model::{Flavour, Model, ModelKind, StepError, Version};
use super::models::{self, ROTORDROP};
use super::state::Mode;
use super::variables::{Access, Causality, Source, Variable};
use super::{time_tolerance, uri, Category, LOG_CATEGORIES, N_CATEGORIES};
use crate::sim::vars::{ParamValues, Value};

/// The FMI layer hands the instance pointer from thread to thread (one thread at a time, the
/// importer's obligation), so everything in it must be `Send` (a `Model` is `Send` by its
/// trait bound).
const _: fn() = || {
    fn assert_send<T: Send>() {}
    assert_send::<Box<dyn Model>>();
    assert_send::<ParamValues>();
};

/// The importer's log callback: FMI 2's printf-style logger or FMI 3's plain-message one.
#[derive(Clone, Copy)]
pub enum Callback {
    Fmi2(fmi2CallbackLogger, fmi2ComponentEnvironment),
    Fmi3(
        fmi_sys::fmi3::fmi3LogMessageCallback,
        fmi_sys::fmi3::fmi3InstanceEnvironment,
    ),
}

/// The logger callback with what it needs, copied from `fmi2CallbackFunctions` or from the
/// arguments of `fmi3InstantiateCoSimulation`.
pub struct Logger {
    callback: Callback,
    name: CString,
    enabled: [bool; N_CATEGORIES],
}

impl Logger {
    /// FMI 2's logger of `fmi2CallbackFunctions`.
    pub fn fmi2(functions: &fmi2CallbackFunctions, name: &str, logging_on: bool) -> Self {
        Self::new(
            Callback::Fmi2(functions.logger, functions.componentEnvironment),
            name,
            logging_on,
        )
    }

    pub fn new(callback: Callback, name: &str, logging_on: bool) -> Self {
        let mut enabled = [logging_on; N_CATEGORIES];
        // Warnings, discards and errors are reported unless a category list switches them off
        // explicitly: a discarded step or a near-unstable step size must say why even when the
        // importer did not ask for debug logging (fmpy's default).
        enabled[Category::StatusWarning as usize] = true;
        enabled[Category::StatusDiscard as usize] = true;
        enabled[Category::StatusError as usize] = true;
        enabled[Category::StatusFatal as usize] = true;
        Self {
            callback,
            name: c_string(name),
            enabled,
        }
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.enabled[category as usize] {
            return;
        }
        let msg = c_string(message);
        let cat = c_string(category.name());
        match self.callback {
            // SAFETY: the importer's logger, called printf-style with "%s" and one string.
            Callback::Fmi2(Some(cb), env) => unsafe {
                cb(
                    env,
                    self.name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            },
            // SAFETY: the importer's logMessage: a plain message, no format (FMI 3.0 §2.3.1).
            Callback::Fmi3(Some(cb), env) => unsafe { cb(env, status, cat.as_ptr(), msg.as_ptr()) },
            Callback::Fmi2(None, _) | Callback::Fmi3(None, _) => {}
        }
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs replaced")
}

/// Everything that a reset restores and an FMU state copies (values only, no pointers).
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    pub params: ParamValues,
    /// Indexed like the vocabulary's inputs; a Boolean input as 0/1.
    pub inputs: Vec<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// Cached calculated parameters (`None`: not computed for the current parameters).
    pub calculated: Option<Vec<f64>>,
    pub last_successful_time: f64,
    pub terminated: bool,
    pub last_step_status: fmi2Status,
    /// FMI 3 structural parameters, indexed like the vocabulary's `structural`.
    pub structural: Vec<u64>,
}

/// RotorDrop's values after instantiation.
impl Default for Values {
    fn default() -> Self {
        Self::new(&ROTORDROP)
    }
}

impl Values {
    /// The values of a fresh instance of `kind`.
    pub fn new(kind: &ModelKind) -> Self {
        Self {
            params: ParamValues::new(kind.vocabulary),
            inputs: vec![0.0; kind.vocabulary.inputs.len()],
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            calculated: None,
            last_successful_time: 0.0,
            terminated: false,
            last_step_status: fmi2Status_fmi2OK,
            structural: kind
                .vocabulary
                .structural
                .iter()
                .map(|p| p.default)
                .collect(),
        }
    }
}

/// One FMU instance.
pub struct Instance {
    /// The model, chosen by GUID at instantiation.
    kind: &'static ModelKind,
    /// The FMI version of the FMU it was instantiated from.
    version: Version,
    logger: Logger,
    resource_dir: Option<PathBuf>,
    pub(crate) mode: Mode,
    pub(crate) values: Values,
    sim: Option<Box<dyn Model>>,
    /// Outputs of `sim` at its current state (`None`: to be recomputed).
    outputs: Option<Vec<f64>>,
    /// The storage of an invalidated `outputs`, reused by the next computation.
    output_buffer: Vec<f64>,
    /// Strings returned by the last fmi2GetString (valid until the next call).
    strings: Vec<CString>,
}

impl Instance {
    /// The model this is an instance of.
    pub fn kind(&self) -> &'static ModelKind {
        self.kind
    }

    /// The model in the FMI version of this instance.
    pub fn flavour(&self) -> Flavour {
        Flavour {
            kind: self.kind,
            version: self.version,
        }
    }

    /// Logs through the importer's logger if the category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    fn event(&self, message: &str) {
        self.log(fmi2Status_fmi2OK, Category::Events, message);
    }

    /// Logs an instantiation failure (before an instance exists).
    pub fn log_without_instance(callback: Callback, name: Option<&str>, message: &str) {
        Logger::new(callback, name.unwrap_or("(null)"), false).log(
            fmi2Status_fmi2Error,
            Category::StatusError,
            message,
        );
    }

    /// `fmi2Instantiate`: checks the type, the GUID and the resource location; the error is the
    /// reason, which the caller logs.
    pub fn instantiate(
        name: Option<&str>,
        fmu_type: fmi2Type,
        fmu_guid: Option<&str>,
        resource_location: Option<&str>,
        functions: &fmi2CallbackFunctions,
        logging_on: bool,
    ) -> Result<Box<Instance>, String> {
        let name = instance_name(name)?;
        let flavour = by_token(Version::Fmi2, fmu_guid)?;
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return Err(format!(
                "fmuType {fmu_type} is not supported: {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                flavour.identifier()
            ));
        }
        // An unusable resource location is a warning, not a failure: the instance runs with
        // the built-in rotor files (and an absolute rotor.file), and the log says so.
        let resources = match resource_location {
            None | Some("") => Ok(None),
            Some(u) => {
                uri::file_uri_to_path(u).map(|p| Some((p, format!("resource location '{u}'"))))
            }
        };
        Ok(Self::create(
            flavour,
            Logger::fmi2(functions, name, logging_on),
            resources,
        ))
    }

    /// `fmi3InstantiateCoSimulation`: checks the token and the resource path (an absolute native
    /// path, not a URI); event mode and early return are not offered (`hasEventMode="false"`).
    #[allow(clippy::too_many_arguments)]
    pub fn instantiate3(
        name: Option<&str>,
        token: Option<&str>,
        resource_path: Option<&str>,
        logging_on: bool,
        event_mode_used: bool,
        callback: Callback,
    ) -> Result<Box<Instance>, String> {
        let name = instance_name(name)?;
        let flavour = by_token(Version::Fmi3, token)?;
        if event_mode_used {
            return Err(format!(
                "eventModeUsed = true, but {} has no event mode (hasEventMode=\"false\")",
                flavour.identifier()
            ));
        }
        let resources = Ok(match resource_path {
            None | Some("") => None,
            Some(p) => Some((PathBuf::from(p), format!("resource path '{p}'"))),
        });
        Ok(Self::create(
            flavour,
            Logger::new(callback, name, logging_on),
            resources,
        ))
    }

    /// A new instance; `resources` is the resources folder and how the importer named it (or
    /// why its name could not be read), checked here.
    fn create(
        flavour: Flavour,
        logger: Logger,
        resources: Result<Option<(PathBuf, String)>, String>,
    ) -> Box<Instance> {
        let kind = flavour.kind;
        let (resource_dir, resource_warning) = match resources {
            Ok(None) => (None, None),
            Ok(Some((p, _))) if p.is_dir() => (Some(p), None),
            Ok(Some((p, what))) => (
                None,
                Some(format!(
                    "{what} is not a folder ({} does not exist or is not a directory)",
                    p.display()
                )),
            ),
            Err(e) => (None, Some(e)),
        };
        let inst = Box::new(Instance {
            kind,
            version: flavour.version,
            logger,
            resource_dir,
            mode: Mode::Instantiated,
            values: Values::new(kind),
            sim: None,
            outputs: None,
            output_buffer: Vec::new(),
            strings: Vec::new(),
        });
        inst.event(&format!(
            "instantiated; resources at {}",
            inst.resource_dir
                .as_deref()
                .map(|p| p.display().to_string())
                .unwrap_or_else(|| "(none given)".into())
        ));
        if let Some(w) = resource_warning {
            let call = match flavour.version {
                Version::Fmi2 => "fmi2Instantiate",
                Version::Fmi3 => "fmi3InstantiateCoSimulation",
            };
            inst.log(
                fmi2Status_fmi2Warning,
                Category::StatusWarning,
                &format!(
                    "{call}: {w}: no resources folder{}",
                    if !kind.resource_folders.is_empty() {
                        "; rotor.file and machine.file must be built-in names or absolute paths"
                    } else {
                        ""
                    }
                ),
            );
        }
        inst
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> FmiResult {
        if categories.is_empty() {
            self.logger.enabled = [on; N_CATEGORIES];
            if !on {
                self.logger.enabled[Category::StatusError as usize] = true;
                self.logger.enabled[Category::StatusFatal as usize] = true;
            }
            return Ok(());
        }
        let mut enabled = self.logger.enabled;
        for c in categories {
            match c {
                Some("logAll") => enabled = [on; N_CATEGORIES],
                Some(name) => match LOG_CATEGORIES[..N_CATEGORIES]
                    .iter()
                    .position(|(n, _)| n == name)
                {
                    Some(i) => enabled[i] = on,
                    None => {
                        return Err(FmiError::usage(format!(
                            "unknown log category '{name}' (see <LogCategories>)"
                        )))
                    }
                },
                None => return Err(FmiError::usage("a category is NULL")),
            }
        }
        self.logger.enabled = enabled;
        Ok(())
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !start.is_finite() {
            return Err(FmiError::usage(format!(
                "startTime must be finite, got {start:?}"
            )));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(FmiError::usage(format!(
                    "stopTime {stop:?} must be finite and not before startTime {start:?}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(FmiError::usage(format!(
                    "tolerance must be finite and > 0, got {tol:?}"
                )));
            }
        }
        // A model built before (FMI 3 lets outputs be read in Configuration Mode) was built for
        // another start time or tolerance: build it again for these.
        if start.to_bits() != self.values.start_time.to_bits() || tolerance != self.values.tolerance
        {
            self.invalidate_model();
        }
        self.values.start_time = start;
        self.values.stop_time = stop;
        self.values.tolerance = tolerance;
        self.values.last_successful_time = start;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.mode = Mode::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: builds the model (if not yet built for these parameters).
    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        self.ensure_sim().map_err(|e| FmiError::failed(e.message))?;
        if let Some(sim) = &mut self.sim {
            sim.exit_initialization();
        }
        self.invalidate_outputs();
        let calc = self.sim.as_ref().map(|s| s.calculated());
        self.values.calculated = calc;
        self.mode = Mode::StepComplete;
        Ok(())
    }

    /// `fmi3EnterInitializationMode`: FMI 2's fmi2SetupExperiment and
    /// fmi2EnterInitializationMode in one call.
    pub fn enter_initialization_mode3(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        self.setup_experiment(tolerance, start, stop)?;
        self.enter_initialization_mode()
    }

    /// `fmi3EnterConfigurationMode` (from Instantiated: structural parameters may be set).
    pub fn enter_configuration_mode(&mut self) -> FmiResult {
        self.mode = Mode::ConfigurationMode;
        Ok(())
    }

    /// `fmi3ExitConfigurationMode`: back to Instantiated.
    pub fn exit_configuration_mode(&mut self) -> FmiResult {
        self.mode = Mode::Instantiated;
        Ok(())
    }

    /// The inputs output `vr` depends on within a communication point
    /// (`fmi3GetVariableDependencies`: the `<ModelStructure>` dependencies).
    pub fn dependencies(&self, vr: u32) -> FmiResult<Vec<&'static Variable>> {
        let v = self
            .flavour()
            .by_value_reference(vr)
            .ok_or_else(|| FmiError::usage(format!("unknown value reference {vr}")))?;
        if v.causality != Causality::Output {
            return Err(FmiError::usage(format!(
                "'{}' is {} {}: dependencies are given for outputs",
                v.name,
                article(v.causality.as_str()),
                v.causality.as_str()
            )));
        }
        Ok(super::model_description::feedthrough_inputs(
            self.kind,
            self.flavour().variables(),
            v.name,
        ))
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> FmiResult {
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: as freshly instantiated (parameters at their start values, time 0, no
    /// model); callbacks, resource location and log settings are kept.
    pub fn reset(&mut self) -> FmiResult {
        self.mode = Mode::Instantiated;
        self.values = Values::new(self.kind);
        self.sim = None;
        self.invalidate_outputs();
        self.strings.clear();
        self.event("reset: back to the state after instantiation");
        Ok(())
    }

    fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    /// Builds the model from the current parameters if there is none, and pushes the inputs.
    fn ensure_sim(&mut self) -> FmiResult {
        if self.sim.is_some() {
            return Ok(());
        }
        // fmi2SetupExperiment's tolerance, when defined, goes to the model's parameters as the
        // model says (RotorDrop: the adaptive method's relative tolerance).
        let (params, tolerance_event) = model_params(self.kind, &self.values)?;
        if let Some(e) = tolerance_event {
            self.event(&e);
        }
        let mut sim = (self.kind.build)(&params, self.resource_dir(), self.values.start_time)
            .map_err(|e| FmiError::usage(format!("the model cannot be built: {e}")))?;
        for (i, spec) in self.kind.vocabulary.inputs.iter().enumerate() {
            sim.set_input(i, self.values.inputs[i])
                .map_err(|e| FmiError::usage(format!("input '{}': {e}", spec.name)))?;
        }
        self.event(&format!(
            "model built at t = {:?} s",
            self.values.start_time
        ));
        for w in sim.warnings() {
            self.log(fmi2Status_fmi2Warning, Category::StatusWarning, w);
        }
        self.sim = Some(sim);
        self.invalidate_outputs();
        if let Err(e) = self.check_structural() {
            self.sim = None;
            return Err(e);
        }
        Ok(())
    }

    /// Parameters changed: the model and the cached calculated parameters are stale.
    fn invalidate_model(&mut self) {
        self.sim = None;
        self.invalidate_outputs();
        self.values.calculated = None;
    }

    fn calculated(&mut self) -> FmiResult<&[f64]> {
        if self.values.calculated.is_none() {
            let c = match &self.sim {
                Some(sim) => sim.calculated(),
                None => (self.kind.calculated)(&self.values.params, self.resource_dir())
                    .map_err(|e| FmiError::usage(format!("calculated parameters: {e}")))?,
            };
            let n = self.kind.vocabulary.calculated.len();
            if c.len() != n {
                return Err(FmiError::failed(format!(
                    "the model returned {} calculated parameters, expected {n}",
                    c.len()
                )));
            }
            self.values.calculated = Some(c);
        }
        Ok(self.values.calculated.as_deref().unwrap_or(&[]))
    }

    /// Marks the cached outputs stale, keeping their storage for reuse.
    fn invalidate_outputs(&mut self) {
        if let Some(v) = self.outputs.take() {
            self.output_buffer = v;
        }
    }

    fn outputs(&mut self) -> FmiResult<&[f64]> {
        if self.outputs.is_none() {
            self.ensure_sim()?;
            // Reuse the previous step's buffer: no allocation per communication step.
            let mut out = std::mem::take(&mut self.output_buffer);
            out.resize(self.kind.vocabulary.outputs.len(), 0.0);
            if let Some(sim) = &self.sim {
                sim.outputs(&mut out);
            }
            self.outputs = Some(out);
        }
        Ok(self.outputs.as_deref().unwrap_or(&[]))
    }

    fn lookup(&self, vr: u32, access: Access) -> FmiResult<&'static Variable> {
        let v = self
            .flavour()
            .by_value_reference(vr)
            .ok_or_else(|| FmiError::usage(format!("unknown value reference {vr}")))?;
        if v.ty.access(self.version) != access {
            let ty = match self.version {
                Version::Fmi2 => v.ty.element(),
                Version::Fmi3 => v.ty.element3(),
            };
            return Err(FmiError::usage(format!(
                "value reference {vr} ('{}') is of type {ty}, not {access:?}",
                v.name
            )));
        }
        Ok(v)
    }

    /// The value of a scalar Real variable (finite, or an error naming it).
    fn real_value(&mut self, v: &Variable) -> FmiResult<f64> {
        let x = match v.source {
            Source::Parameter(i) => match self.values.params.value(i) {
                Value::Real(x) => *x,
                other => return Err(FmiError::failed(format!("'{}' holds {other:?}", v.name))),
            },
            Source::Calculated(i) => self.calculated()?[i],
            Source::Input(i) => self.values.inputs[i],
            Source::Output(i) => self.outputs()?[i],
            Source::Time => self.time(),
            Source::Array(_) | Source::Structural(_) => {
                return Err(FmiError::failed(format!(
                    "'{}' is not a scalar Real",
                    v.name
                )))
            }
        };
        if !x.is_finite() {
            return Err(FmiError::failed(format!(
                "'{}' is not finite ({x})",
                v.name
            )));
        }
        Ok(x)
    }

    /// The length of array variable `v` (its structural parameter's value); 1 for a scalar.
    fn length(&self, v: &Variable) -> usize {
        match v.source {
            Source::Array(i) => {
                let dim = self.kind.vocabulary.arrays[i].dimension;
                self.values.structural[dim] as usize
            }
            _ => 1,
        }
    }

    /// `fmi2GetReal`; FMI 3's `fmi3GetFloat64`, where `out` holds all elements of the arrays
    /// among `vrs` (each in its length) and its length must be their total.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        let mut k = 0;
        for &vr in vrs {
            let v = self.lookup(vr, Access::Real)?;
            let n = self.length(v);
            let total = out.len();
            let slot = out.get_mut(k..k + n).ok_or_else(|| {
                FmiError::usage(format!(
                    "nValues = {total} is too small for the variables asked for ('{}' has {n} values)",
                    v.name
                ))
            })?;
            match v.source {
                Source::Array(i) => {
                    self.ensure_sim()?;
                    self.check_structural()?;
                    if let Some(sim) = &self.sim {
                        sim.array(i, slot);
                    }
                    if let Some(x) = slot.iter().find(|x| !x.is_finite()) {
                        return Err(FmiError::failed(format!("'{}' holds {x}", v.name)));
                    }
                }
                _ => slot[0] = self.real_value(v)?,
            }
            k += n;
        }
        if k != out.len() {
            return Err(FmiError::usage(format!(
                "nValues = {} but the variables asked for have {k} values",
                out.len()
            )));
        }
        Ok(())
    }

    /// The value of an Integer or Enumeration variable (FMI 3: Int32 or Int64).
    fn integer_value(&self, v: &Variable) -> FmiResult<i32> {
        match v.source_value(&self.values) {
            Some(Value::Integer(i)) => Ok(*i),
            _ => Err(FmiError::failed(format!(
                "'{}' has no Integer value",
                v.name
            ))),
        }
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables), `fmi3GetInt32` (Int32).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = self.integer_value(self.lookup(vr, Access::Integer)?)?;
        }
        Ok(())
    }

    /// `fmi3GetInt64`: enumerations.
    pub fn get_int64(&mut self, vrs: &[u32], out: &mut [i64]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = self.integer_value(self.lookup(vr, Access::Int64)?)? as i64;
        }
        Ok(())
    }

    /// `fmi3GetUInt64`: structural parameters.
    pub fn get_uint64(&mut self, vrs: &[u32], out: &mut [u64]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.lookup(vr, Access::UInt64)?;
            out[k] = match v.source {
                Source::Structural(i) => self.values.structural[i],
                _ => return Err(FmiError::failed(format!("'{}' is not UInt64", v.name))),
            };
        }
        Ok(())
    }

    /// The value of a Boolean variable.
    fn boolean_value(&mut self, vr: u32) -> FmiResult<bool> {
        let v = self.lookup(vr, Access::Boolean)?;
        Ok(match v.source {
            Source::Parameter(i) => match self.values.params.value(i) {
                Value::Boolean(b) => *b,
                other => return Err(FmiError::failed(format!("'{}' holds {other:?}", v.name))),
            },
            Source::Input(i) => self.values.inputs[i] != 0.0,
            Source::Output(i) => self.outputs()?[i] != 0.0,
            _ => return Err(FmiError::failed(format!("'{}' is not Boolean", v.name))),
        })
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = self.boolean_value(vr)? as fmi2Boolean;
        }
        Ok(())
    }

    /// `fmi3GetBoolean` (a C `bool`).
    pub fn get_bool(&mut self, vrs: &[u32], out: &mut [bool]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = self.boolean_value(vr)?;
        }
        Ok(())
    }

    /// `fmi2GetString`, `fmi3GetString`: the pointers stay valid until the next get of a String
    /// on this instance.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [fmi2String]) -> FmiResult {
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let v = self.lookup(vr, Access::String)?;
            match v.source_value(&self.values) {
                Some(Value::String(s)) => strings.push(c_string(s)),
                _ => {
                    return Err(FmiError::failed(format!(
                        "'{}' has no String value",
                        v.name
                    )))
                }
            }
        }
        self.strings = strings;
        for (k, s) in self.strings.iter().enumerate() {
            out[k] = s.as_ptr();
        }
        Ok(())
    }

    /// May `v` be set in the current mode? (FMI 2.0 §2.2.7, FMI 3.0 §2.3.4: fixed parameters
    /// before initialization ends, structural parameters in Instantiated and Configuration
    /// Mode, inputs also at communication points; calculated parameters, outputs and the
    /// independent variable never.)
    fn check_settable(&self, v: &Variable) -> FmiResult {
        let ok = match v.causality {
            Causality::Parameter => {
                matches!(self.mode, Mode::Instantiated | Mode::InitializationMode)
            }
            Causality::StructuralParameter => {
                matches!(self.mode, Mode::Instantiated | Mode::ConfigurationMode)
            }
            Causality::Input => matches!(
                self.mode,
                Mode::Instantiated | Mode::InitializationMode | Mode::StepComplete
            ),
            Causality::CalculatedParameter | Causality::Output | Causality::Independent => {
                return Err(FmiError::usage(format!(
                    "'{}' is {} {} and cannot be set",
                    v.name,
                    article(v.causality.as_str()),
                    v.causality.as_str()
                )))
            }
        };
        if ok {
            Ok(())
        } else {
            Err(FmiError::usage(format!(
                "'{}' is a fixed {} and cannot be set in state {:?}",
                v.name,
                v.causality.as_str(),
                self.mode
            )))
        }
    }

    /// Sets several variables at once, atomically: all are checked (value reference, type,
    /// settable now, finite, parameter range via `ParamValues::set_index`) before any changes.
    fn set_values(&mut self, access: Access, items: Vec<(u32, Value)>) -> FmiResult {
        let mut params: Option<ParamValues> = None;
        let mut inputs = self.values.inputs.clone();
        let mut touched_inputs = Vec::new();
        for (vr, value) in items {
            let v = self.lookup(vr, access)?;
            self.check_settable(v)?;
            match v.source {
                Source::Parameter(i) => {
                    let p = params.get_or_insert_with(|| self.values.params.clone());
                    p.set_index(i, value).map_err(|e| FmiError::usage(e.0))?;
                }
                Source::Input(i) => {
                    let x = match value {
                        Value::Real(x) if x.is_finite() => x,
                        Value::Real(x) => {
                            return Err(FmiError::usage(format!(
                                "input '{}' must be finite, got {x}",
                                v.name
                            )))
                        }
                        Value::Boolean(b) => b as u8 as f64,
                        other => {
                            return Err(FmiError::usage(format!(
                                "input '{}' got {other:?}",
                                v.name
                            )))
                        }
                    };
                    inputs[i] = x;
                    touched_inputs.push(i);
                }
                _ => unreachable!("checked by check_settable and lookup"),
            }
        }
        if let Some(p) = params {
            if p != self.values.params {
                self.values.params = p;
                self.invalidate_model();
            }
        }
        if let Some(sim) = &mut self.sim {
            let specs = self.kind.vocabulary.inputs;
            for &i in &touched_inputs {
                sim.set_input(i, inputs[i])
                    .map_err(|e| FmiError::usage(format!("input '{}': {e}", specs[i].name)))?;
            }
            if !touched_inputs.is_empty() {
                self.invalidate_outputs();
            }
        }
        self.values.inputs = inputs;
        Ok(())
    }

    /// `fmi2SetReal`, `fmi3SetFloat64` (no array is settable: `values` has one per vr).
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Real(x)))
            .collect();
        self.set_values(Access::Real, items)
    }

    /// `fmi2SetInteger`, `fmi3SetInt32`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Integer(x)))
            .collect();
        self.set_values(Access::Integer, items)
    }

    /// `fmi3SetInt64`: enumerations (an item index out of i32 is out of range anyway).
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> FmiResult {
        let mut items = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let i = i32::try_from(x).map_err(|_| {
                FmiError::usage(format!("value {x} for value reference {vr} is not an item"))
            })?;
            items.push((vr, Value::Integer(i)));
        }
        self.set_values(Access::Int64, items)
    }

    /// `fmi3SetUInt64`: structural parameters, checked against their range, all or nothing.
    pub fn set_uint64(&mut self, vrs: &[u32], values: &[u64]) -> FmiResult {
        let mut structural = self.values.structural.clone();
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.lookup(vr, Access::UInt64)?;
            self.check_settable(v)?;
            let Source::Structural(i) = v.source else {
                return Err(FmiError::failed(format!("'{}' is not UInt64", v.name)));
            };
            let spec = &self.kind.vocabulary.structural[i];
            if !(spec.min..=spec.max).contains(&x) {
                return Err(FmiError::usage(format!(
                    "'{}' = {x} is not in [{}, {}]",
                    spec.name, spec.min, spec.max
                )));
            }
            structural[i] = x;
        }
        if structural != self.values.structural {
            self.values.structural = structural;
            self.invalidate_model();
        }
        Ok(())
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[fmi2Boolean]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Boolean(x != 0)))
            .collect();
        self.set_values(Access::Boolean, items)
    }

    /// `fmi3SetBoolean` (a C `bool`).
    pub fn set_bool(&mut self, vrs: &[u32], values: &[bool]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Boolean(x)))
            .collect();
        self.set_values(Access::Boolean, items)
    }

    /// `fmi2SetString`, `fmi3SetString` (`None`: a NULL string, rejected).
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> FmiResult {
        let mut items = Vec::with_capacity(vrs.len());
        for (&vr, s) in vrs.iter().zip(values) {
            let s = s.ok_or_else(|| {
                FmiError::usage(format!("value for value reference {vr} is NULL"))
            })?;
            items.push((vr, Value::String(s.to_string())));
        }
        self.set_values(Access::String, items)
    }

    /// FMI 3: the structural parameters must describe the built model (the arrays' lengths).
    fn check_structural(&self) -> FmiResult {
        if self.version != Version::Fmi3 {
            return Ok(());
        }
        let Some(sim) = &self.sim else {
            return Ok(());
        };
        for (i, actual) in sim.structural().into_iter().enumerate() {
            let set = self.values.structural[i];
            if set != actual {
                let spec = &self.kind.vocabulary.structural[i];
                return Err(FmiError::usage(format!(
                    "structural parameter '{}' = {set}, but the model built from the parameters has {actual}: set '{}' to {actual} (in Instantiated or Configuration Mode)",
                    spec.name, spec.name
                )));
            }
        }
        Ok(())
    }

    /// Current time of the model [s].
    pub fn time(&self) -> f64 {
        self.sim
            .as_ref()
            .map(|s| s.time())
            .unwrap_or(self.values.start_time)
    }

    /// `fmi2DoStep`: from `t` (within [`TIME_TOLERANCE`] of the FMU's time) to exactly `t + h`.
    /// The model is integrated in time since the start (`Model::step_elapsed_to`): it
    /// advances by `h` itself, so that a start time of 1e12 s gives the same trajectory as 0.
    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        #[cfg(test)]
        super::fault_tests::inject_panic();
        if !(h > 0.0 && h.is_finite()) {
            return Err(FmiError::usage(format!(
                "communicationStepSize must be > 0 and finite, got {h:?}"
            )));
        }
        let now = self.time();
        if !t.is_finite() || (t - now).abs() > time_tolerance(now) {
            return Err(FmiError::usage(format!(
                "currentCommunicationPoint {t:?} s does not match the FMU's time {now:?} s (tolerance {:?} s)",
                time_tolerance(now)
            )));
        }
        let start = self.values.start_time;
        let stop = self.values.stop_time;
        self.invalidate_outputs();
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| FmiError::failed("no model (internal)"))?;
        let tau = sim.elapsed();
        let mut tau_target = tau + h;
        let target = start + tau_target;
        if let Some(stop) = stop {
            let tau_stop = stop - start;
            if tau_target > tau_stop + time_tolerance(stop) {
                return Err(FmiError::usage(format!(
                    "step to {target:?} s would pass the stop time {stop:?} s"
                )));
            }
            tau_target = tau_target.min(tau_stop.max(tau));
        }
        let was_latched = sim.latched();
        match sim.step_elapsed_to(tau_target) {
            Ok(()) => {
                self.values.last_successful_time = sim.time();
                self.values.last_step_status = fmi2Status_fmi2OK;
            }
            Err(StepError::Discard(m)) => {
                self.values.last_successful_time = sim.time();
                self.values.terminated = true;
                self.values.last_step_status = fmi2Status_fmi2Discard;
                return Err(FmiError::discard(
                    format!("{m}; last successful time {:?} s", sim.time()),
                    Some(Mode::StepFailed),
                ));
            }
            Err(StepError::Refused(m)) => {
                // Refused before any work (e.g. more steps than solver.maxStepsPerCall): the
                // instance is unchanged and the master may retry with a shorter step.
                return Err(FmiError::usage(m));
            }
            Err(StepError::Failed(e)) => {
                self.values.last_step_status = fmi2Status_fmi2Error;
                return Err(FmiError::failed(format!(
                    "step to {target:?} s failed: {e}"
                )));
            }
        }
        // Read what is needed from the cached outputs without copying them (no allocation here
        // beyond the cache itself).
        let latched_now = self.sim.as_ref().is_some_and(|s| s.latched());
        let bad = self
            .outputs()?
            .iter()
            .enumerate()
            .find(|(_, x)| !x.is_finite())
            .map(|(i, &x)| (i, x));
        if let Some((i, x)) = bad {
            self.values.last_step_status = fmi2Status_fmi2Error;
            return Err(FmiError::failed(format!(
                "output '{}' is {x} at t = {target:?} s",
                self.kind.vocabulary.outputs[i].name
            )));
        }
        if !was_latched && latched_now {
            self.event(&format!(
                "{} in the step to t = {target:?} s",
                self.kind.latch_event
            ));
        }
        Ok(())
    }

    /// `fmi2GetStatus(fmi2DoStepStatus)`.
    pub fn do_step_status(&self) -> fmi2Status {
        self.values.last_step_status
    }

    /// The whole instance as values (an FMU state).
    pub fn snapshot(&self) -> super::fmu_state::FmuState {
        super::fmu_state::FmuState::new(
            self.mode,
            self.values.clone(),
            self.sim.as_ref().map(|s| s.save_state()),
        )
    }

    /// Restores a snapshot (rebuilding the model if it was built with other parameters).
    pub fn restore(&mut self, s: &super::fmu_state::FmuState) -> FmiResult {
        // All or nothing: a state that does not fit is refused with the instance unchanged
        // (a rebuilt model only replaces the current one once the state is in it).
        if let Some(state) = &s.sim {
            // The model's time since the start must be where the state says the FMU is.
            let tau = (self.kind.saved_elapsed)(state);
            let (t, last) = (s.values.start_time + tau, s.values.last_successful_time);
            if !(tau.is_finite() && (t - last).abs() <= time_tolerance(last)) {
                return Err(FmiError::usage(format!(
                    "FMU state: the model is {tau:?} s after the start {:?} s, but the last successful time is {last:?} s",
                    s.values.start_time
                )));
            }
            if let Some(stop) = s.values.stop_time {
                if t > stop + time_tolerance(stop) {
                    return Err(FmiError::usage(format!(
                        "FMU state: time {t:?} s is past the stop time {stop:?} s"
                    )));
                }
            }
        }
        match &s.sim {
            None => self.sim = None,
            Some(state) => {
                let (params, _) = model_params(self.kind, &s.values)?;
                // The model integrates in time since its start: reuse it only if it was built
                // with the same parameters and the same start time.
                let reuse = self.sim.as_ref().is_some_and(|sim| {
                    *sim.params() == params
                        && sim.start_time().to_bits() == s.values.start_time.to_bits()
                });
                let misfit =
                    |e: String| FmiError::usage(format!("FMU state does not fit the model: {e}"));
                match (&mut self.sim, reuse) {
                    (Some(sim), true) => sim.restore_state(state).map_err(misfit)?,
                    _ => {
                        let mut sim =
                            (self.kind.build)(&params, self.resource_dir(), s.values.start_time)
                                .map_err(|e| {
                                    FmiError::usage(format!(
                                        "FMU state: the model cannot be rebuilt: {e}"
                                    ))
                                })?;
                        sim.restore_state(state).map_err(misfit)?;
                        self.sim = Some(sim);
                    }
                }
            }
        }
        self.values = s.values.clone();
        self.mode = s.mode;
        self.invalidate_outputs();
        self.event(&format!(
            "FMU state restored (state {:?}, t = {:?} s)",
            self.mode,
            self.time()
        ));
        Ok(())
    }
}

impl Variable {
    /// The stored value of a parameter (what fmi2GetInteger/String read).
    fn source_value<'a>(&self, values: &'a Values) -> Option<&'a Value> {
        match self.source {
            Source::Parameter(i) => Some(values.params.value(i)),
            _ => None,
        }
    }
}

/// A non-empty instance name.
fn instance_name(name: Option<&str>) -> Result<&str, String> {
    name.filter(|n| !n.is_empty())
        .ok_or_else(|| "instanceName is NULL or empty".to_string())
}

/// The FMU of `version` whose GUID (FMI 3: instantiation token) is `token`.
fn by_token(version: Version, token: Option<&str>) -> Result<Flavour, String> {
    let what = match version {
        Version::Fmi2 => "GUID",
        Version::Fmi3 => "instantiationToken",
    };
    let token = token.ok_or_else(|| format!("{what} is NULL"))?;
    let flavours = || {
        models::KINDS.iter().filter_map(move |k| match version {
            Version::Fmi2 => Some(k.fmi2()),
            Version::Fmi3 => k.fmi3(),
        })
    };
    flavours().find(|f| f.token() == token).ok_or_else(|| {
        let known: Vec<String> = flavours()
            .map(|f| format!("{} '{}'", f.identifier(), f.token()))
            .collect();
        format!(
            "{what} '{token}' matches none of this binary's FMI {} models ({}): modelDescription.xml and binary from different builds?",
            match version {
                Version::Fmi2 => 2,
                Version::Fmi3 => 3,
            },
            known.join(", ")
        )
    })
}

/// "a" or "an" before `word` (by its first letter: the causality names need no more).
fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

/// The parameters the model is built with: the instance's, with fmi2SetupExperiment's tolerance
/// (when defined) applied as the model says; and what to log about that tolerance.
fn model_params(kind: &ModelKind, values: &Values) -> FmiResult<(ParamValues, Option<String>)> {
    let mut params = values.params.clone();
    let event = match values.tolerance {
        Some(tol) => Some((kind.apply_tolerance)(&mut params, tol).map_err(FmiError::usage)?),
        None => None,
    };
    Ok((params, event))
}

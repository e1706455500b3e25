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
use super::model::{Model, ModelKind, StepError};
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

/// The logger callback with what it needs, copied from `fmi2CallbackFunctions`.
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    name: CString,
    enabled: [bool; N_CATEGORIES],
}

impl Logger {
    fn new(functions: &fmi2CallbackFunctions, name: &str, logging_on: bool) -> Self {
        let mut enabled = [logging_on; N_CATEGORIES];
        // Warnings, discards and errors are reported unless a category list switches them off
        // explicitly: a discarded step or a near-unstable step size must say why even when the
        // importer did not ask for debug logging (fmpy's default).
        enabled[Category::StatusWarning as usize] = true;
        enabled[Category::StatusDiscard as usize] = true;
        enabled[Category::StatusError as usize] = true;
        enabled[Category::StatusFatal as usize] = true;
        Self {
            callback: functions.logger,
            environment: functions.componentEnvironment,
            name: c_string(name),
            enabled,
        }
    }

    fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.enabled[category as usize] {
            return;
        }
        if let Some(cb) = self.callback {
            let msg = c_string(message);
            let cat = c_string(category.name());
            // SAFETY: the importer's logger, called printf-style with "%s" and one string.
            unsafe {
                cb(
                    self.environment,
                    self.name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            };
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
        }
    }
}

/// One FMU instance.
pub struct Instance {
    /// The model, chosen by GUID at instantiation.
    kind: &'static ModelKind,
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

    /// Logs through the importer's logger if the category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    fn event(&self, message: &str) {
        self.log(fmi2Status_fmi2OK, Category::Events, message);
    }

    /// Logs an instantiation failure (before an instance exists).
    pub fn log_without_instance(
        functions: &fmi2CallbackFunctions,
        name: Option<&str>,
        message: &str,
    ) {
        Logger::new(functions, name.unwrap_or("(null)"), false).log(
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
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return Err("instanceName is NULL or empty".into());
        };
        let kind = match fmu_guid {
            None => return Err("fmuGUID is NULL".into()),
            Some(g) => models::by_guid(g).ok_or_else(|| {
                let known: Vec<String> = models::KINDS
                    .iter()
                    .map(|k| format!("{} '{}'", k.identifier(), k.guid()))
                    .collect();
                format!(
                    "GUID '{g}' matches none of this binary's models ({}): modelDescription.xml and binary from different builds?",
                    known.join(", ")
                )
            })?,
        };
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return Err(format!(
                "fmuType {fmu_type} is not supported: {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                kind.identifier()
            ));
        }
        // An unusable resource location is a warning, not a failure: the instance runs with
        // the built-in rotor files (and an absolute rotor.file), and the log says so.
        let (resource_dir, resource_warning) = match resource_location {
            None | Some("") => (None, None),
            Some(u) => match uri::file_uri_to_path(u) {
                Ok(p) if p.is_dir() => (Some(p), None),
                Ok(p) => (
                    None,
                    Some(format!(
                        "resource location '{u}' is not a folder ({} does not exist or is not a directory)",
                        p.display()
                    )),
                ),
                Err(e) => (None, Some(e)),
            },
        };
        let inst = Box::new(Instance {
            kind,
            logger: Logger::new(functions, name, logging_on),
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
            inst.log(
                fmi2Status_fmi2Warning,
                Category::StatusWarning,
                &format!(
                    "fmi2Instantiate: {w}: no resources folder{}",
                    if kind.resource_folder.is_some() {
                        "; rotor.file must be a built-in rotor name or an absolute path"
                    } else {
                        ""
                    }
                ),
            );
        }
        Ok(inst)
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
            .kind
            .by_value_reference(vr)
            .ok_or_else(|| FmiError::usage(format!("unknown value reference {vr}")))?;
        if v.ty.access() != access {
            return Err(FmiError::usage(format!(
                "value reference {vr} ('{}') is of type {}, not {access:?}",
                v.name,
                v.ty.element()
            )));
        }
        Ok(v)
    }

    /// The value of a Real variable (finite, or an error naming it).
    fn real_value(&mut self, v: &Variable) -> FmiResult<f64> {
        let x = match v.source {
            Source::Parameter(i) => match self.values.params.value(i) {
                Value::Real(x) => *x,
                other => return Err(FmiError::failed(format!("'{}' holds {other:?}", v.name))),
            },
            Source::Calculated(i) => self.calculated()?[i],
            Source::Input(i) => self.values.inputs[i],
            Source::Output(i) => self.outputs()?[i],
        };
        if !x.is_finite() {
            return Err(FmiError::failed(format!(
                "'{}' is not finite ({x})",
                v.name
            )));
        }
        Ok(x)
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.lookup(vr, Access::Real)?;
            out[k] = self.real_value(v)?;
        }
        Ok(())
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.lookup(vr, Access::Integer)?;
            out[k] = match v.source_value(&self.values) {
                Some(Value::Integer(i)) => *i,
                _ => {
                    return Err(FmiError::failed(format!(
                        "'{}' has no Integer value",
                        v.name
                    )))
                }
            };
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> FmiResult {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.lookup(vr, Access::Boolean)?;
            let b = match v.source {
                Source::Parameter(i) => match self.values.params.value(i) {
                    Value::Boolean(b) => *b,
                    other => return Err(FmiError::failed(format!("'{}' holds {other:?}", v.name))),
                },
                Source::Input(i) => self.values.inputs[i] != 0.0,
                Source::Output(i) => self.outputs()?[i] != 0.0,
                Source::Calculated(_) => {
                    return Err(FmiError::failed(format!("'{}' is not Boolean", v.name)))
                }
            };
            out[k] = b as fmi2Boolean;
        }
        Ok(())
    }

    /// `fmi2GetString`: the pointers stay valid until the next fmi2GetString on this instance.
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

    /// May `v` be set in the current mode? (FMI 2.0 §2.2.7: fixed parameters before
    /// initialization ends, inputs also at communication points, calculated parameters and
    /// outputs never.)
    fn check_settable(&self, v: &Variable) -> FmiResult {
        let ok = match v.causality {
            Causality::Parameter => {
                matches!(self.mode, Mode::Instantiated | Mode::InitializationMode)
            }
            Causality::Input => matches!(
                self.mode,
                Mode::Instantiated | Mode::InitializationMode | Mode::StepComplete
            ),
            Causality::CalculatedParameter | Causality::Output => {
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
                Source::Calculated(_) | Source::Output(_) => {
                    unreachable!("checked by check_settable")
                }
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

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Real(x)))
            .collect();
        self.set_values(Access::Real, items)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        let items = vrs
            .iter()
            .zip(values)
            .map(|(&vr, &x)| (vr, Value::Integer(x)))
            .collect();
        self.set_values(Access::Integer, items)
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

    /// `fmi2SetString` (`None`: a NULL string, rejected).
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

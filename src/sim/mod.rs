//! The drop model composed from the rotor, the bearings and the contacts, its parameter vocabulary
//! ([`vars`]) and the native runner. Knows nothing of FMI.

pub mod vars;

use std::fmt;
use std::path::Path;

use vars::{ParamError, ParamValues, CALCULATED, INPUTS, OUTPUTS};

/// Anything that stops a model from being built or advanced. The message names the cause (and,
/// for integration failures, the time).
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// A parameter name or value is wrong.
    Param(ParamError),
    /// The rotor file cannot be read or is invalid.
    Rotor(String),
    /// A model part rejected its data.
    Model(String),
    /// The integrator failed at `time`; the state is that of the last successful time.
    Integration { time: f64, cause: String },
    /// An argument to a call is wrong (time going backwards, a state vector of the wrong size...).
    Usage(String),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Param(e) => write!(f, "{e}"),
            SimError::Rotor(e) => write!(f, "rotor: {e}"),
            SimError::Model(e) => write!(f, "{e}"),
            SimError::Integration { time, cause } => {
                write!(f, "integration failed at t = {time:.9} s: {cause}")
            }
            SimError::Usage(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ParamError> for SimError {
    fn from(e: ParamError) -> Self {
        SimError::Param(e)
    }
}

/// INTERIM: the API of the drop model, with a placeholder body (time only, zero outputs) so that the
/// FMI layer can be developed against it while the dynamics are written. Replaced by the real model
/// before anything is called done.
pub struct Simulation {
    params: ParamValues,
    time: f64,
    inputs: [f64; 4],
    drop_requested: bool,
}

impl Simulation {
    /// Builds the model from the parameters. `resource_dir` is where relative rotor file names are
    /// looked up (the FMU's resources folder); `start_time` is the initial time.
    pub fn new(
        params: &ParamValues,
        resource_dir: Option<&Path>,
        start_time: f64,
    ) -> Result<Self, SimError> {
        let _ = resource_dir;
        Ok(Self {
            params: params.clone(),
            time: start_time,
            inputs: [0.0; 4],
            drop_requested: false,
        })
    }

    /// The parameters the model was built with.
    pub fn params(&self) -> &ParamValues {
        &self.params
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets a Real input (index into [`INPUTS`]); held constant over the next steps.
    pub fn set_input(&mut self, index: usize, value: f64) -> Result<(), SimError> {
        if index >= 4 || INPUTS[index].boolean {
            return Err(SimError::Usage(format!(
                "input {index} is not a Real input"
            )));
        }
        if !value.is_finite() {
            return Err(SimError::Usage(format!(
                "input '{}' must be finite, got {value}",
                INPUTS[index].name
            )));
        }
        self.inputs[index] = value;
        Ok(())
    }

    /// Sets the Boolean drop trigger; once true the drop latches.
    pub fn set_drop(&mut self, value: bool) {
        self.drop_requested |= value;
    }

    /// Advances to `t_end` exactly.
    pub fn step_to(&mut self, t_end: f64) -> Result<(), SimError> {
        if !(t_end >= self.time) {
            return Err(SimError::Usage(format!(
                "cannot step from t = {} back to {t_end}",
                self.time
            )));
        }
        self.time = t_end;
        Ok(())
    }

    /// Writes all outputs, indexed like [`OUTPUTS`] (Booleans as 0.0/1.0), into `out`.
    pub fn outputs(&self, out: &mut [f64]) {
        debug_assert_eq!(out.len(), OUTPUTS.len());
        out.fill(0.0);
        out[vars::Output::DROPPED as usize] = if self.drop_requested { 1.0 } else { 0.0 };
    }

    /// The calculated parameters, indexed like [`CALCULATED`].
    pub fn calculated(&self) -> Vec<f64> {
        vec![0.0; CALCULATED.len()]
    }

    /// The whole dynamic state as values (for FMU get/set and serialization).
    pub fn save_state(&self) -> Vec<f64> {
        let mut v = vec![self.time];
        v.extend_from_slice(&self.inputs);
        v.push(if self.drop_requested { 1.0 } else { 0.0 });
        v
    }

    /// Restores a state from [`Simulation::save_state`] of a model built with the same parameters.
    pub fn restore_state(&mut self, s: &[f64]) -> Result<(), SimError> {
        if s.len() != 6 {
            return Err(SimError::Usage(format!(
                "state has {} values, expected 6",
                s.len()
            )));
        }
        self.time = s[0];
        self.inputs.copy_from_slice(&s[1..5]);
        self.drop_requested = s[5] != 0.0;
        Ok(())
    }
}

/// The calculated parameters for a parameter set, without building the time-domain model (for an
/// FMU in initialization mode).
pub fn calculated_parameters(
    params: &ParamValues,
    resource_dir: Option<&Path>,
) -> Result<Vec<f64>, SimError> {
    Ok(Simulation::new(params, resource_dir, 0.0)?.calculated())
}

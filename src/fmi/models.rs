//! The two models this library serves through the one FMI layer: RotorDrop (the drop model,
//! [`crate::sim::Simulation`]) and AmbController (the native AMB controller,
//! [`crate::amb::Controller`]). Each is a [`ModelKind`] and a [`Model`] impl, thin glue only.
//!
//! Why one library for both: the FMI layer (guard, registry, state machine, FMU states, the
//! variable-table-to-XML generator) exists once, and both FMUs ship the same binary under their
//! own `modelIdentifier`; `fmi2Instantiate` picks the model by the GUID the importer passes, so
//! an importer that loads both FMUs (two `dlopen`s of two files) gets two independent copies.

use super::model::{model_statics, Fmi3Tables, Model, ModelKind, StepError, Version};
use super::model_description::{DEFAULT_START_TIME, DEFAULT_STEP_SIZE, DEFAULT_STOP_TIME};
use crate::amb::{self, Controller};
use crate::sim::vars::{self, ParamValues, Value, INPUTS};
use crate::sim::{calculated_parameters, SimError, Simulation};

/// Every model, in the order their FMUs are built.
pub static KINDS: &[&ModelKind] = &[&ROTORDROP, &AMB_CONTROLLER];

/// The model whose GUID is `guid`.
pub fn by_guid(guid: &str) -> Option<&'static ModelKind> {
    KINDS.iter().copied().find(|k| k.guid() == guid)
}

/// RotorDrop's variable table and GUID (FMI 2).
pub mod rotordrop {
    super::model_statics!(
        crate::sim::vars::VOCABULARY,
        super::Version::Fmi2,
        super::ROTORDROP.fmi2()
    );
}

/// RotorDrop's FMI 3 variable table and instantiation token.
pub mod rotordrop3 {
    super::model_statics!(
        crate::sim::vars::VOCABULARY,
        super::Version::Fmi3,
        super::ROTORDROP.fmi3().expect("RotorDrop has an FMI 3 FMU")
    );
}

/// The AMB controller's variable table and GUID.
pub mod amb_controller {
    super::model_statics!(
        crate::amb::vars::VOCABULARY,
        super::Version::Fmi2,
        super::AMB_CONTROLLER.fmi2()
    );
}

pub static ROTORDROP: ModelKind = ModelKind {
    vocabulary: &vars::VOCABULARY,
    description: "Flexible rotor on active magnetic bearings dropping onto retainer ball bearings (Karkkainen, Sopanen, Mikkola, J. Sound Vib. 306 (2007) 601-617)",
    default_experiment: [DEFAULT_START_TIME, DEFAULT_STOP_TIME, DEFAULT_STEP_SIZE],
    feedthrough: &[("dropped", &["drop"])],
    latch_event: "drop: the AMBs failed",
    description_file: "modelDescription/modelDescription.xml",
    fmi3: Some(Fmi3Tables {
        identifier: "RotorDrop3",
        description_file: "modelDescription/fmi3/modelDescription.xml",
        variables: rotordrop3::variables,
        by_value_reference: rotordrop3::by_value_reference,
        token: rotordrop3::guid,
    }),
    resource_folders: &["resources/rotors", "resources/machines"],
    variables: rotordrop::variables,
    by_value_reference: rotordrop::by_value_reference,
    guid: rotordrop::guid,
    build: |params, resources, start| {
        Ok(Box::new(
            Simulation::new(params, resources, start).map_err(|e| e.to_string())?,
        ))
    },
    calculated: |params, resources| {
        calculated_parameters(params, resources).map_err(|e| e.to_string())
    },
    saved_elapsed: Simulation::saved_elapsed,
    apply_tolerance: rotordrop_tolerance,
};

/// fmi2SetupExperiment's tolerance is the adaptive method's relative tolerance (it overrides
/// solver.tolerance); RK4 has none to apply.
fn rotordrop_tolerance(params: &mut ParamValues, tol: f64) -> Result<String, String> {
    if params.item("solver.method") == "adaptive" {
        params
            .set("solver.tolerance", Value::Real(tol))
            .map_err(|e| format!("fmi2SetupExperiment tolerance: {e}"))?;
        Ok(format!(
            "solver.tolerance = {tol:?} from fmi2SetupExperiment"
        ))
    } else {
        Ok(format!(
            "fmi2SetupExperiment tolerance {tol:?} not used: solver.method = {} has a fixed step",
            params.item("solver.method")
        ))
    }
}

impl Model for Simulation {
    fn params(&self) -> &ParamValues {
        Simulation::params(self)
    }
    fn start_time(&self) -> f64 {
        Simulation::start_time(self)
    }
    fn elapsed(&self) -> f64 {
        Simulation::elapsed(self)
    }
    fn warnings(&self) -> &[String] {
        Simulation::warnings(self)
    }
    fn calculated(&self) -> Vec<f64> {
        Simulation::calculated(self)
    }
    fn set_input(&mut self, index: usize, value: f64) -> Result<(), String> {
        if INPUTS.get(index).is_some_and(|s| s.boolean) {
            // The drop trigger latches: false does nothing.
            if value != 0.0 && index == vars::input::DROP {
                self.set_drop(true);
            }
            Ok(())
        } else {
            Simulation::set_input(self, index, value).map_err(|e| e.to_string())
        }
    }
    fn outputs(&self, out: &mut [f64]) {
        Simulation::outputs(self, out)
    }
    fn step_elapsed_to(&mut self, tau: f64) -> Result<(), StepError> {
        Simulation::step_elapsed_to(self, tau).map_err(|e| match e {
            SimError::Integration { time, cause } => StepError::Discard(format!(
                "integration failed {time:?} s after the start ({cause})"
            )),
            // Refused before any work (e.g. more steps than solver.maxStepsPerCall).
            SimError::Usage(m) => StepError::Refused(m),
            e => StepError::Failed(e.to_string()),
        })
    }
    fn latched(&self) -> bool {
        self.dropped()
    }
    fn array(&self, index: usize, out: &mut [f64]) {
        Simulation::node_array(self, index, out)
    }
    fn structural(&self) -> Vec<u64> {
        vec![self.model().node_z.len() as u64]
    }
    fn save_state(&self) -> Vec<f64> {
        Simulation::save_state(self)
    }
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        Simulation::restore_state(self, state).map_err(|e| e.to_string())
    }
}

pub static AMB_CONTROLLER: ModelKind = ModelKind {
    vocabulary: &amb::vars::VOCABULARY,
    description: "Decentralised sampled PID controller for RotorDrop's two active magnetic bearings: filtered derivative, bias-current linearised actuator F = k_i i + k_s x, current saturation with anti-windup, gravity feed-forward, and a latching power failure",
    default_experiment: [0.0, 0.1, 1e-4],
    feedthrough: &[],
    latch_event: "power failure: the controller's command is off",
    description_file: "modelDescription/AmbController/modelDescription.xml",
    fmi3: None,
    resource_folders: &[],
    variables: amb_controller::variables,
    by_value_reference: amb_controller::by_value_reference,
    guid: amb_controller::guid,
    build: |params, _resources, start| Ok(Box::new(Controller::new(params, start)?)),
    calculated: |params, _resources| Controller::calculated_from(params),
    saved_elapsed: Controller::saved_elapsed,
    apply_tolerance: |_, tol| {
        Ok(format!(
            "fmi2SetupExperiment tolerance {tol:?} not used: the controller is a difference equation"
        ))
    },
};

impl Model for Controller {
    fn params(&self) -> &ParamValues {
        Controller::params(self)
    }
    fn start_time(&self) -> f64 {
        Controller::start_time(self)
    }
    fn elapsed(&self) -> f64 {
        Controller::elapsed(self)
    }
    fn calculated(&self) -> Vec<f64> {
        Controller::calculated_from(Controller::params(self)).unwrap_or_default()
    }
    fn set_input(&mut self, index: usize, value: f64) -> Result<(), String> {
        if index == amb::vars::input::POWER_FAIL {
            self.set_power_fail(value != 0.0);
            Ok(())
        } else {
            self.set_sensor(index, value)
        }
    }
    fn exit_initialization(&mut self) {
        self.initialize()
    }
    fn outputs(&self, out: &mut [f64]) {
        Controller::outputs(self, out)
    }
    fn step_elapsed_to(&mut self, tau: f64) -> Result<(), StepError> {
        Controller::step_elapsed_to(self, tau).map_err(StepError::Refused)
    }
    fn latched(&self) -> bool {
        self.failed()
    }
    fn save_state(&self) -> Vec<f64> {
        Controller::save_state(self)
    }
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        Controller::restore_state(self, state)
    }
}

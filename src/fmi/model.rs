//! What the FMI layer needs of a model: the small trait that separates the one FMI layer (guard,
//! state machine, instance, FMU states, variable table, modelDescription.xml) from the models
//! behind it. This cdylib serves two FMUs, RotorDrop and AmbController ([`super::models`]);
//! `fmi2Instantiate` picks the model whose GUID the importer passes.
//!
//! A model is described once, statically, by a [`ModelKind`] (its vocabulary, its
//! modelDescription.xml facts, how to build one), and each built model is a `Box<dyn Model>`.

use std::path::Path;

use super::variables::Variable;
use crate::sim::vars::{ParamValues, Vocabulary};

/// Why a step did not complete.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// Refused before any work (the model is unchanged): `fmi2Error`, the instance stays usable.
    Refused(String),
    /// Stopped part way, consistent at the time reached: `fmi2Discard`.
    Discard(String),
    /// The model failed: `fmi2Error` and the error state.
    Failed(String),
}

/// One built model in time (the FMI instance's model once the parameters are fixed).
pub trait Model: Send {
    /// The parameters it was built with.
    fn params(&self) -> &ParamValues;
    /// The absolute start time [s].
    fn start_time(&self) -> f64;
    /// The time since the start [s]: models integrate in it, so that a start at 1e12 s steps
    /// like one at 0.
    fn elapsed(&self) -> f64;
    /// The absolute time [s].
    fn time(&self) -> f64 {
        self.start_time() + self.elapsed()
    }
    /// Warnings from building it, logged once.
    fn warnings(&self) -> &[String] {
        &[]
    }
    /// The calculated parameters, in the vocabulary's order.
    fn calculated(&self) -> Vec<f64>;
    /// Sets input `index` (a Boolean as 0/1).
    fn set_input(&mut self, index: usize, value: f64) -> Result<(), String>;
    /// `fmi2ExitInitializationMode`, after the inputs are set.
    fn exit_initialization(&mut self) {}
    /// All outputs, in the vocabulary's order (Booleans as 0/1).
    fn outputs(&self, out: &mut [f64]);
    /// Advances to `tau` [s after the start], exactly.
    fn step_elapsed_to(&mut self, tau: f64) -> Result<(), StepError>;
    /// Array variable `index` of the vocabulary's `arrays` into `out` (its length is the
    /// model's structural value, checked by the caller against [`Model::structural`]).
    fn array(&self, _index: usize, _out: &mut [f64]) {}
    /// The values the vocabulary's structural parameters must have for this model.
    fn structural(&self) -> Vec<u64> {
        Vec::new()
    }
    /// The latching event the model reports (RotorDrop: the drop), if it has one: whether it
    /// has happened.
    fn latched(&self) -> bool {
        false
    }
    /// The dynamic state as numbers (parameters and inputs set through FMI are not in it).
    fn save_state(&self) -> Vec<f64>;
    /// Restores [`Model::save_state`] of a model built with the same parameters and start time,
    /// after checking every field; nothing changes on error.
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String>;
}

/// Builds a model from its parameters at an absolute start time; the second argument is the
/// FMU's resources folder, if there is one.
pub type BuildFn = fn(&ParamValues, Option<&Path>, f64) -> Result<Box<dyn Model>, String>;

/// The FMI version an FMU (and an instance) speaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// What a model's FMI 3 FMU adds to its kind: its own identifier, variable table (the FMI 2
/// one plus the structural parameters and arrays of the vocabulary) and instantiation token.
pub struct Fmi3Tables {
    /// The FMI 3 `modelIdentifier` (its own, so that a tool can load both FMUs side by side).
    pub identifier: &'static str,
    /// The committed copy of its modelDescription.xml.
    pub description_file: &'static str,
    pub variables: fn() -> &'static [Variable],
    pub by_value_reference: fn(u32) -> Option<&'static Variable>,
    /// The `instantiationToken`: a hash of the FMI 3 model description.
    pub token: fn() -> &'static str,
}

/// A model as the FMI layer knows it before one is built.
pub struct ModelKind {
    pub vocabulary: &'static Vocabulary,
    /// `modelName`'s description in modelDescription.xml.
    pub description: &'static str,
    /// `<DefaultExperiment>`: start, stop and step [s].
    pub default_experiment: [f64; 3],
    /// Outputs that depend on inputs within a communication point (direct feedthrough), each
    /// with the inputs it depends on. Every other output depends on no input.
    pub feedthrough: &'static [(&'static str, &'static [&'static str])],
    /// The FMI 3 FMU of this model, if it has one.
    pub fmi3: Option<Fmi3Tables>,
    /// What is logged when [`Model::latched`] becomes true in a step.
    pub latch_event: &'static str,
    /// The committed copy of its modelDescription.xml, from the workspace root (a test checks it
    /// equals the generated one).
    pub description_file: &'static str,
    /// The resource files the FMU ships, from the workspace root (fmu-build): folders whose
    /// files go into `resources/` (flat).
    pub resource_folders: &'static [&'static str],
    /// The variable table ([`model_statics`]).
    pub variables: fn() -> &'static [Variable],
    pub by_value_reference: fn(u32) -> Option<&'static Variable>,
    /// The GUID: a hash of the model description ([`super::model_description`]).
    pub guid: fn() -> &'static str,
    /// Builds the model ([`BuildFn`]).
    pub build: BuildFn,
    /// The calculated parameters without building the model in time (initialization mode).
    pub calculated: fn(&ParamValues, Option<&Path>) -> Result<Vec<f64>, String>,
    /// The time since the start in a saved state (NaN if none), checked before a restore.
    pub saved_elapsed: fn(&[f64]) -> f64,
    /// Applies `fmi2SetupExperiment`'s tolerance to the parameters; the event to log (what it
    /// did, or why it was not used).
    pub apply_tolerance: fn(&mut ParamValues, f64) -> Result<String, String>,
}

/// A model in one FMI version: what an FMU is, and what an instance serves.
#[derive(Clone, Copy)]
pub struct Flavour {
    pub kind: &'static ModelKind,
    pub version: Version,
}

impl Flavour {
    /// The FMU's `modelIdentifier`.
    pub fn identifier(self) -> &'static str {
        match (self.version, &self.kind.fmi3) {
            (Version::Fmi3, Some(t)) => t.identifier,
            _ => self.kind.identifier(),
        }
    }
    pub fn variables(self) -> &'static [Variable] {
        match (self.version, &self.kind.fmi3) {
            (Version::Fmi3, Some(t)) => (t.variables)(),
            _ => self.kind.variables(),
        }
    }
    pub fn by_value_reference(self, vr: u32) -> Option<&'static Variable> {
        match (self.version, &self.kind.fmi3) {
            (Version::Fmi3, Some(t)) => (t.by_value_reference)(vr),
            _ => self.kind.by_value_reference(vr),
        }
    }
    pub fn by_name(self, name: &str) -> Option<&'static Variable> {
        self.variables().iter().find(|v| v.name == name)
    }
    /// The FMI 2 GUID or the FMI 3 instantiation token.
    pub fn token(self) -> &'static str {
        match (self.version, &self.kind.fmi3) {
            (Version::Fmi3, Some(t)) => (t.token)(),
            _ => self.kind.guid(),
        }
    }
    /// The committed copy of this FMU's modelDescription.xml.
    pub fn description_file(self) -> &'static str {
        match (self.version, &self.kind.fmi3) {
            (Version::Fmi3, Some(t)) => t.description_file,
            _ => self.kind.description_file,
        }
    }
}

impl ModelKind {
    /// The model in FMI 2.
    pub fn fmi2(&'static self) -> Flavour {
        Flavour {
            kind: self,
            version: Version::Fmi2,
        }
    }
    /// The model in FMI 3, if it has an FMI 3 FMU.
    pub fn fmi3(&'static self) -> Option<Flavour> {
        self.fmi3.as_ref().map(|_| Flavour {
            kind: self,
            version: Version::Fmi3,
        })
    }

    /// The FMI `modelIdentifier` (the shared library's and the FMU's name).
    pub fn identifier(&self) -> &'static str {
        self.vocabulary.name
    }
    pub fn variables(&self) -> &'static [Variable] {
        (self.variables)()
    }
    pub fn by_value_reference(&self, vr: u32) -> Option<&'static Variable> {
        (self.by_value_reference)(vr)
    }
    pub fn by_name(&self, name: &str) -> Option<&'static Variable> {
        self.variables().iter().find(|v| v.name == name)
    }
    pub fn guid(&self) -> &'static str {
        (self.guid)()
    }
}

/// Defines, in the calling module, `variables()`, `by_value_reference(vr)` and `guid()` of one
/// FMU (a vocabulary in one FMI version): the variable table, a lookup by value reference and the
/// GUID (FMI 3: the instantiation token), each built once per process into static storage
/// (fixed-size arrays, not the heap, so that unloading the library leaves nothing behind).
macro_rules! model_statics {
    ($vocab:path, $version:expr, $flavour:expr) => {
        const N_VARIABLES: usize = $crate::fmi::variables::variable_count(&$vocab, $version);

        /// One more than the largest value reference (the lookup table's length).
        const VR_TABLE_LEN: usize =
            $crate::fmi::variables::max_value_reference(&$vocab) as usize + 1;

        /// The variable table of this FMU.
        pub fn variables() -> &'static [$crate::fmi::variables::Variable] {
            static TABLE: std::sync::OnceLock<[$crate::fmi::variables::Variable; N_VARIABLES]> =
                std::sync::OnceLock::new();
            TABLE.get_or_init(|| {
                $crate::fmi::variables::build_for(&$vocab, $version)
                    .try_into()
                    .unwrap_or_else(|v: Vec<_>| {
                        unreachable!("{} variables, N_VARIABLES = {N_VARIABLES}", v.len())
                    })
            })
        }

        /// The variable with value reference `vr`.
        pub fn by_value_reference(vr: u32) -> Option<&'static $crate::fmi::variables::Variable> {
            static BY_VR: std::sync::OnceLock<[u16; VR_TABLE_LEN]> = std::sync::OnceLock::new();
            const NONE: u16 = u16::MAX;
            const _: () = assert!(N_VARIABLES < NONE as usize);
            let table = BY_VR.get_or_init(|| {
                let mut t = [NONE; VR_TABLE_LEN];
                for (i, v) in variables().iter().enumerate() {
                    t[v.value_reference as usize] = i as u16;
                }
                t
            });
            match table.get(vr as usize) {
                Some(&i) if i != NONE => Some(&variables()[i as usize]),
                _ => None,
            }
        }

        /// The GUID (FMI 3: the instantiation token) of this FMU.
        pub fn guid() -> &'static str {
            static GUID: std::sync::OnceLock<[u8; $crate::fmi::model_description::GUID_LEN]> =
                std::sync::OnceLock::new();
            let bytes = GUID.get_or_init(|| $crate::fmi::model_description::compute_guid($flavour));
            std::str::from_utf8(bytes).unwrap_or_default()
        }
    };
}
pub(crate) use model_statics;

//! The FMI 2.0 co-simulation C API: thin glue over [`crate::sim`] (DESIGN §7).
//!
//! Layers, each using only the ones below it:
//! - `export`: the 34 `#[no_mangle] extern "C"` functions, one line each, signatures checked at
//!   compile time against fmi-sys's `fmi2…TYPE` aliases;
//! - `guard`: the one place that checks the instance pointer and the state-machine table
//!   ([`state`]), catches panics, maps `Result<(), FmiError>` to `fmi2Status` and logs every
//!   error;
//! - [`instance`]: safe Rust — parameters as `sim::vars::ParamValues`, inputs, the
//!   `sim::Simulation`, the mode; [`fmu_state`]: FMU state copies and their serialization;
//! - [`variables`]: the variable table derived from `sim::vars`; [`model_description`]: the XML
//!   and the GUID generated from it; [`uri`]: the resource-location URI.
//!
//! - [`registry`]: the live instances and FMU states by handle, so that an importer's pointer is
//!   checked before anything is read through it.
//!
//! Every instance owns everything it uses. The only global mutable state is the registry (a
//! table of handles behind a mutex, empty when nothing is live); the other statics, the variable
//! table and the GUID, are computed once, immutable, and kept in static storage (not on the
//! heap), so that unloading the library leaves nothing behind.

mod export;
mod export3;
#[cfg(test)]
mod fault_tests;
pub mod fmu_state;
mod guard;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod models;
pub mod registry;
pub mod state;
pub mod uri;
pub mod variables;

/// All 34 functions a co-simulation FMU exports (FMI 2.0: 25 common + 9 co-simulation).
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The FMI 3.0 functions that take no instance; with [`state::Func3::ALL`] they are all of
/// `fmi3Functions.h`.
pub const FMI3_FUNCTIONS_WITHOUT_INSTANCE: [&str; 5] = [
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
];

/// Every FMI 3.0 function the library exports.
pub fn fmi3_functions() -> Vec<&'static str> {
    let mut v: Vec<&str> = FMI3_FUNCTIONS_WITHOUT_INSTANCE.to_vec();
    v.extend(state::Func3::ALL.iter().map(|f| f.name()));
    v
}

/// RotorDrop's `modelIdentifier`: the name of the shared library in `binaries/linux64/` and of
/// the FMU. The same library is also `AmbController` ([`models`]).
pub const MODEL_IDENTIFIER: &str = "RotorDrop";

/// A log category of `<LogCategories>`; the index into [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
    Calls = 5,
}

/// Number of categories the FMU logs to (`logAll` is only a selector).
pub const N_CATEGORIES: usize = 6;

/// `<LogCategories>`, in [`Category`] order, then the selector `logAll`.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "model events: drop, model built, reset, FMU state restored",
    ),
    ("logStatusWarning", "calls that returned fmi2Warning"),
    (
        "logStatusDiscard",
        "calls that returned fmi2Discard (partial step, status not available)",
    ),
    (
        "logStatusError",
        "calls that returned fmi2Error, with the cause (on by default)",
    ),
    (
        "logStatusFatal",
        "calls that returned fmi2Fatal (on by default)",
    ),
    ("logCalls", "every FMI function call"),
    ("logAll", "selects all categories in fmi2SetDebugLogging"),
];

impl Category {
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

/// Tolerance on the communication point of `fmi2DoStep` and on the stop time [s]: the master's
/// `currentCommunicationPoint` must be within this of the FMU's time. 1 ns is a thousandth of
/// the shortest sensible communication step (1 µs) and far above the drift of summing steps.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The tolerance on a time `t` [s]: [`TIME_TOLERANCE`], or a few ulps of `t` where that is larger
/// (beyond about 1e7 s a master's round-off exceeds 1 ns).
pub fn time_tolerance(t: f64) -> f64 {
    TIME_TOLERANCE.max(8.0 * f64::EPSILON * t.abs())
}

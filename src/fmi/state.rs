//! The co-simulation state machine of FMI 2.0 (standard §4.2.4) as a table: for each function,
//! the set of modes in which it may be called (after modelica/Reference-FMUs `fmi2Functions.c`).
//! `guard` checks it at the top of every call; a call outside its set returns `fmi2Error` with a
//! log line and leaves the mode unchanged.

/// The mode of an instance. `stepInProgress` never occurs: `fmi2DoStep` is synchronous.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Mode {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    StepCanceled = 16,
    Terminated = 32,
    Error = 64,
}

impl Mode {
    pub fn from_u8(x: u8) -> Option<Mode> {
        Some(match x {
            1 => Mode::Instantiated,
            2 => Mode::InitializationMode,
            4 => Mode::StepComplete,
            8 => Mode::StepFailed,
            16 => Mode::StepCanceled,
            32 => Mode::Terminated,
            64 => Mode::Error,
            _ => return None,
        })
    }
}

const INST: u8 = Mode::Instantiated as u8;
const INIT: u8 = Mode::InitializationMode as u8;
const DONE: u8 = Mode::StepComplete as u8;
const FAIL: u8 = Mode::StepFailed as u8;
const CANC: u8 = Mode::StepCanceled as u8;
const TERM: u8 = Mode::Terminated as u8;
const ERR: u8 = Mode::Error as u8;
const ANY: u8 = INST | INIT | DONE | FAIL | CANC | TERM | ERR;
const GET: u8 = INIT | DONE | FAIL | CANC | TERM | ERR;
const STATUS: u8 = DONE | FAIL | TERM;

/// Every instance function (fmi2GetTypesPlatform, fmi2GetVersion and fmi2Instantiate need no
/// instance).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// (function, C name, modes in which it may be called).
pub static TABLE: &[(Func, &str, u8)] = &[
    (Func::SetDebugLogging, "fmi2SetDebugLogging", ANY),
    (Func::FreeInstance, "fmi2FreeInstance", ANY),
    (Func::SetupExperiment, "fmi2SetupExperiment", INST),
    (
        Func::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        INST,
    ),
    (
        Func::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        INIT,
    ),
    (Func::Terminate, "fmi2Terminate", DONE | FAIL),
    (Func::Reset, "fmi2Reset", ANY),
    (Func::GetReal, "fmi2GetReal", GET),
    (Func::GetInteger, "fmi2GetInteger", GET),
    (Func::GetBoolean, "fmi2GetBoolean", GET),
    (Func::GetString, "fmi2GetString", GET),
    (Func::SetReal, "fmi2SetReal", INST | INIT | DONE),
    (Func::SetInteger, "fmi2SetInteger", INST | INIT | DONE),
    (Func::SetBoolean, "fmi2SetBoolean", INST | INIT | DONE),
    (Func::SetString, "fmi2SetString", INST | INIT | DONE),
    (Func::GetFMUstate, "fmi2GetFMUstate", ANY),
    (Func::SetFMUstate, "fmi2SetFMUstate", ANY),
    (Func::FreeFMUstate, "fmi2FreeFMUstate", ANY),
    (
        Func::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        ANY,
    ),
    (Func::SerializeFMUstate, "fmi2SerializeFMUstate", ANY),
    (Func::DeSerializeFMUstate, "fmi2DeSerializeFMUstate", ANY),
    (
        Func::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        GET,
    ),
    (
        Func::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        INST | INIT | DONE,
    ),
    (
        Func::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        DONE | FAIL | CANC | TERM | ERR,
    ),
    (Func::DoStep, "fmi2DoStep", DONE),
    (Func::CancelStep, "fmi2CancelStep", 0), // only in stepInProgress, which never occurs
    (Func::GetStatus, "fmi2GetStatus", STATUS),
    (Func::GetRealStatus, "fmi2GetRealStatus", STATUS),
    (Func::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    (Func::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    (Func::GetStringStatus, "fmi2GetStringStatus", STATUS),
];

impl Func {
    fn row(self) -> &'static (Func, &'static str, u8) {
        TABLE
            .iter()
            .find(|r| r.0 == self)
            .expect("every Func has a row in state::TABLE")
    }
    /// The C name, e.g. `fmi2DoStep`.
    pub fn name(self) -> &'static str {
        self.row().1
    }
    /// May this function be called in `mode`?
    pub fn allowed_in(self, mode: Mode) -> bool {
        self.row().2 & mode as u8 != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_at_step_complete_and_setup_only_when_instantiated() {
        for m in [1u8, 2, 4, 8, 16, 32, 64].map(|x| Mode::from_u8(x).unwrap()) {
            assert_eq!(Func::DoStep.allowed_in(m), m == Mode::StepComplete);
            assert_eq!(Func::SetupExperiment.allowed_in(m), m == Mode::Instantiated);
            assert!(Func::FreeInstance.allowed_in(m));
            assert!(!Func::CancelStep.allowed_in(m));
        }
        assert!(!Func::GetReal.allowed_in(Mode::Instantiated));
        assert!(Func::Terminate.allowed_in(Mode::StepFailed));
    }
}

//! The FMI 3.0 co-simulation state machine of this FMU, written as data: one bit per state,
//! one mask of allowed states per function (the shape of the Reference-FMUs'
//! `fmi3Functions.c`).
//!
//! The FMU has no event mode (`hasEventMode="false"`, instantiation with `eventModeUsed`
//! refused), no configuration mode (no structural parameters), no clocks: after
//! fmi3ExitInitializationMode it is in step mode ([`Phase::StepComplete`]). Intermediate
//! update mode is entered by the FMU only, inside fmi3DoStep, while it calls the host's
//! `intermediateUpdate` callback: then only the getters and the setters are allowed.
//! Functions of what the FMU does not offer are allowed in every state so that they answer
//! with why ("not supported by this FMU: ...") rather than "Illegal call sequence".

use crate::fmi::phase::Phase;

const fn bit(p: Phase) -> u32 {
    match p {
        Phase::Instantiated => 1 << 0,
        Phase::InitializationMode => 1 << 1,
        Phase::StepComplete => 1 << 2,
        Phase::StepFailed => 1 << 4,
        Phase::Terminated => 1 << 6,
        Phase::Error => 1 << 7,
    }
}

const INSTANTIATED: u32 = bit(Phase::Instantiated);
const INIT: u32 = bit(Phase::InitializationMode);
const STEP: u32 = bit(Phase::StepComplete);
const FAILED: u32 = bit(Phase::StepFailed);
const TERMINATED: u32 = bit(Phase::Terminated);
const ERROR: u32 = bit(Phase::Error);
/// Intermediate update mode (inside the host's callback during fmi3DoStep).
const INTERMEDIATE: u32 = 1 << 8;
const ANY: u32 = INSTANTIATED | INIT | STEP | FAILED | TERMINATED | ERROR;

/// The instance-bound fmi3 functions (fmi3GetVersion and the instantiation functions take no
/// instance; fmi3FreeInstance is allowed in every state and checks none).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// `fmi3Get<Type>` (its C name).
    Get(&'static str),
    /// `fmi3Set<Type>` (its C name).
    Set(&'static str),
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    GetOutputDerivatives,
    DoStep,
    /// A function of a mode or interface type this FMU does not offer (its C name).
    Unsupported(&'static str),
}

impl Func {
    /// C name and allowed states.
    const fn row(self) -> (&'static str, u32) {
        match self {
            Func::SetDebugLogging => ("fmi3SetDebugLogging", ANY),
            Func::EnterInitializationMode => ("fmi3EnterInitializationMode", INSTANTIATED),
            Func::ExitInitializationMode => ("fmi3ExitInitializationMode", INIT),
            Func::Terminate => ("fmi3Terminate", STEP | FAILED),
            Func::Reset => ("fmi3Reset", ANY),
            // parameters can be read from instantiation on (outputs once the model is built)
            Func::Get(name) => (name, ANY | INTERMEDIATE),
            // as fmi2: inputs also after a discarded step (they matter after a rollback)
            Func::Set(name) => (name, INSTANTIATED | INIT | STEP | FAILED | INTERMEDIATE),
            Func::GetFMUState => ("fmi3GetFMUState", ANY),
            Func::SetFMUState => ("fmi3SetFMUState", ANY),
            Func::FreeFMUState => ("fmi3FreeFMUState", ANY),
            Func::SerializedFMUStateSize => ("fmi3SerializedFMUStateSize", ANY),
            Func::SerializeFMUState => ("fmi3SerializeFMUState", ANY),
            Func::DeserializeFMUState => ("fmi3DeserializeFMUState", ANY),
            Func::GetDirectionalDerivative => ("fmi3GetDirectionalDerivative", INIT | STEP | FAILED | TERMINATED | ERROR),
            Func::GetAdjointDerivative => ("fmi3GetAdjointDerivative", INIT | STEP | FAILED | TERMINATED | ERROR),
            Func::GetOutputDerivatives => ("fmi3GetOutputDerivatives", STEP | FAILED | TERMINATED | ERROR),
            Func::DoStep => ("fmi3DoStep", STEP),
            Func::Unsupported(name) => (name, ANY | INTERMEDIATE),
        }
    }

    /// The C name, for messages.
    pub fn name(self) -> &'static str {
        self.row().0
    }

    /// Whether the function may be called in `phase`, inside intermediate update mode or not.
    pub fn allowed_in(self, phase: Phase, intermediate: bool) -> bool {
        let state = if intermediate { INTERMEDIATE } else { bit(phase) };
        self.row().1 & state != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_transitions() {
        assert!(Func::DoStep.allowed_in(Phase::StepComplete, false));
        assert!(!Func::DoStep.allowed_in(Phase::StepComplete, true), "no fmi3DoStep inside its own callback");
        assert!(!Func::DoStep.allowed_in(Phase::InitializationMode, false));
        assert!(Func::Get("fmi3GetFloat64").allowed_in(Phase::Instantiated, false));
        assert!(Func::Set("fmi3SetFloat64").allowed_in(Phase::StepComplete, true));
        assert!(!Func::GetFMUState.allowed_in(Phase::StepComplete, true));
        assert!(!Func::Set("fmi3SetFloat64").allowed_in(Phase::Terminated, false));
        assert!(Func::SetFMUState.allowed_in(Phase::StepFailed, false));
        assert!(!Func::Terminate.allowed_in(Phase::Instantiated, false));
        assert!(Func::Unsupported("fmi3SetTime").allowed_in(Phase::Error, false));
    }
}

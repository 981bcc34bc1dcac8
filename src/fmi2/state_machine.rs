//! The FMI 2.0 co-simulation state machine: for every function, the states in which a
//! call is legal (FMI 2.0 standard, section 4.2.4).

use crate::fmi::state_machine::{Mask, State, ALIVE, READABLE, WRITABLE};

use State::*;

/// Where the fmi2Get*Status functions answer.
const STATUS: Mask = Mask::of(&[StepComplete, StepFailed, Terminated]);
const NOWHERE: Mask = Mask::of(&[]);

/// The instance functions of the FMI 2.0 co-simulation API.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    /// fmi2SetDebugLogging
    SetDebugLogging,
    /// fmi2SetupExperiment
    SetupExperiment,
    /// fmi2EnterInitializationMode
    EnterInitializationMode,
    /// fmi2ExitInitializationMode
    ExitInitializationMode,
    /// fmi2Terminate
    Terminate,
    /// fmi2Reset
    Reset,
    /// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean, fmi2GetString
    GetValues,
    /// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean, fmi2SetString
    SetValues,
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate and the serialization functions
    FmuState,
    /// fmi2GetDirectionalDerivative
    GetDirectionalDerivative,
    /// fmi2SetRealInputDerivatives
    SetRealInputDerivatives,
    /// fmi2GetRealOutputDerivatives
    GetRealOutputDerivatives,
    /// fmi2DoStep
    DoStep,
    /// fmi2CancelStep
    CancelStep,
    /// fmi2GetStatus, fmi2GetRealStatus, fmi2GetIntegerStatus, fmi2GetBooleanStatus, fmi2GetStringStatus
    GetStatus,
}

impl Function {
    /// The states in which the standard allows the call (FMI 2.0, section 4.2.4).
    #[inline]
    pub const fn allowed(self) -> Mask {
        match self {
            Function::SetDebugLogging | Function::Reset | Function::FmuState => ALIVE,
            Function::SetupExperiment | Function::EnterInitializationMode => {
                Mask::of(&[Instantiated])
            }
            Function::ExitInitializationMode => Mask::of(&[InitializationMode]),
            // Terminate is also accepted after an error so that a master's clean-up
            // path (terminate, then free) does not fail a second time.
            Function::Terminate => Mask::of(&[StepComplete, StepFailed, Error]),
            Function::GetValues | Function::GetDirectionalDerivative => READABLE,
            Function::GetRealOutputDerivatives => {
                Mask::of(&[StepComplete, StepFailed, Terminated, Error])
            }
            Function::SetValues | Function::SetRealInputDerivatives => WRITABLE,
            Function::DoStep => Mask::of(&[StepComplete]),
            // This FMU never returns fmi2Pending, so no step is ever in progress.
            Function::CancelStep => NOWHERE,
            Function::GetStatus => STATUS,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::state_machine::ALL_STATES;

    #[test]
    fn fatal_state_allows_nothing() {
        // FMI 2.0: after fmi2Fatal only fmi2FreeInstance may be called, which is not
        // gated by the state machine at all.
        let functions = [
            Function::SetDebugLogging,
            Function::Reset,
            Function::GetValues,
            Function::SetValues,
            Function::DoStep,
            Function::FmuState,
            Function::Terminate,
        ];
        for f in functions {
            assert!(!f.allowed().contains(Fatal), "{f:?}");
        }
    }

    #[test]
    fn do_step_only_after_step_complete() {
        for s in ALL_STATES {
            assert_eq!(Function::DoStep.allowed().contains(s), s == StepComplete);
        }
    }
}

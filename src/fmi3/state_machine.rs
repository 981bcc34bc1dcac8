//! The FMI 3.0 state machines of co-simulation without event mode (FMI 3.0, section
//! 4.3.4) and of Model Exchange (section 3.3): for every function, the states in which a
//! call is legal. The states are the core's: step complete is FMI 3.0's step mode; a step
//! that returned fmi3Discard leaves the instance where only inspection, FMU state,
//! terminate, reset and free remain (step failed), as in FMI 2.0. A co-simulation
//! instance never reaches event or continuous-time mode, and a Model Exchange instance
//! never reaches step mode, so one table serves both.

use crate::fmi::state_machine::{Mask, State, ALIVE, READABLE, WRITABLE};
use State::*;

/// The instance functions of the FMI 3.0 API that these FMUs implement; every other
/// exported function is [`Function::NotProvided`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    /// fmi3SetDebugLogging
    SetDebugLogging,
    /// fmi3EnterInitializationMode
    EnterInitializationMode,
    /// fmi3ExitInitializationMode
    ExitInitializationMode,
    /// fmi3Terminate
    Terminate,
    /// fmi3Reset
    Reset,
    /// fmi3GetFloat64 .. fmi3GetBinary (every type; those without variables take none)
    GetValues,
    /// fmi3SetFloat64 .. fmi3SetBinary
    SetValues,
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState and the serialization functions
    FmuState,
    /// fmi3DoStep
    DoStep,
    /// fmi3GetOutputDerivatives
    GetOutputDerivatives,
    /// fmi3EnterEventMode (Model Exchange)
    EnterEventMode,
    /// fmi3UpdateDiscreteStates, fmi3EnterContinuousTimeMode
    UpdateDiscreteStates,
    /// fmi3CompletedIntegratorStep, fmi3SetContinuousStates
    ContinuousTimeStep,
    /// fmi3SetTime
    SetTime,
    /// fmi3GetContinuousStates, fmi3GetContinuousStateDerivatives,
    /// fmi3GetEventIndicators, fmi3GetNominalsOfContinuousStates
    GetContinuousStates,
    /// fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators: constants of the
    /// interface, answered wherever the instance lives
    GetNumberOf,
    /// What the model description declares absent (event mode, clocks, derivatives,
    /// configuration mode, per-element dependencies, model exchange and scheduled
    /// execution functions): answered with fmi3Error and a message saying so.
    NotProvided,
}

impl Function {
    /// The states in which the standard allows the call.
    #[inline]
    pub const fn allowed(self) -> Mask {
        match self {
            Function::SetDebugLogging
            | Function::Reset
            | Function::FmuState
            | Function::GetNumberOf
            | Function::NotProvided => ALIVE,
            Function::EnterInitializationMode => Mask::of(&[Instantiated]),
            Function::ExitInitializationMode => Mask::of(&[InitializationMode]),
            // Terminate is also accepted after an error, as in FMI 2.0, so that a
            // master's clean-up path does not fail a second time.
            Function::Terminate => Mask::of(&[
                StepComplete,
                StepFailed,
                EventMode,
                ContinuousTimeMode,
                Error,
            ]),
            Function::GetValues => READABLE,
            Function::SetValues => WRITABLE,
            Function::DoStep => Mask::of(&[StepComplete]),
            // As fmi2GetRealOutputDerivatives: once the model has stepped or failed.
            Function::GetOutputDerivatives => {
                Mask::of(&[StepComplete, StepFailed, Terminated, Error])
            }
            Function::EnterEventMode | Function::ContinuousTimeStep => {
                Mask::of(&[ContinuousTimeMode])
            }
            Function::UpdateDiscreteStates => Mask::of(&[EventMode]),
            Function::SetTime => Mask::of(&[EventMode, ContinuousTimeMode]),
            Function::GetContinuousStates => Mask::of(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::state_machine::ALL_STATES;

    #[test]
    fn do_step_only_in_step_mode() {
        for s in ALL_STATES {
            assert_eq!(Function::DoStep.allowed().contains(s), s == StepComplete);
        }
    }

    #[test]
    fn fatal_state_allows_nothing() {
        let functions = [
            Function::SetDebugLogging,
            Function::Reset,
            Function::GetValues,
            Function::SetValues,
            Function::DoStep,
            Function::FmuState,
            Function::Terminate,
            Function::NotProvided,
        ];
        for f in functions {
            assert!(!f.allowed().contains(Fatal), "{f:?}");
        }
    }
}

//! The FMI 2.0 state machines of co-simulation and Model Exchange: for every function,
//! the states in which a call is legal (FMI 2.0 standard, sections 4.2.4 and 3.2.3). A
//! co-simulation instance never reaches event or continuous-time mode and a Model
//! Exchange instance never reaches step complete, so one table serves both.

use crate::fmi::state_machine::{Mask, State, ALIVE, READABLE, WRITABLE};

use State::*;

/// Where the fmi2Get*Status functions answer.
const STATUS: Mask = Mask::of(&[StepComplete, StepFailed, Terminated]);
const NOWHERE: Mask = Mask::of(&[]);

/// Where Model Exchange reads states, derivatives and event indicators.
const ME_READABLE: Mask = Mask::of(&[EventMode, ContinuousTimeMode, Terminated, Error]);

/// The instance functions of the FMI 2.0 API.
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
    /// fmi2EnterEventMode
    EnterEventMode,
    /// fmi2NewDiscreteStates
    NewDiscreteStates,
    /// fmi2EnterContinuousTimeMode
    EnterContinuousTimeMode,
    /// fmi2CompletedIntegratorStep
    CompletedIntegratorStep,
    /// fmi2SetTime
    SetTime,
    /// fmi2SetContinuousStates
    SetContinuousStates,
    /// fmi2GetContinuousStates, fmi2GetEventIndicators
    GetContinuousStates,
    /// fmi2GetDerivatives
    GetDerivatives,
    /// fmi2GetNominalsOfContinuousStates
    GetNominals,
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
            Function::Terminate => Mask::of(&[
                StepComplete,
                StepFailed,
                EventMode,
                ContinuousTimeMode,
                Error,
            ]),
            Function::GetValues | Function::GetDirectionalDerivative => READABLE,
            Function::GetRealOutputDerivatives => {
                Mask::of(&[StepComplete, StepFailed, Terminated, Error])
            }
            Function::SetValues => WRITABLE,
            Function::SetRealInputDerivatives => {
                Mask::of(&[Instantiated, InitializationMode, StepComplete])
            }
            Function::DoStep => Mask::of(&[StepComplete]),
            // This FMU never returns fmi2Pending, so no step is ever in progress.
            Function::CancelStep => NOWHERE,
            Function::GetStatus => STATUS,
            Function::EnterEventMode | Function::SetTime => {
                Mask::of(&[EventMode, ContinuousTimeMode])
            }
            Function::NewDiscreteStates | Function::EnterContinuousTimeMode => {
                Mask::of(&[EventMode])
            }
            Function::CompletedIntegratorStep | Function::SetContinuousStates => {
                Mask::of(&[ContinuousTimeMode])
            }
            Function::GetContinuousStates => Mask::of(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
            Function::GetDerivatives => ME_READABLE,
            Function::GetNominals => Mask::of(&[
                Instantiated,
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
    fn model_exchange_moves_states_only_in_continuous_time_mode() {
        // FMI 2.0 section 3.2.3: the solver sets states in continuous-time mode only, and
        // the event iteration runs in event mode only.
        for s in ALL_STATES {
            assert_eq!(
                Function::SetContinuousStates.allowed().contains(s),
                s == ContinuousTimeMode
            );
            assert_eq!(
                Function::NewDiscreteStates.allowed().contains(s),
                s == EventMode
            );
        }
    }

    #[test]
    fn do_step_only_after_step_complete() {
        for s in ALL_STATES {
            assert_eq!(Function::DoStep.allowed().contains(s), s == StepComplete);
        }
    }
}

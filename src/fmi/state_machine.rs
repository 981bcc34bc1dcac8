//! The states of an FMU instance and sets of them. Each API's table of which call is
//! legal in which state (`crate::fmi2::state_machine`, `crate::fmi3::state_machine`) is
//! written with these.

/// The state of an FMU instance: co-simulation (FMI 2.0 section 4.2.4; in FMI 3.0 without
/// event mode, step complete is step mode) or Model Exchange (FMI 2.0 section 3.2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset: parameters and start values may be set.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A call returned fmi2Error: only inspection, reset, FMU state and free remain.
    Error,
    /// A call returned fmi2Fatal: only free remains.
    Fatal,
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode, where
    /// discrete states are updated (fmi2NewDiscreteStates).
    EventMode,
    /// Model Exchange: the importer's solver integrates the continuous states.
    ContinuousTimeMode,
}

impl State {
    const fn bit(self) -> u16 {
        1 << self as u8
    }

    /// Name of the state, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initialization mode",
            State::StepComplete => "step complete",
            State::StepFailed => "step failed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
            State::EventMode => "event mode",
            State::ContinuousTimeMode => "continuous-time mode",
        }
    }

    /// Encoding of the state in a serialized FMU state.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// Decode [`State::code`].
    pub fn from_code(code: u8) -> Option<State> {
        ALL_STATES.iter().copied().find(|s| s.code() == code)
    }
}

/// Every state, in declaration order.
pub const ALL_STATES: [State; 9] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::Fatal,
    State::EventMode,
    State::ContinuousTimeMode,
];

/// A set of states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mask(u16);

impl Mask {
    /// The set of `states`.
    pub const fn of(states: &[State]) -> Mask {
        let mut bits = 0;
        let mut k = 0;
        while k < states.len() {
            bits |= states[k].bit();
            k += 1;
        }
        Mask(bits)
    }

    /// Whether `state` is in the set.
    pub const fn contains(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }
}

/// Every state but fatal: where an instance may still be inspected, reset or freed.
pub const ALIVE: Mask = Mask::of(&[
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::EventMode,
    State::ContinuousTimeMode,
]);
/// Where values can be read: from initialization mode on, errors included.
pub const READABLE: Mask = Mask::of(&[
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::EventMode,
    State::ContinuousTimeMode,
]);
/// Where parameters and inputs can be written (parameters only before initialization
/// ends: the instance checks each variable's causality).
pub const WRITABLE: Mask = Mask::of(&[
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::EventMode,
    State::ContinuousTimeMode,
]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_codes_round_trip() {
        for s in ALL_STATES {
            assert_eq!(State::from_code(s.code()), Some(s));
        }
        assert_eq!(State::from_code(200), None);
    }

    #[test]
    fn a_mask_holds_exactly_its_states() {
        let mask = Mask::of(&[State::Instantiated, State::Error]);
        for s in ALL_STATES {
            assert_eq!(
                mask.contains(s),
                matches!(s, State::Instantiated | State::Error)
            );
        }
    }
}

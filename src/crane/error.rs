//! Why the crane refused a step or a state.

use crate::ode::OdeError;
use crate::validation::RangeError;
use std::fmt;

/// A failed [`Crane`](super::Crane) operation; the crane is left as it was.
#[derive(Debug, Clone, PartialEq)]
pub enum CraneError {
    /// A drive input (or its slope) is NaN or infinite.
    Input(RangeError),
    /// The integrator could not complete the step.
    Integration(OdeError),
    /// Hoisting would take the rope length out of `[l_min, l_max]` during the step.
    RopeLimit {
        /// The length \[m\] the rope would reach (the extreme over the step).
        length: f64,
        /// When it would reach it \[s\].
        time: f64,
        /// The shortest allowed rope \[m\].
        l_min: f64,
        /// The longest allowed rope \[m\].
        l_max: f64,
    },
    /// A saved state vector of the wrong length.
    StateLength {
        /// The length a state vector has.
        expected: usize,
        /// The values a step ahead of the current time adds to it.
        ahead: usize,
        /// The length that was given.
        found: usize,
    },
    /// A saved state vector with a value that cannot be part of a state.
    StateValue {
        /// Position in the vector.
        index: usize,
        /// The refused value.
        value: f64,
    },
}

impl fmt::Display for CraneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Input(e) => write!(f, "bad drive input: {e}"),
            Self::Integration(e) => write!(f, "crane integration failed: {e}"),
            Self::RopeLimit {
                length,
                time,
                l_min,
                l_max,
            } => write!(
                f,
                "l_rope would leave [l_min, l_max] = [{l_min}, {l_max}] m: the rope speed l_dot would \
                 take it to {length} m at t = {time} s; the step is refused and the crane keeps \
                 its state: stop hoisting (l_dot = 0) before the rope reaches l_min or l_max"
            ),
            Self::StateLength {
                expected,
                ahead,
                found,
            } => write!(
                f,
                "a crane state has {expected} values, or {} with the integrator's step ahead; \
                 {found} were given",
                expected + ahead
            ),
            Self::StateValue { index, value } => write!(
                f,
                "value {value} at position {index} cannot be part of a crane state"
            ),
        }
    }
}

impl std::error::Error for CraneError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Input(e) => Some(e),
            Self::Integration(e) => Some(e),
            Self::RopeLimit { .. } | Self::StateLength { .. } | Self::StateValue { .. } => None,
        }
    }
}

impl From<RangeError> for CraneError {
    fn from(e: RangeError) -> Self {
        Self::Input(e)
    }
}

impl From<OdeError> for CraneError {
    fn from(e: OdeError) -> Self {
        Self::Integration(e)
    }
}

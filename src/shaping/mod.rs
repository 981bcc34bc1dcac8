//! Input shapers: impulse sequences, their design, their sensitivity, and the causal
//! delay-line filter that applies them to a signal.

pub mod band;
mod continuous;
pub mod delay_line;
pub mod design;
pub mod history;
pub mod impulses;
pub mod modes;
pub mod phase_clock;
mod refine;
pub mod sensitivity;
pub mod tracking;

pub use delay_line::DelayLine;
pub use design::{design, DesignError, ShaperKind};
pub use history::InputHistory;
pub use impulses::ImpulseSequence;
pub use modes::{Mode, ShaperDesign};
pub use sensitivity::{band_edges, insensitivity, residual_vibration};
pub use tracking::{Form, TrackingError, TrackingShaper};

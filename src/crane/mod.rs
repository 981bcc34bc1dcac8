//! The overhead crane: parameters, nonlinear equations of motion, drive control.
//!
//! A girder (mass `M_x`) moves along x, a trolley (mass `M_y`) along y, and a point
//! payload `m` hangs from the trolley on a rigid rope of length `l` at angles
//! `theta_x`, `theta_y` (DESIGN.md section 2); hoisting pays the rope out or in at a
//! prescribed speed ([`Rope`]). [`Crane`] integrates it with the integrators of
//! [`crate::ode`] in one of three [`DriveMode`]s.

mod drive;
pub mod dynamics;
mod error;
pub mod kinematics;
mod model;
mod outputs;
mod params;
pub mod rigging;
mod rope;
mod solver;
mod state;

pub use drive::{DriveInputs, DriveMode, InputValues};
pub use error::CraneError;
pub use model::{ContinuousState, Crane, CONTINUOUS_STATES, STATE_VECTOR_LEN};
pub use outputs::Outputs;
pub use params::{pd_gains, CraneParams, DEFAULT_BANDWIDTH_RATIO, DEFAULT_DAMPING_RATIO};
pub use rope::Rope;
pub use solver::Solver;
pub use state::State;

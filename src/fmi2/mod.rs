//! The FMI 2.0 co-simulation export layer: the C types, the API functions over the shared
//! [`crate::fmi`] core, their state-machine table, and the model description.
//!
//! The cdylib of an FMU invokes [`export_fmu!`](crate::export_fmu) with its model.

mod export;
pub mod ffi;
pub mod model_description;
pub mod state_machine;
pub mod sys;

pub use model_description::{guid, model_description};
pub use state_machine::Function;

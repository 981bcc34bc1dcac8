//! The FMI 3.0 co-simulation export layer over the shared [`crate::fmi`] core: the C
//! types, the API functions and their state-machine table, and the model description.
//!
//! The FMI 3.0 cdylib of an FMU invokes [`export_fmu3!`](crate::export_fmu3) with its
//! model.

mod export;
pub mod ffi;
pub mod model_description;
pub mod state_machine;
pub mod sys;

pub use model_description::{instantiation_token, model_description};
pub use state_machine::Function;

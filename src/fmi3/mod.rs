//! The FMI 3.0 co-simulation export layer over the shared [`crate::fmi`] core: the C
//! types, the API functions' state-machine table, and the model description.

pub mod model_description;
pub mod state_machine;
pub mod sys;

pub use model_description::{instantiation_token, model_description};
pub use state_machine::Function;

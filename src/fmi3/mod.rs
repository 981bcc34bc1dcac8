//! The FMI 3.0 co-simulation side of the export layer, over the same interface tables and
//! models as [`crate::fmi2`]. So far: the model description.

pub mod model_description;

pub use model_description::{instantiation_token, model_description};

//! A generic FMI 2.0 co-simulation export layer.
//!
//! A model implements [`Model`] and declares its [`Interface`]; the cdylib of an FMU then
//! invokes [`export_fmu!`](crate::export_fmu). The layer provides the state machine,
//! value-reference and value checks, logging, FMU state and its serialization, and the
//! model description.

mod export;
pub mod ffi;
mod hash;
pub mod instance;
pub mod interface;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod snapshot;
pub mod state_machine;
pub mod sys;
pub mod units;
pub mod values;

pub use instance::{Instance, Status};
pub use interface::{
    Causality, DefaultExperiment, EnumerationItem, EnumerationType, GuidCache, Interface, Kind,
    ValueReference, Variability, Variable,
};
pub use model::{Model, ModelError, Severity};
pub use model_description::{guid, model_description};
pub use snapshot::{SnapshotError, StateReader, StateWriter};
pub use state_machine::{Function, State};
pub use units::Unit;
pub use values::{Value, Values};

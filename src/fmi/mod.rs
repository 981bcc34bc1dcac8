//! The core that the FMI 2.0 and FMI 3.0 export layers share: the interface tables, the
//! model trait, the values, the instance (state machine, value checks, stepping, FMU
//! state and its serialization), logging and the serialized-state envelope.
//!
//! A model implements [`Model`] and declares its [`Interface`]; each API layer
//! ([`crate::fmi2`], [`crate::fmi3`]) translates its C functions into calls on
//! [`Instance`], as the Reference FMUs' fmi2Functions.c and fmi3Functions.c do over their
//! shared model and co-simulation core.

pub mod c_api;
pub mod exchange;
mod hash;
pub mod instance;
pub mod interface;
pub mod logging;
pub mod model;
pub mod snapshot;
pub mod state_machine;
pub mod units;
pub mod values;

pub use hash::fnv1a_128;
pub use instance::{Instance, InterfaceType, Status};
pub use interface::{
    BaseType, Causality, ContinuousState, DefaultExperiment, EnumerationItem, EnumerationType,
    FmiVersion, Interface, Kind, ModelExchange, TokenCache, ValueReference, Variability, Variable,
};
pub use model::{DiscreteUpdate, Model, ModelError, Severity};
pub use snapshot::{SnapshotError, StateReader, StateWriter};
pub use state_machine::{Mask, State};
pub use units::Unit;
pub use values::{Value, Values};

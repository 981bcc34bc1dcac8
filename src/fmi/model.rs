//! What a model provides to the export layer.

use super::interface::{Interface, ValueReference};
use super::snapshot::{SnapshotError, StateReader, StateWriter};
use super::values::Values;
use crate::validation::RangeError;

/// How serious a model error is, mapped by the layer to an FMI status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// fmi2Discard: the step could not be completed; the instance may roll back.
    Discard,
    /// fmi2Error: the instance cannot continue; only inspection, reset or free.
    Error,
}

/// An error raised by a model, with the message that the layer logs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError {
    /// fmi2Discard or fmi2Error.
    pub severity: Severity,
    /// What went wrong, naming the variable, the value and what is allowed.
    pub message: String,
}

impl ModelError {
    /// An error that ends the simulation (fmi2Error).
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            message: message.into(),
        }
    }

    /// A step that could not be completed (fmi2Discard).
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Discard,
            message: message.into(),
        }
    }
}

impl From<RangeError> for ModelError {
    fn from(e: RangeError) -> Self {
        ModelError::error(e.to_string())
    }
}

/// What a model says after an event (Model Exchange).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DiscreteUpdate {
    /// The next time event after the current time, if any.
    pub next_event_time: Option<f64>,
    /// Why the simulation must end here, if it must (terminateSimulation).
    pub terminate: Option<String>,
}

/// A model that the FMI 2.0 export layer can wrap: it reads parameters and inputs from
/// [`Values`] and writes outputs and calculated parameters back.
pub trait Model: Clone + Sized + 'static {
    /// The FMU's interface, the one source of truth for its variables.
    const INTERFACE: &'static Interface;

    /// Build the model from the parameter values at `start_time`, checking them all
    /// with messages that name the variable, the value and the allowed range. The layer
    /// also calls it to check a single parameter as it is set.
    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError>;

    /// Check one parameter as it is set: `values` are the start values with that one
    /// changed. By default the model is built from them; a model whose parameters are also
    /// checked against each other overrides this to check each value on its own, because
    /// a master may set them in any order (they meet at fmi2ExitInitializationMode).
    fn check_parameter(values: &Values) -> Result<(), ModelError> {
        Self::initialize(values, 0.0).map(|_| ())
    }

    /// Write the outputs and calculated parameters for the current time and inputs.
    fn calculate(&self, values: &mut Values);

    /// Advance the model from `t` to `t + h`. The inputs are the values in `values`,
    /// held constant over the step or extrapolated along their slopes.
    fn do_step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError>;

    /// The `order`-th time derivative (1 ..= the interface's `max_output_derivative_order`)
    /// of the Real output `vr` at the current time and inputs, or `Err` with the reason
    /// where this model cannot give it now. By default there are none.
    fn output_derivative(
        &self,
        _values: &Values,
        _vr: ValueReference,
        _order: i32,
    ) -> Result<f64, String> {
        Err("this FMU gives no output derivatives".into())
    }

    /// Model Exchange (an interface with [`Interface::model_exchange`]): refuse, at
    /// fmi2ExitInitializationMode, settings that only co-simulation can honour.
    fn check_model_exchange(&self, _values: &Values) -> Result<(), ModelError> {
        Ok(())
    }

    /// Model Exchange: move the model to time `t` (fmi2SetTime).
    fn set_time(&mut self, _t: f64) {}

    /// Model Exchange: take the continuous states `x` (finite, checked by the layer), in
    /// the order of the interface's
    /// [`ModelExchange::states`](super::interface::ModelExchange::states). The layer reads
    /// the states and their derivatives back from the variables [`Model::calculate`]
    /// writes (a non-finite derivative is a discard: no derivatives at that state).
    fn set_continuous_states(&mut self, _x: &[f64]) {}

    /// Model Exchange: handle an event at the current time (fmi2NewDiscreteStates).
    fn update_discrete_states(&mut self, _values: &Values) -> DiscreteUpdate {
        DiscreteUpdate::default()
    }

    /// Write the dynamic state (what [`Model::initialize`] does not rebuild).
    fn save(&self, out: &mut StateWriter);

    /// Read back what [`Model::save`] wrote into a model freshly initialized from the
    /// same values.
    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), SnapshotError>;
}

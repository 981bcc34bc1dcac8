//! The Model Exchange half of an [`Instance`]: time, continuous states, derivatives,
//! event indicators and the event iteration, for an importer whose own solver integrates
//! the model (FMI 2.0 chapter 3). The state machine, the value access, the FMU state and
//! the one place that turns errors into statuses are the co-simulation instance's.

use super::instance::{uninitialized, CallError, CallResult, Instance, InterfaceType};
use super::interface::{Kind, ModelExchange, ValueReference};
use super::model::{DiscreteUpdate, Model};
use super::state_machine::State;

/// What fmi2CompletedIntegratorStep answers: `(enterEventMode, terminateSimulation)`.
pub type StepOutcome = (bool, bool);

impl<M: Model> Instance<M> {
    /// The Model Exchange interface of a Model Exchange instance, or the error of the API
    /// function `name`.
    fn exchange(&self, name: &str) -> CallResult<&'static ModelExchange> {
        self.require(InterfaceType::ModelExchange, name)?;
        M::INTERFACE.model_exchange.as_ref().ok_or_else(|| {
            CallError::Error(format!(
                "{name}: {} has no Model Exchange interface",
                M::INTERFACE.model_identifier
            ))
        })
    }

    /// Check that `len` (the `nx` or `ni` argument of the API function `name`) is the
    /// `expected` number of `what`.
    fn check_count(name: &str, len: usize, expected: usize, what: &str) -> CallResult {
        if len == expected {
            Ok(())
        } else {
            Err(CallError::Error(format!(
                "{name}: {len} {what} asked for; {} has {expected}",
                M::INTERFACE.model_identifier
            )))
        }
    }

    /// The number of continuous states (fmi3GetNumberOfContinuousStates).
    pub fn number_of_continuous_states(&self, name: &str) -> CallResult<usize> {
        Ok(self.exchange(name)?.states.len())
    }

    /// The number of event indicators (fmi3GetNumberOfEventIndicators).
    pub fn number_of_event_indicators(&self, name: &str) -> CallResult<usize> {
        Ok(self.exchange(name)?.event_indicators.len())
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.now.state = State::EventMode;
        Ok(())
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.now.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// fmi2CompletedIntegratorStep: these models need no step events.
    pub fn completed_integrator_step(&mut self) -> CallResult<StepOutcome> {
        Ok((false, false))
    }

    /// fmi2NewDiscreteStates: the model handles the event at the current time and says
    /// when the next time event is and whether the simulation must end.
    pub fn new_discrete_states(&mut self, name: &str) -> CallResult<DiscreteUpdate> {
        self.refresh()?;
        let values = &self.now.values;
        let model = self.now.model.as_mut().ok_or_else(|| uninitialized(name))?;
        let update = model.update_discrete_states(values);
        self.now.values_changed = true;
        if let Some(why) = &update.terminate {
            self.log_event(&format!("{name}: terminateSimulation: {why}"));
        }
        Ok(update)
    }

    /// fmi2SetTime (the API function `name`).
    pub fn set_time(&mut self, name: &str, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(CallError::Error(format!(
                "{name}: time = {t} is not allowed: it must be finite"
            )));
        }
        let model = self.now.model.as_mut().ok_or_else(|| uninitialized(name))?;
        model.set_time(t);
        self.now.time = t;
        self.now.values_changed = true;
        Ok(())
    }

    /// fmi2SetContinuousStates (the API function `name`): every value finite, or none is
    /// taken.
    pub fn set_continuous_states(&mut self, name: &str, x: &[f64]) -> CallResult {
        let me = self.exchange(name)?;
        Self::check_count(name, x.len(), me.states.len(), "continuous states")?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let state = &M::INTERFACE.variables[me.states[k].state as usize];
            return Err(CallError::Error(format!(
                "{name}: x[{k}] ({}) = {} is not allowed: states must be finite",
                state.name, x[k]
            )));
        }
        let model = self.now.model.as_mut().ok_or_else(|| uninitialized(name))?;
        model.set_continuous_states(x);
        self.now.values_changed = true;
        Ok(())
    }

    /// Into `out`, the current values of the Real variables `vrs` (outputs the model keeps
    /// up to date), `what` of the API function `name`.
    fn read_reals(
        &mut self,
        name: &str,
        what: &str,
        out: &mut [f64],
        vrs: impl ExactSizeIterator<Item = ValueReference>,
    ) -> CallResult {
        Self::check_count(name, out.len(), vrs.len(), what)?;
        self.refresh_unless_error()?;
        for (slot, vr) in out.iter_mut().zip(vrs) {
            *slot = self.now.values.real(vr);
        }
        Ok(())
    }

    /// fmi2GetContinuousStates (the API function `name`) into `x`: the state variables.
    pub fn continuous_states(&mut self, name: &str, x: &mut [f64]) -> CallResult {
        let me = self.exchange(name)?;
        let states = me.states.iter().map(|s| s.state);
        self.read_reals(name, "continuous states", x, states)
    }

    /// fmi2GetDerivatives (the API function `name`) into `dx`: the derivative variables,
    /// or a discard where one is not finite (the model has none at this state: the solver
    /// may try a smaller step).
    pub fn derivatives(&mut self, name: &str, dx: &mut [f64]) -> CallResult {
        let me = self.exchange(name)?;
        let derivatives = me.states.iter().map(|s| s.derivative);
        self.read_reals(name, "derivatives", dx, derivatives)?;
        match dx.iter().position(|d| !d.is_finite()) {
            None => Ok(()),
            Some(k) => Err(self.no_derivatives(name, me, k)),
        }
    }

    /// Why the `k`-th derivative is not finite: the state it was evaluated at.
    #[cold]
    fn no_derivatives(&self, name: &str, me: &ModelExchange, k: usize) -> CallError {
        let variables = M::INTERFACE.variables;
        let shown = |vr: ValueReference| {
            let v = &variables[vr as usize];
            let unit = match v.kind {
                Kind::Real { unit: Some(u), .. } => format!(" {}", u.name),
                _ => String::new(),
            };
            format!("{} = {}{unit}", v.name, self.now.values.real(vr))
        };
        let state: Vec<String> = me.states.iter().map(|s| shown(s.state)).collect();
        CallError::Discard(format!(
            "{name}: {} at this state, where the model has no derivatives: {}; try a smaller step",
            shown(me.states[k].derivative),
            state.join(", ")
        ))
    }

    /// fmi2GetEventIndicators (the API function `name`) into `z`: the indicator variables.
    pub fn event_indicators(&mut self, name: &str, z: &mut [f64]) -> CallResult {
        let me = self.exchange(name)?;
        let indicators = me.event_indicators.iter().copied();
        self.read_reals(name, "event indicators", z, indicators)
    }

    /// fmi2GetNominalsOfContinuousStates (the API function `name`): 1 for every state,
    /// whose SI magnitudes are of order 1.
    pub fn nominals(&mut self, name: &str, nominal: &mut [f64]) -> CallResult {
        let me = self.exchange(name)?;
        Self::check_count(name, nominal.len(), me.states.len(), "nominals")?;
        nominal.fill(1.0);
        Ok(())
    }

    /// [`refresh`](Self::refresh), except in the error state, where values are only read.
    fn refresh_unless_error(&mut self) -> CallResult {
        if self.now.state == State::Error {
            Ok(())
        } else {
            self.refresh()
        }
    }
}

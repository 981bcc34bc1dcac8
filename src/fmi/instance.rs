//! One FMU instance: the state machine, value access, stepping and FMU state, in safe
//! Rust, for both API versions. The C functions of `crate::fmi2::ffi` and
//! `crate::fmi3::ffi` only translate pointers (with [`super::c_api`]) and call these,
//! naming themselves so that every message says which function refused what.
//!
//! Every call returns a [`CallResult`]; [`Instance::finish`] is the one place that turns
//! an error into a status, logs its message and moves the state machine.

use super::interface::{BaseType, Causality, Kind, ValueReference, Variable};
use super::logging::{self, Logger};
use super::model::{Model, ModelError, Severity};
use super::snapshot::{self, SnapshotError, StateReader, StateWriter};
use super::state_machine::{Mask, State};
use super::values::{Value, Values};
use crate::instant;

/// The FMI status of a call (fmi2OK/fmi3OK .. fmi2Fatal/fmi3Fatal).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// fmi2OK
    Ok,
    /// fmi2Discard
    Discard,
    /// fmi2Error
    Error,
    /// fmi2Fatal
    Fatal,
}

/// The C status: fmi2Status and fmi3Status share their codes (OK 0, Warning 1,
/// Discard 2, Error 3, Fatal 4; `tests/c_types.rs` checks both headers).
impl From<Status> for std::ffi::c_uint {
    fn from(s: Status) -> Self {
        match s {
            Status::Ok => 0,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
        }
    }
}

/// Why a call failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CallError {
    /// fmi2Discard with a message.
    Discard(String),
    /// fmi2Error with a message.
    Error(String),
}

impl From<ModelError> for CallError {
    fn from(e: ModelError) -> Self {
        match e.severity {
            Severity::Discard => CallError::Discard(e.message),
            Severity::Error => CallError::Error(e.message),
        }
    }
}

/// The result of a call that has no value to return beyond its status.
pub type CallResult<T = ()> = Result<T, CallError>;

/// What fmi2GetFMUstate captures: everything that changes during a simulation.
#[derive(Debug, Clone)]
pub struct Snapshot<M> {
    /// The interface type of the instance it belongs to (a state restores only into an
    /// instance of the same type).
    interface_type: InterfaceType,
    pub(super) state: State,
    pub(super) time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    pub(super) values: Values,
    pub(super) model: Option<M>,
    pub(super) values_changed: bool,
}

/// Which of the FMU's interfaces an instance runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InterfaceType {
    /// Co-simulation: the FMU integrates itself in doStep.
    CoSimulation,
    /// Model Exchange: the importer's solver integrates the continuous states.
    ModelExchange,
}

impl InterfaceType {
    /// The states an instance of this type can be in (and be saved in: never fatal).
    pub const fn states(self) -> Mask {
        use State::*;
        match self {
            InterfaceType::CoSimulation => Mask::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ]),
            InterfaceType::ModelExchange => Mask::of(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
        }
    }
}

/// An FMU instance of model `M`.
#[derive(Debug)]
pub struct Instance<M: Model> {
    logger: Logger,
    logging_on: bool,
    guid: String,
    pub(super) now: Snapshot<M>,
}

impl<M: Model> Snapshot<M> {
    fn start(interface_type: InterfaceType) -> Self {
        Self {
            interface_type,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values: Values::start(M::INTERFACE),
            model: None,
            values_changed: true,
        }
    }
}

impl<M: Model> Instance<M> {
    /// A new instance of `interface_type` in state instantiated, with the start values.
    pub fn new(
        logger: Logger,
        logging_on: bool,
        guid: String,
        interface_type: InterfaceType,
    ) -> Self {
        Self {
            logger,
            logging_on,
            guid,
            now: Snapshot::start(interface_type),
        }
    }

    /// Log a debug trace of a call, built only when the category is on.
    #[inline]
    pub fn trace(&self, call: impl FnOnce() -> String) {
        if self.logger.is_enabled(logging::CALLS) {
            self.logger.log(logging::CALLS, &call());
        }
    }

    /// Log a Model Exchange event (category logEvents).
    pub(super) fn log_event(&self, message: &str) {
        self.logger.log(logging::EVENTS, message);
    }

    /// Run `body` as the API function `name`, legal in the states `allowed`: check the
    /// state machine first, then turn the outcome into a status, log any message and move
    /// to the error state on Error.
    #[inline]
    pub fn call<T>(
        &mut self,
        allowed: Mask,
        name: &str,
        body: impl FnOnce(&mut Self) -> CallResult<T>,
    ) -> (Status, Option<T>) {
        if !allowed.contains(self.now.state) {
            return self.finish(Err(illegal_call(name, self.now.state)));
        }
        let outcome = body(self);
        self.finish(outcome)
    }

    /// The one place where errors become statuses, log messages and state changes.
    #[inline]
    pub fn finish<T>(&mut self, outcome: CallResult<T>) -> (Status, Option<T>) {
        match outcome {
            Ok(value) => (Status::Ok, Some(value)),
            Err(error) => (self.fail(error), None),
        }
    }

    /// The failing half of [`finish`](Self::finish): log, and move to the error state on
    /// Error.
    #[cold]
    #[inline(never)]
    fn fail(&mut self, error: CallError) -> Status {
        match error {
            CallError::Discard(message) => {
                self.logger.log(logging::DISCARD, &message);
                Status::Discard
            }
            CallError::Error(message) => {
                self.logger.log(logging::ERROR, &message);
                if self.now.state != State::Fatal {
                    self.now.state = State::Error;
                }
                Status::Error
            }
        }
    }

    /// Record an internal failure (a caught panic): fmi2Fatal, and only free remains.
    pub fn fatal(&mut self, message: &str) -> Status {
        self.logger.log(logging::FATAL, message);
        self.now.state = State::Fatal;
        Status::Fatal
    }

    /// SetDebugLogging (the API function `name`).
    pub fn set_debug_logging(&mut self, name: &str, on: bool, categories: &[String]) -> CallResult {
        self.logger.set_categories(on, categories).map_err(|bad| {
            let names: Vec<&str> = logging::LOG_CATEGORIES.iter().map(|c| c.name).collect();
            CallError::Error(format!(
                "{name}: unknown log category \"{}\"; the categories are {}",
                bad.0,
                names.join(", ")
            ))
        })
    }

    /// The experiment's start and stop time (fmi2SetupExperiment, and the arguments of
    /// fmi3EnterInitializationMode), from the API function `name`.
    pub fn setup_experiment(
        &mut self,
        name: &str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        if !start_time.is_finite() {
            return Err(CallError::Error(format!(
                "{name}: startTime = {start_time} must be finite"
            )));
        }
        if let Some(stop) =
            stop_time.filter(|s| s.partial_cmp(&start_time).is_none_or(|o| o.is_lt()))
        {
            return Err(CallError::Error(format!(
                "{name}: stopTime = {stop} must not be before startTime = {start_time}"
            )));
        }
        self.now.start_time = start_time;
        self.now.stop_time = stop_time;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.now.time = self.now.start_time;
        self.now.state = State::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode: build the model from the parameters, checking them;
    /// co-simulation is then ready to step, Model Exchange in event mode.
    pub fn exit_initialization_mode(&mut self, name: &str) -> CallResult {
        self.refresh()?;
        self.now.state = match self.now.interface_type {
            InterfaceType::CoSimulation => State::StepComplete,
            InterfaceType::ModelExchange => {
                let model = self.model(name)?;
                model.check_model_exchange(&self.now.values)?;
                State::EventMode
            }
        };
        Ok(())
    }

    /// Refuse the API function `name`, a function of the `wanted` interface, on an
    /// instance of the other.
    pub fn require(&self, wanted: InterfaceType, name: &str) -> CallResult {
        if self.now.interface_type == wanted {
            return Ok(());
        }
        let (function, instance) = match wanted {
            InterfaceType::CoSimulation => ("co-simulation", "Model Exchange"),
            InterfaceType::ModelExchange => ("Model Exchange", "co-simulation"),
        };
        Err(CallError::Error(format!(
            "{name}: a {function} function, not allowed in an instance for {instance}"
        )))
    }

    /// The model, once built (from initialization mode on), or the error of the API
    /// function `name` that needs it.
    pub(super) fn model(&self, name: &str) -> CallResult<&M> {
        self.now.model.as_ref().ok_or_else(|| uninitialized(name))
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        if self.now.state != State::Error {
            self.now.state = State::Terminated;
        }
        Ok(())
    }

    /// fmi2Reset: back to instantiated with the start values.
    pub fn reset(&mut self) -> CallResult {
        self.now = Snapshot::start(self.now.interface_type);
        self.logger.reset(self.logging_on);
        Ok(())
    }

    /// Bring the model and the computed values up to date with the values set so far.
    pub(super) fn refresh(&mut self) -> CallResult {
        if !self.now.values_changed {
            return Ok(());
        }
        if self.now.state == State::InitializationMode || self.now.model.is_none() {
            self.now.model = Some(M::initialize(&self.now.values, self.now.time)?);
        }
        if let Some(model) = &self.now.model {
            model.calculate(&mut self.now.values);
        }
        self.now.values_changed = false;
        Ok(())
    }

    /// The variable `vr` if it exists and is of one of the `accepted` types. The check is
    /// inlined into the Get and Set loops; the message is built out of line.
    #[inline]
    fn variable(
        name: &str,
        vr: ValueReference,
        accepted: &[BaseType],
    ) -> CallResult<&'static Variable> {
        match M::INTERFACE.variable(vr) {
            Some(v) if accepted.contains(&v.kind.base_type()) => Ok(v),
            found => Err(Self::variable_refused(name, vr, found, accepted)),
        }
    }

    /// Why [`variable`](Self::variable) refused `vr`.
    #[cold]
    #[inline(never)]
    fn variable_refused(
        name: &str,
        vr: ValueReference,
        found: Option<&Variable>,
        accepted: &[BaseType],
    ) -> CallError {
        let interface = M::INTERFACE;
        CallError::Error(match found {
            None => format!(
                "{name}: value reference {vr} does not exist; {} has value references 0 .. {}",
                interface.model_identifier,
                interface.variables.len().saturating_sub(1)
            ),
            Some(v) => {
                let wanted: Vec<String> = accepted.iter().map(|b| format!("{b:?}")).collect();
                format!(
                    "{name}: value reference {vr} ({}) is of type {:?}, not {}",
                    v.name,
                    v.kind.base_type(),
                    wanted.join(" or ")
                )
            }
        })
    }

    /// A Get function: check `vrs` against the `accepted` types, bring the computed
    /// values up to date, and return all values to read them from.
    #[inline]
    pub fn get(
        &mut self,
        name: &str,
        accepted: &[BaseType],
        vrs: &[ValueReference],
    ) -> CallResult<&Values> {
        for &vr in vrs {
            Self::variable(name, vr, accepted)?;
        }
        if !vrs.is_empty() && self.now.state != State::Error {
            self.refresh()?;
        }
        Ok(&self.now.values)
    }

    /// A Set function: check every value (`value(k)` for `vrs[k]`) first, then store them
    /// all, so that a refused value leaves every stored value as it was.
    #[inline]
    pub fn set(
        &mut self,
        name: &str,
        accepted: &[BaseType],
        vrs: &[ValueReference],
        value: impl Fn(usize) -> Value,
    ) -> CallResult {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = Self::variable(name, vr, accepted)?;
            self.check_settable(name, v)?;
            check_value::<M>(name, v, value(k))?;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            self.now.values.set(vr, value(k));
            self.now.values.set_slope(vr, 0.0);
        }
        self.now.values_changed |= !vrs.is_empty();
        Ok(())
    }

    #[inline]
    fn check_settable(&self, name: &str, v: &Variable) -> CallResult {
        let state = self.now.state;
        let allowed = match v.causality {
            Causality::Parameter => {
                matches!(state, State::Instantiated | State::InitializationMode)
            }
            Causality::Input => true,
            Causality::CalculatedParameter | Causality::Output => false,
        };
        if allowed {
            Ok(())
        } else {
            Err(not_settable(name, v, state))
        }
    }

    /// fmi2SetRealInputDerivatives: first derivatives of Real inputs.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[ValueReference],
        orders: &[i32],
        slopes: &[f64],
    ) -> CallResult {
        const NAME: &str = "fmi2SetRealInputDerivatives";
        self.require(InterfaceType::CoSimulation, NAME)?;
        if !M::INTERFACE.can_interpolate_inputs {
            return Err(CallError::Error(format!(
                "{NAME}: this FMU does not interpolate inputs (canInterpolateInputs=\"false\")"
            )));
        }
        for ((&vr, &order), &slope) in vrs.iter().zip(orders).zip(slopes) {
            let v = Self::variable(NAME, vr, &[BaseType::Real])?;
            if v.causality != Causality::Input {
                return Err(CallError::Error(format!(
                    "{NAME}: {} is not an input",
                    v.name
                )));
            }
            if order != 1 {
                return Err(CallError::Error(format!(
                    "{NAME}: order = {order} for {} is not supported; the inputs are extrapolated linearly (order 1)",
                    v.name
                )));
            }
            if !slope.is_finite() {
                return Err(CallError::Error(format!(
                    "{NAME}: the derivative of {} = {slope} is not allowed: it must be finite",
                    v.name
                )));
            }
        }
        for (&vr, &slope) in vrs.iter().zip(slopes) {
            self.now.values.set_slope(vr, slope);
        }
        Ok(())
    }

    /// GetRealOutputDerivatives (the API function `name`): the `orders[k]`-th derivative of
    /// Real output `vrs[k]` into `out[k]`, every request checked before any is answered.
    pub fn output_derivatives(
        &mut self,
        name: &str,
        vrs: &[ValueReference],
        orders: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        self.require(InterfaceType::CoSimulation, name)?;
        let max = M::INTERFACE.max_output_derivative_order;
        if max == 0 {
            return Err(CallError::Error(format!(
                "{name}: not provided (maxOutputDerivativeOrder=\"0\")"
            )));
        }
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = Self::variable(name, vr, &[BaseType::Real])?;
            if v.causality != Causality::Output {
                return Err(CallError::Error(format!(
                    "{name}: {} is not an output",
                    v.name
                )));
            }
            if !(1..=max).contains(&order) {
                return Err(CallError::Error(format!(
                    "{name}: order = {order} for {} is not provided: the allowed orders are 1 to {max} (maxOutputDerivativeOrder)",
                    v.name
                )));
            }
        }
        let model = self.model(name)?;
        for ((slot, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
            let v = Self::variable(name, vr, &[BaseType::Real])?;
            *slot = model
                .output_derivative(&self.now.values, vr, order)
                .map_err(|why| {
                    CallError::Error(format!(
                        "{name}: the derivative of order {order} of {} is not available: {why}",
                        v.name
                    ))
                })?;
        }
        Ok(())
    }

    /// DoStep (the API function `name`) from `t` over `h`.
    pub fn do_step(&mut self, name: &str, t: f64, h: f64) -> CallResult {
        let now = self.now.time;
        if !t.is_finite() || !instant::same(t, now) {
            return Err(CallError::Error(format!(
                "{name}: currentCommunicationPoint = {t} does not match the FMU's time {now}"
            )));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(CallError::Error(format!(
                "{name}: communicationStepSize = {h} is not allowed: it must be finite and > 0"
            )));
        }
        if let Some(stop) = self
            .now
            .stop_time
            .filter(|&s| t + h > s && !instant::same(t + h, s))
        {
            return Err(CallError::Error(format!(
                "{name}: the step to {} would pass the stop time {stop}",
                t + h
            )));
        }
        let model = self.now.model.as_mut().ok_or_else(|| uninitialized(name))?;
        match model.do_step(&self.now.values, t, h) {
            Ok(()) => {
                self.now.time = t + h;
                self.now.values.extrapolate_inputs(h);
                self.now.values_changed = true;
                Ok(())
            }
            Err(e) => {
                if e.severity == Severity::Discard {
                    self.now.state = State::StepFailed;
                }
                // The model's message, as the API function that failed.
                let named = ModelError {
                    message: format!("{name}: {}", e.message),
                    ..e
                };
                Err(named.into())
            }
        }
    }

    /// The time reached by the last step (fmi2GetRealStatus(fmi2LastSuccessfulTime),
    /// fmi3DoStep's lastSuccessfulTime, fmi3's `time`).
    pub fn last_successful_time(&self) -> f64 {
        self.now.time
    }

    /// fmi2GetFMUstate: a copy of everything that changes during a simulation.
    pub fn snapshot(&self) -> Snapshot<M> {
        self.now.clone()
    }

    /// SetFMUstate (the API function `name`): continue from `snapshot`, which must be of
    /// an instance of this interface type.
    pub fn restore(&mut self, name: &str, snapshot: &Snapshot<M>) -> CallResult {
        if snapshot.interface_type != self.now.interface_type {
            return Err(CallError::Error(format!(
                "{name}: the FMU state is of an instance for {:?}; this instance is for {:?}",
                snapshot.interface_type, self.now.interface_type
            )));
        }
        self.now = snapshot.clone();
        Ok(())
    }

    /// fmi2SerializeFMUstate: the bytes of `snapshot`.
    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u8(u8::from(
            snapshot.interface_type == InterfaceType::ModelExchange,
        ));
        w.u8(snapshot.state.code());
        w.f64(snapshot.time);
        w.f64(snapshot.start_time);
        w.f64(snapshot.stop_time.unwrap_or(f64::NAN));
        for value in snapshot.values.slots() {
            match *value {
                Value::Real(v) => w.f64(v),
                Value::Integer(v) => w.i32(v),
                Value::Boolean(v) => w.u8(u8::from(v)),
            }
        }
        for &slope in snapshot.values.slopes() {
            w.f64(slope);
        }
        w.u8(u8::from(snapshot.values_changed));
        match &snapshot.model {
            Some(model) => {
                w.u8(1);
                model.save(&mut w);
            }
            None => w.u8(0),
        }
        snapshot::seal(&self.guid, &w.into_bytes())
    }

    /// fmi2DeSerializeFMUstate: read bytes written by [`Instance::serialize`] of this
    /// model, refusing anything else.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, SnapshotError> {
        let payload = snapshot::open(bytes, &self.guid)?;
        let mut r = StateReader::new(payload);
        let interface_type = match read_bool(&mut r)? {
            false => InterfaceType::CoSimulation,
            true => InterfaceType::ModelExchange,
        };
        if interface_type != self.now.interface_type {
            return Err(SnapshotError::Invalid(format!(
                "it is a state of an instance for {interface_type:?}; this instance is for {:?}",
                self.now.interface_type
            )));
        }
        // fmi2GetFMUstate cannot be called in the fatal state, so no state holds it.
        let state = State::from_code(r.u8()?)
            .filter(|&s| interface_type.states().contains(s))
            .ok_or_else(|| SnapshotError::Invalid("unknown instance state".into()))?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = Some(r.f64()?).filter(|s| !s.is_nan());
        let times_valid = time.is_finite()
            && start_time.is_finite()
            && stop_time.is_none_or(|stop| stop >= start_time);
        if !times_valid {
            return Err(SnapshotError::Invalid(format!(
                "times out of order: time {time}, start {start_time}, stop {stop_time:?}"
            )));
        }
        let template = Values::start(M::INTERFACE);
        let mut slots = Vec::with_capacity(template.slots().len());
        for slot in template.slots() {
            slots.push(match slot {
                Value::Real(_) => Value::Real(r.f64()?),
                Value::Integer(_) => Value::Integer(r.i32()?),
                Value::Boolean(_) => Value::Boolean(read_bool(&mut r)?),
            });
        }
        let slopes = (0..template.slopes().len())
            .map(|_| r.f64())
            .collect::<Result<Vec<_>, _>>()?;
        let values = Values::from_parts(&template, slots, slopes)
            .ok_or_else(|| SnapshotError::Invalid("variable table mismatch".into()))?;
        // Parameters and inputs as a master could have set them: a state edited or made
        // by another tool must not carry a value the FMU would have refused.
        for v in M::INTERFACE
            .variables
            .iter()
            .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        {
            refusal::<M>(v, values.get(v.vr)).map_err(|why| {
                SnapshotError::Invalid(format!("it holds a value that is not allowed: {why}"))
            })?;
        }
        let values_changed = read_bool(&mut r)?;
        let model = if read_bool(&mut r)? {
            let mut model = M::initialize(&values, start_time).map_err(|e| {
                SnapshotError::Invalid(format!("parameters refused: {}", e.message))
            })?;
            model.load(&mut r)?;
            Some(model)
        } else {
            None
        };
        r.finish()?;
        Ok(Snapshot {
            interface_type,
            state,
            time,
            start_time,
            stop_time,
            values,
            model,
            values_changed,
        })
    }
}

fn read_bool(r: &mut StateReader<'_>) -> Result<bool, SnapshotError> {
    match r.u8()? {
        0 => Ok(false),
        1 => Ok(true),
        other => Err(SnapshotError::Invalid(format!("{other} is not a Boolean"))),
    }
}

/// The error of the API function `name` that needs the model before it is built.
#[cold]
#[inline(never)]
pub(super) fn uninitialized(name: &str) -> CallError {
    CallError::Error(format!("{name}: the model was not initialized"))
}

/// The error of a call `name` that is not allowed in `state`.
#[cold]
#[inline(never)]
fn illegal_call(name: &str, state: State) -> CallError {
    CallError::Error(format!(
        "{name}: illegal call sequence: not allowed in state {}",
        state.name()
    ))
}

/// Why `v` cannot be set in `state`.
#[cold]
#[inline(never)]
fn not_settable(name: &str, v: &Variable, state: State) -> CallError {
    CallError::Error(format!(
        "{name}: {} ({:?}, {:?}) cannot be set in state {}",
        v.name,
        v.causality,
        v.variability,
        state.name()
    ))
}

/// [`refusal`] as a call error; an input within its range passes without the model's
/// checks (inputs have none) or any formatting.
#[inline]
fn check_value<M: Model>(name: &str, v: &Variable, value: Value) -> CallResult {
    if let (Causality::Input, Kind::Real { min, max, .. }, Value::Real(x)) =
        (v.causality, v.kind, value)
    {
        if x.is_finite() && min.is_none_or(|m| x >= m) && max.is_none_or(|m| x <= m) {
            return Ok(());
        }
    }
    refused_value::<M>(name, v, value)
}

/// The checks of [`check_value`] beyond its fast path, with the message of a refusal.
#[cold]
#[inline(never)]
fn refused_value<M: Model>(name: &str, v: &Variable, value: Value) -> CallResult {
    refusal::<M>(v, value).map_err(|why| CallError::Error(format!("{name}: {why}")))
}

/// Why `value` is not allowed for `v`, naming the variable, the value and what is
/// allowed. The model's own checks first (they know the open intervals and say what is
/// allowed), then those that the interface implies: finite Reals within min/max, Integers
/// within min/max, enumeration items. A parameter is checked by [`Model::check_parameter`]
/// on the start values with that one value changed; checks across several parameters
/// happen at ExitInitializationMode.
fn refusal<M: Model>(v: &Variable, value: Value) -> Result<(), String> {
    if v.causality == Causality::Parameter {
        let mut trial = Values::start(M::INTERFACE);
        trial.set(v.vr, value);
        M::check_parameter(&trial).map_err(|e| e.message)?;
    }
    let refuse = |shown: String, allowed: String| {
        Err(format!(
            "{} = {shown} is not allowed: the allowed range is {allowed}",
            v.name
        ))
    };
    match (v.kind, value) {
        (Kind::Real { min, max, .. }, Value::Real(x)) => {
            let inside = x.is_finite() && min.is_none_or(|m| x >= m) && max.is_none_or(|m| x <= m);
            if !inside {
                let allowed = match (min, max) {
                    (None, None) => "any finite number".to_string(),
                    (Some(low), None) => format!("[{low}, inf)"),
                    (None, Some(high)) => format!("(-inf, {high}]"),
                    (Some(low), Some(high)) => format!("[{low}, {high}]"),
                };
                return refuse(x.to_string(), allowed);
            }
        }
        (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
            let (low, high) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
            if x < low || x > high {
                return refuse(x.to_string(), format!("[{low}, {high}]"));
            }
        }
        (Kind::Enumeration { declared_type, .. }, Value::Integer(x))
            if !declared_type.contains(x) =>
        {
            return refuse(x.to_string(), declared_type.allowed());
        }
        _ => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::logging::{Defaults, Sink};
    use crate::fmus::motion_profile::{vr, MotionProfile};
    use crate::fmus::overhead_crane::{self, OverheadCrane};
    use std::ffi::CStr;

    #[derive(Debug)]
    struct Silent;

    impl Sink for Silent {
        fn emit(&self, _: Status, _: &CStr, _: &CStr) {}
    }

    fn instance<M: Model>() -> Instance<M> {
        Instance::new(
            Logger::new(Box::new(Silent), false, Defaults::StatusAlways),
            false,
            "{token}".into(),
            InterfaceType::CoSimulation,
        )
    }

    #[test]
    fn a_state_whose_stored_parameter_breaks_its_range_is_refused_by_name() {
        // v_max must be > 0; a state holding v_max = -1 (sealed with a correct checksum,
        // as a tool that edits states would) is refused, before and after initialization.
        let mut profile = instance::<MotionProfile>();
        let mut snapshot = profile.snapshot();
        snapshot.values.set(vr::V_MAX, Value::Real(-1.0));
        let bytes = profile.serialize(&snapshot);
        let message = profile.deserialize(&bytes).unwrap_err().to_string();
        assert!(message.contains("v_max = -1"), "{message}");
        profile.enter_initialization_mode().unwrap();
        profile.exit_initialization_mode("test").unwrap();
        let mut snapshot = profile.snapshot();
        snapshot.values.set(vr::V_MAX, Value::Real(-1.0));
        let bytes = profile.serialize(&snapshot);
        assert!(profile
            .deserialize(&bytes)
            .unwrap_err()
            .to_string()
            .contains("v_max = -1"));
        // The state as it was reads back.
        let good = profile.serialize(&profile.snapshot());
        assert!(profile.deserialize(&good).is_ok());
    }

    #[test]
    fn a_state_with_an_enumeration_out_of_its_items_is_refused() {
        let crane = instance::<OverheadCrane>();
        let mut snapshot = crane.snapshot();
        snapshot
            .values
            .set(overhead_crane::vr::MODE, Value::Integer(9));
        let message = crane
            .deserialize(&crane.serialize(&snapshot))
            .unwrap_err()
            .to_string();
        assert!(message.contains("mode = 9 is not allowed"), "{message}");
    }
}

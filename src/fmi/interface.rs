//! The static description of an FMU's interface: its variables, types and capabilities.
//!
//! This table is the one source of truth: the model description XML is generated from
//! it, and the export layer checks every get and set against it.

use super::model::ModelError;
use super::units::Unit;

/// An FMI 2.0 value reference. In this crate it is the variable's index in
/// [`Interface::variables`], unique across all base types.
pub type ValueReference = u32;

/// FMI 2.0 causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A value set by the user before initialization.
    Parameter,
    /// A value the FMU computes from parameters during initialization.
    CalculatedParameter,
    /// A value set by the master at each communication point.
    Input,
    /// A value the FMU computes.
    Output,
}

/// FMI 2.0 variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization, never changed afterwards.
    Fixed,
    /// Changes only at communication points (Integer and Boolean inputs and outputs).
    Discrete,
    /// May change continuously in time (Real inputs and outputs).
    Continuous,
}

/// The base type of a variable and its type-specific attributes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A floating-point variable.
    Real {
        /// Start value (required for parameters and inputs).
        start: Option<f64>,
        /// SI unit, an entry of [`Unit::CATALOGUE`].
        unit: Option<Unit>,
        /// Display unit of `unit`, such as `deg` for `rad`.
        display_unit: Option<&'static str>,
        /// Smallest allowed value.
        min: Option<f64>,
        /// Largest allowed value.
        max: Option<f64>,
    },
    /// A 32-bit integer variable.
    Integer {
        /// Start value.
        start: Option<i32>,
        /// Smallest allowed value.
        min: Option<i32>,
        /// Largest allowed value.
        max: Option<i32>,
    },
    /// A Boolean variable.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
    /// An Enumeration variable (accessed with fmi2Get/SetInteger).
    Enumeration {
        /// The declared type, an entry of [`Interface::enumerations`].
        declared_type: &'static EnumerationType,
        /// Start value: the number of an item.
        start: Option<i32>,
    },
}

/// The type of a variable, as the API functions that access it are chosen: FMI 2.0 reads
/// Integer and Enumeration through fmi2GetInteger, FMI 3.0 through fmi3GetInt32 and
/// fmi3GetInt64.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// Real (fmi2Real, fmi3Float64).
    Real,
    /// Integer (fmi2Integer, fmi3Int32).
    Integer,
    /// Enumeration (fmi2Integer, fmi3Int64).
    Enumeration,
    /// Boolean (fmi2Boolean, fmi3Boolean).
    Boolean,
}

impl Kind {
    /// The variable's type.
    pub const fn base_type(&self) -> BaseType {
        match self {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } => BaseType::Integer,
            Kind::Enumeration { .. } => BaseType::Enumeration,
            Kind::Boolean { .. } => BaseType::Boolean,
        }
    }
}

/// One model variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Name, as users script against it.
    pub name: &'static str,
    /// Value reference; equals the index in the table.
    pub vr: ValueReference,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type and type attributes.
    pub kind: Kind,
    /// One line that tells a user what the variable is.
    pub description: &'static str,
    /// For outputs: the inputs it depends on directly (direct feedthrough).
    pub depends_on: &'static [&'static str],
}

const fn real_kind(start: Option<f64>) -> Kind {
    Kind::Real {
        start,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
    }
}

impl Variable {
    const fn new(
        name: &'static str,
        vr: ValueReference,
        causality: Causality,
        variability: Variability,
        kind: Kind,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            vr,
            causality,
            variability,
            kind,
            description,
            depends_on: &[],
        }
    }

    /// A fixed Real parameter with a start value.
    pub const fn real_parameter(
        name: &'static str,
        vr: ValueReference,
        start: f64,
        description: &'static str,
    ) -> Self {
        let kind = real_kind(Some(start));
        Self::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// A continuous Real input with a start value.
    pub const fn real_input(
        name: &'static str,
        vr: ValueReference,
        start: f64,
        description: &'static str,
    ) -> Self {
        let kind = real_kind(Some(start));
        Self::new(
            name,
            vr,
            Causality::Input,
            Variability::Continuous,
            kind,
            description,
        )
    }

    /// A continuous Real output.
    pub const fn real_output(
        name: &'static str,
        vr: ValueReference,
        description: &'static str,
    ) -> Self {
        let kind = real_kind(None);
        Self::new(
            name,
            vr,
            Causality::Output,
            Variability::Continuous,
            kind,
            description,
        )
    }

    /// A fixed Real calculated parameter.
    pub const fn real_calculated(
        name: &'static str,
        vr: ValueReference,
        description: &'static str,
    ) -> Self {
        let kind = real_kind(None);
        Self::new(
            name,
            vr,
            Causality::CalculatedParameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// A fixed Integer calculated parameter.
    pub const fn integer_calculated(
        name: &'static str,
        vr: ValueReference,
        description: &'static str,
    ) -> Self {
        let kind = Kind::Integer {
            start: None,
            min: None,
            max: None,
        };
        Self::new(
            name,
            vr,
            Causality::CalculatedParameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// A fixed Boolean parameter.
    pub const fn boolean_parameter(
        name: &'static str,
        vr: ValueReference,
        start: bool,
        description: &'static str,
    ) -> Self {
        let kind = Kind::Boolean { start: Some(start) };
        Self::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// A discrete Boolean output.
    pub const fn boolean_output(
        name: &'static str,
        vr: ValueReference,
        description: &'static str,
    ) -> Self {
        let kind = Kind::Boolean { start: None };
        Self::new(
            name,
            vr,
            Causality::Output,
            Variability::Discrete,
            kind,
            description,
        )
    }

    /// A fixed Enumeration parameter whose start is an item number of `declared_type`.
    pub const fn enumeration_parameter(
        name: &'static str,
        vr: ValueReference,
        declared_type: &'static EnumerationType,
        start: i32,
        description: &'static str,
    ) -> Self {
        let kind = Kind::Enumeration {
            declared_type,
            start: Some(start),
        };
        Self::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// A fixed Integer parameter that stands for the Enumeration parameter of
    /// `declared_type` in importers that cannot set Enumeration variables (OSP libcosim
    /// and ecos skip them): 0, its start, leaves the choice to the Enumeration; an item
    /// number `1 ..= items` overrides it (see [`EnumerationType::choice_or_alias`]).
    pub const fn enumeration_alias(
        name: &'static str,
        vr: ValueReference,
        declared_type: &'static EnumerationType,
        description: &'static str,
    ) -> Self {
        let kind = Kind::Integer {
            start: Some(0),
            min: Some(0),
            max: Some(declared_type.items.len() as i32),
        };
        Self::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            kind,
            description,
        )
    }

    /// Give a Real variable its SI unit.
    pub const fn unit(mut self, unit: Unit) -> Self {
        if let Kind::Real { unit: u, .. } = &mut self.kind {
            *u = Some(unit);
        }
        self
    }

    /// Give a Real variable a display unit (one of its unit's display units).
    pub const fn display_unit(mut self, display: &'static str) -> Self {
        if let Kind::Real { display_unit, .. } = &mut self.kind {
            *display_unit = Some(display);
        }
        self
    }

    /// Give a Real variable its smallest allowed value.
    pub const fn min(mut self, value: f64) -> Self {
        if let Kind::Real { min, .. } = &mut self.kind {
            *min = Some(value);
        }
        self
    }

    /// Give a Real variable its largest allowed value.
    pub const fn max(mut self, value: f64) -> Self {
        if let Kind::Real { max, .. } = &mut self.kind {
            *max = Some(value);
        }
        self
    }

    /// Declare the inputs an output depends on directly.
    pub const fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
        self.depends_on = inputs;
        self
    }

    /// Whether the master may set this variable (parameters and inputs).
    pub fn is_settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

/// An item of an Enumeration type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationItem {
    /// The item's name.
    pub name: &'static str,
    /// One line that tells a user what the item means.
    pub description: &'static str,
}

/// An Enumeration type; item `k` (from 0) has the value `k + 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationType {
    /// The type's name, e.g. `ShaperDesign`.
    pub name: &'static str,
    /// The items in value order.
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    /// Whether `value` is the number of an item.
    pub fn contains(&self, value: i32) -> bool {
        value >= 1 && (value as usize) <= self.items.len()
    }

    /// The choice that item `value` of the Enumeration variable `name` stands for, where
    /// `choices[k]` belongs to item `k + 1`.
    pub fn choice<T: Copy>(&self, name: &str, choices: &[T], value: i32) -> Result<T, ModelError> {
        usize::try_from(value)
            .ok()
            .and_then(|k| choices.get(k.checked_sub(1)?).copied())
            .ok_or_else(|| {
                ModelError::error(format!(
                    "{name} = {value} is not allowed: the allowed range is {}",
                    self.allowed()
                ))
            })
    }

    /// The choice of the Enumeration variable `(name, value)` and its Integer alias
    /// `(alias, alias_value)` ([`Variable::enumeration_alias`]): the alias's item where it
    /// is not 0, the Enumeration's otherwise.
    pub fn choice_or_alias<T: Copy>(
        &self,
        (name, value): (&str, i32),
        (alias, alias_value): (&str, i32),
        choices: &[T],
    ) -> Result<T, ModelError> {
        match alias_value {
            0 => self.choice(name, choices, value),
            item => self
                .choice(alias, choices, item)
                .map_err(|e| ModelError::error(format!("{}, or 0 to use {name}", e.message))),
        }
    }

    /// The allowed values in words, such as `1 (none) .. 6 (EI)`.
    pub fn allowed(&self) -> String {
        let first = self.items.first().map_or("", |i| i.name);
        let last = self.items.last().map_or("", |i| i.name);
        format!("1 ({first}) .. {} ({last})", self.items.len())
    }
}

/// The DefaultExperiment of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time in seconds.
    pub start_time: f64,
    /// Stop time in seconds.
    pub stop_time: f64,
    /// Suggested communication step size in seconds.
    pub step_size: f64,
}

/// Everything an FMU declares about itself.
#[derive(Debug)]
pub struct Interface {
    /// The model name and model identifier (the shared library's name).
    pub model_identifier: &'static str,
    /// What the model is, in one sentence.
    pub description: &'static str,
    /// The variables; `variables[k].vr == k`.
    pub variables: &'static [Variable],
    /// Declared Enumeration types.
    pub enumerations: &'static [&'static EnumerationType],
    /// Default experiment.
    pub default_experiment: DefaultExperiment,
    /// Whether the FMU extrapolates inputs from fmi2SetRealInputDerivatives.
    pub can_interpolate_inputs: bool,
    /// The highest order of output derivatives [`Model::output_derivative`] gives
    /// (fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives); 0 for none.
    ///
    /// [`Model::output_derivative`]: super::Model::output_derivative
    pub max_output_derivative_order: i32,
    /// The Model Exchange interface, for an FMU that has one besides co-simulation.
    pub model_exchange: Option<ModelExchange>,
    /// The FMI 2.0 GUID and the FMI 3.0 instantiation token, each computed from its model
    /// description on first use (write `TokenCache::new()`).
    pub tokens: TokenCache,
}

/// What a Model Exchange importer sees of a model: its continuous states, each with the
/// variable that is its derivative, and its event indicators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelExchange {
    /// The continuous states in the order of fmi2GetContinuousStates.
    pub states: &'static [ContinuousState],
    /// The Real outputs that are the event indicators, whose sign changes are state
    /// events (fmi2GetEventIndicators gives their values in this order).
    pub event_indicators: &'static [ValueReference],
}

/// One continuous state: a Real variable and the Real output that is its time derivative
/// (the derivative may itself be a state, as a velocity is).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ContinuousState {
    /// The state variable.
    pub state: ValueReference,
    /// Its derivative.
    pub derivative: ValueReference,
}

impl ModelExchange {
    /// The position (from 0) of the state whose derivative is `vr`, if any.
    pub fn derivative_of(&self, vr: ValueReference) -> Option<usize> {
        self.states.iter().position(|s| s.derivative == vr)
    }
}

/// Where an interface keeps its GUID (FMI 2.0) and instantiation token (FMI 3.0) once
/// computed: writing the model description for every instantiation would cost a master
/// that creates many instances. The bytes live in the static itself, not on the heap, so
/// that unloading the library leaks nothing.
#[derive(Debug, Default)]
pub struct TokenCache {
    fmi2: std::sync::OnceLock<[u8; TOKEN_LEN]>,
    fmi3: std::sync::OnceLock<[u8; TOKEN_LEN]>,
}

/// Length of a token `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
const TOKEN_LEN: usize = 38;

/// Which version's token.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: the GUID.
    Fmi2,
    /// FMI 3.0: the instantiation token.
    Fmi3,
}

impl TokenCache {
    /// An empty cache.
    pub const fn new() -> Self {
        Self {
            fmi2: std::sync::OnceLock::new(),
            fmi3: std::sync::OnceLock::new(),
        }
    }

    /// The token of `version`, from `compute` the first time (it must give a
    /// `{8-4-4-4-12}` token, as the description writers do).
    pub fn get(&self, version: FmiVersion, compute: impl FnOnce() -> String) -> &str {
        let cell = match version {
            FmiVersion::Fmi2 => &self.fmi2,
            FmiVersion::Fmi3 => &self.fmi3,
        };
        let bytes = cell.get_or_init(|| {
            let text = compute();
            let mut bytes = [0; TOKEN_LEN];
            bytes.copy_from_slice(&text.as_bytes()[..TOKEN_LEN]);
            bytes
        });
        std::str::from_utf8(bytes).expect("a token is ASCII")
    }
}

/// A flaw in an interface table; the packager refuses to build such an FMU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InterfaceError(pub String);

impl std::fmt::Display for InterfaceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InterfaceError {}

impl Interface {
    /// The variable with value reference `vr`, if any.
    pub fn variable(&self, vr: ValueReference) -> Option<&'static Variable> {
        self.variables.get(vr as usize)
    }

    /// The variable called `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Check the table's own consistency: value references equal positions, names are
    /// unique, parameters and inputs have start values, enumerations are declared,
    /// display units belong to their units and dependencies name inputs.
    pub fn validate(&self) -> Result<(), InterfaceError> {
        let fail = |msg: String| Err(InterfaceError(format!("{}: {msg}", self.model_identifier)));
        for (k, v) in self.variables.iter().enumerate() {
            if v.vr as usize != k {
                return fail(format!(
                    "variable {} has vr {} but position {k}",
                    v.name, v.vr
                ));
            }
            if self.variables[..k].iter().any(|w| w.name == v.name) {
                return fail(format!("variable name {} is not unique", v.name));
            }
            if v.is_settable() && !has_start(&v.kind) {
                return fail(format!("{} is settable but has no start value", v.name));
            }
            if let Kind::Real {
                unit,
                display_unit: Some(d),
                ..
            } = v.kind
            {
                if !unit.is_some_and(|u| u.display_units.iter().any(|du| du.name == d)) {
                    return fail(format!(
                        "display unit {d} of {} is not one of its unit's",
                        v.name
                    ));
                }
            }
            if let Kind::Enumeration {
                declared_type,
                start,
            } = v.kind
            {
                if !self
                    .enumerations
                    .iter()
                    .any(|e| std::ptr::eq(*e, declared_type))
                {
                    return fail(format!(
                        "type {} of {} is not declared",
                        declared_type.name, v.name
                    ));
                }
                if !start.is_some_and(|s| declared_type.contains(s)) {
                    return fail(format!(
                        "start of {} is not an item of {}",
                        v.name, declared_type.name
                    ));
                }
            }
            for input in v.depends_on {
                if !self
                    .by_name(input)
                    .is_some_and(|i| i.causality == Causality::Input)
                {
                    return fail(format!(
                        "{} depends on {input}, which is not an input",
                        v.name
                    ));
                }
            }
        }
        if let Some(me) = &self.model_exchange {
            let real_unknown = |vr: ValueReference| {
                self.variable(vr).is_some_and(|v| {
                    v.kind.base_type() == BaseType::Real && v.causality == Causality::Output
                })
            };
            for s in me.states {
                if !real_unknown(s.state) || !real_unknown(s.derivative) {
                    return fail(format!(
                        "continuous state {} or its derivative {} is not a Real output",
                        s.state, s.derivative
                    ));
                }
            }
            if let Some(&z) = me.event_indicators.iter().find(|&&z| !real_unknown(z)) {
                return fail(format!("event indicator {z} is not a Real output"));
            }
        }
        Ok(())
    }
}

fn has_start(kind: &Kind) -> bool {
    match kind {
        Kind::Real { start, .. } => start.is_some(),
        Kind::Integer { start, .. } | Kind::Enumeration { start, .. } => start.is_some(),
        Kind::Boolean { start } => start.is_some(),
    }
}

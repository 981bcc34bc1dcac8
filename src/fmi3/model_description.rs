//! The FMI 3.0 modelDescription.xml of an FMU, generated from the same [`Interface`] as
//! the FMI 2.0 one, and its instantiation token.
//!
//! What the two versions write alike (units, log categories, the default experiment,
//! causality, variability and initial) comes from [`crate::fmi2::model_description`].
//! FMI 3.0 differs in: the independent variable `time` (declared first, with the value
//! reference after the table's); the instantiation token in place of the GUID (a hash of this
//! description, as the GUID is of the 2.0 one); typed variable elements (`Float64`,
//! `Int32`, `Boolean`, `Enumeration`, whose values are Int64 in the API);
//! `EnumerationType` declarations, and a `Float64Type` per unit (and display unit) that
//! the variables name as their `declaredType` (the `fmi` crate's FMI 3.0 parser takes
//! units only so, and the Reference FMUs write them so); `ModelStructure` entries that
//! name value references;
//! the co-simulation capabilities: no event mode, no intermediate update, no early
//! return, no input derivatives; and for Model Exchange, `derivative` and the event
//! indicators as value references.

use crate::fmi::{Causality, Interface, Kind, Variable};
use crate::fmi2::model_description::{
    default_experiment, flag, hash_token, initial_name, log_categories, push_opt, range_and_start,
    state_dependencies, unit_definitions, variable_attributes, GENERATION_TOOL,
};
use crate::xml::{attr, document, element, empty, Xml};

/// The complete FMI 3.0 modelDescription.xml of `interface`.
pub fn model_description(interface: &Interface) -> String {
    write_description(interface, &instantiation_token(interface))
}

/// The instantiation token of `interface`: `{8-4-4-4-12}` hex digits of a 128-bit hash
/// of its FMI 3.0 description written without it.
pub fn instantiation_token(interface: &Interface) -> String {
    hash_token(&write_description(interface, ""))
}

fn write_description(interface: &Interface, token: &str) -> String {
    let root = [
        attr("fmiVersion", "3.0"),
        attr("modelName", interface.model_identifier),
        attr("instantiationToken", token),
        attr("description", interface.description),
        attr("generationTool", GENERATION_TOOL),
        attr("variableNamingConvention", "flat"),
    ];
    document("fmiModelDescription", &root, |w| {
        model_exchange(w, interface);
        co_simulation(w, interface);
        unit_definitions(w, interface);
        type_definitions(w, interface);
        log_categories(w, "fmi3");
        default_experiment(w, interface);
        model_variables(w, interface);
        model_structure(w, interface);
    })
}

/// `<ModelExchange>`, for an interface that has one.
fn model_exchange(w: &mut Xml, interface: &Interface) {
    if interface.model_exchange.is_none() {
        return;
    }
    empty(
        w,
        "ModelExchange",
        &[
            attr("modelIdentifier", interface.model_identifier),
            flag("needsExecutionTool", false),
            flag("canBeInstantiatedOnlyOncePerProcess", false),
            flag("canGetAndSetFMUState", true),
            flag("canSerializeFMUState", true),
            flag("providesDirectionalDerivatives", false),
            flag("providesAdjointDerivatives", false),
            flag("needsCompletedIntegratorStep", false),
            flag("providesEvaluateDiscreteStates", false),
        ],
    );
}

fn co_simulation(w: &mut Xml, interface: &Interface) {
    empty(
        w,
        "CoSimulation",
        &[
            attr("modelIdentifier", interface.model_identifier),
            flag("needsExecutionTool", false),
            flag("canBeInstantiatedOnlyOncePerProcess", false),
            flag("canGetAndSetFMUState", true),
            flag("canSerializeFMUState", true),
            flag("providesDirectionalDerivatives", false),
            flag("providesAdjointDerivatives", false),
            flag("canHandleVariableCommunicationStepSize", true),
            attr(
                "maxOutputDerivativeOrder",
                interface.max_output_derivative_order,
            ),
            flag("providesIntermediateUpdate", false),
            flag("mightReturnEarlyFromDoStep", false),
            flag("canReturnEarlyAfterIntermediateUpdate", false),
            flag("hasEventMode", false),
        ],
    );
}

/// A `Float64Type` of a unit and display unit that Real variables use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct FloatType {
    unit: &'static str,
    display_unit: Option<&'static str>,
}

impl FloatType {
    /// The type of a Real variable with a unit.
    fn of(kind: &Kind) -> Option<FloatType> {
        match *kind {
            Kind::Real {
                unit: Some(unit),
                display_unit,
                ..
            } => Some(FloatType {
                unit: unit.name,
                display_unit,
            }),
            _ => None,
        }
    }

    /// Its name: the unit, and the display unit in brackets where there is one.
    fn name(self) -> String {
        match self.display_unit {
            Some(display) => format!("{} ({display})", self.unit),
            None => self.unit.to_string(),
        }
    }
}

/// The float types the variables use, each once, in order of first use.
fn float_types(interface: &Interface) -> Vec<FloatType> {
    let mut types: Vec<FloatType> = Vec::new();
    for t in interface
        .variables
        .iter()
        .filter_map(|v| FloatType::of(&v.kind))
    {
        if !types.contains(&t) {
            types.push(t);
        }
    }
    types
}

fn type_definitions(w: &mut Xml, interface: &Interface) {
    let floats = float_types(interface);
    if interface.enumerations.is_empty() && floats.is_empty() {
        return;
    }
    element(w, "TypeDefinitions", &[], |w| {
        for t in floats {
            let mut a = vec![attr("name", t.name()), attr("unit", t.unit)];
            push_opt(&mut a, "displayUnit", t.display_unit);
            empty(w, "Float64Type", &a);
        }
        for e in interface.enumerations {
            element(w, "EnumerationType", &[attr("name", e.name)], |w| {
                for (k, item) in e.items.iter().enumerate() {
                    let attributes = [
                        attr("name", item.name),
                        attr("value", k + 1),
                        attr("description", item.description),
                    ];
                    empty(w, "Item", &attributes);
                }
            });
        }
    });
}

/// The value reference of the independent variable `time`, which FMI 3.0 requires: the one
/// after the interface table's (whose value references are 0 .. n-1, as in FMI 2.0).
pub fn time_value_reference(interface: &Interface) -> u32 {
    u32::try_from(interface.variables.len()).expect("fewer than 2^32 variables")
}

fn model_variables(w: &mut Xml, interface: &Interface) {
    element(w, "ModelVariables", &[], |w| {
        let time = [
            attr("name", "time"),
            attr("valueReference", time_value_reference(interface)),
            attr("description", "Simulation time"),
            attr("causality", "independent"),
            attr("variability", "continuous"),
        ];
        empty(w, "Float64", &time);
        for v in interface.variables {
            variable(w, interface, v);
        }
    });
}

fn variable(w: &mut Xml, interface: &Interface, v: &Variable) {
    let mut a = variable_attributes(v);
    push_opt(
        &mut a,
        "declaredType",
        FloatType::of(&v.kind).map(FloatType::name),
    );
    range_and_start(&mut a, &v.kind);
    // A state's derivative names the state by its value reference.
    if let Some(me) = interface.model_exchange {
        push_opt(
            &mut a,
            "derivative",
            me.derivative_of(v.vr).map(|k| me.states[k].state),
        );
    }
    let element_name = match v.kind {
        Kind::Real { .. } => "Float64",
        Kind::Integer { .. } => "Int32",
        Kind::Boolean { .. } => "Boolean",
        Kind::Enumeration { .. } => "Enumeration",
    };
    empty(w, element_name, &a);
}

/// The value reference of the variable called `name`.
fn value_reference(interface: &Interface, name: &str) -> u32 {
    interface
        .variables
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.vr)
        .expect("Interface::validate checks that dependencies name variables")
}

fn model_structure(w: &mut Xml, interface: &Interface) {
    element(w, "ModelStructure", &[], |w| {
        for v in interface
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            let deps: Vec<String> = v
                .depends_on
                .iter()
                .map(|d| value_reference(interface, d))
                .chain(state_dependencies(interface, v))
                .map(|vr| vr.to_string())
                .collect();
            let attributes = [
                attr("valueReference", v.vr),
                attr("dependencies", deps.join(" ")),
            ];
            empty(w, "Output", &attributes);
        }
        let me = interface.model_exchange;
        for s in me.map_or(&[][..], |me| me.states) {
            empty(
                w,
                "ContinuousStateDerivative",
                &[attr("valueReference", s.derivative)],
            );
        }
        for v in interface
            .variables
            .iter()
            .filter(|v| initial_name(v.causality) == Some("calculated"))
        {
            empty(w, "InitialUnknown", &[attr("valueReference", v.vr)]);
        }
        for &z in me.map_or(&[][..], |me| me.event_indicators) {
            empty(w, "EventIndicator", &[attr("valueReference", z)]);
        }
    });
}

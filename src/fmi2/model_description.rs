//! The FMI 2.0 modelDescription.xml of an FMU, generated from its [`Interface`], and its
//! GUID; and the parts that the FMI 3.0 description (`crate::fmi3::model_description`)
//! writes the same way (units, log categories, default experiment, attribute names).
//!
//! The GUID is a hash of the description written without it, so it changes when, and
//! only when, the interface changes.

use crate::fmi::fnv1a_128;
use crate::fmi::logging::LOG_CATEGORIES;
use crate::fmi::Unit;
use crate::fmi::{Causality, Interface, Kind, ValueReference, Variability, Variable};
use crate::xml::{attr, document, element, empty, Xml};

/// The tool name written into `generationTool`.
pub const GENERATION_TOOL: &str = concat!("antisway ", env!("CARGO_PKG_VERSION"));

/// The complete modelDescription.xml of `interface`.
pub fn model_description(interface: &Interface) -> String {
    write_description(interface, &guid(interface))
}

/// The GUID of `interface`: `{8-4-4-4-12}` hex digits of a 128-bit hash of its
/// description.
pub fn guid(interface: &Interface) -> String {
    hash_token(&write_description(interface, ""))
}

/// `{8-4-4-4-12}` hex digits of the 128-bit FNV-1a hash of `text`: the GUID (FMI 2.0) or
/// instantiation token (FMI 3.0) of a description written without it.
pub(crate) fn hash_token(text: &str) -> String {
    let h = fnv1a_128(text.as_bytes());
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

pub(crate) fn flag(key: &'static str, value: bool) -> (&'static str, String) {
    (key, value.to_string())
}

fn write_description(interface: &Interface, guid: &str) -> String {
    let root = [
        attr("fmiVersion", "2.0"),
        attr("modelName", interface.model_identifier),
        attr("guid", guid),
        attr("description", interface.description),
        attr("generationTool", GENERATION_TOOL),
        attr("variableNamingConvention", "flat"),
        attr(
            "numberOfEventIndicators",
            interface
                .model_exchange
                .map_or(0, |me| me.event_indicators.len()),
        ),
    ];
    document("fmiModelDescription", &root, |w| {
        model_exchange(w, interface);
        co_simulation(w, interface);
        unit_definitions(w, interface);
        type_definitions(w, interface);
        log_categories(w, "fmi2");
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
            flag("completedIntegratorStepNotNeeded", true),
            flag("canBeInstantiatedOnlyOncePerProcess", false),
            flag("canNotUseMemoryManagementFunctions", true),
            flag("canGetAndSetFMUstate", true),
            flag("canSerializeFMUstate", true),
            flag("providesDirectionalDerivative", false),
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
            flag("canHandleVariableCommunicationStepSize", true),
            flag("canInterpolateInputs", interface.can_interpolate_inputs),
            attr(
                "maxOutputDerivativeOrder",
                interface.max_output_derivative_order,
            ),
            flag("canRunAsynchronuously", false),
            flag("canBeInstantiatedOnlyOncePerProcess", false),
            flag("canNotUseMemoryManagementFunctions", true),
            flag("canGetAndSetFMUstate", true),
            flag("canSerializeFMUstate", true),
            flag("providesDirectionalDerivative", false),
        ],
    );
}

/// The units that the variables use, each once, in order of first use.
fn used_units(interface: &Interface) -> Vec<Unit> {
    let mut units: Vec<Unit> = Vec::new();
    for v in interface.variables {
        if let Kind::Real { unit: Some(u), .. } = v.kind {
            if !units.iter().any(|known| known.name == u.name) {
                units.push(u);
            }
        }
    }
    units
}

pub(crate) fn unit_definitions(w: &mut Xml, interface: &Interface) {
    let units = used_units(interface);
    if units.is_empty() {
        return;
    }
    element(w, "UnitDefinitions", &[], |w| {
        for unit in units {
            element(w, "Unit", &[attr("name", unit.name)], |w| {
                empty(w, "BaseUnit", &unit.base_unit_attributes());
                for d in unit.display_units {
                    let attributes = [
                        attr("name", d.name),
                        attr("factor", d.factor),
                        attr("offset", d.offset),
                    ];
                    empty(w, "DisplayUnit", &attributes);
                }
            });
        }
    });
}

fn type_definitions(w: &mut Xml, interface: &Interface) {
    if interface.enumerations.is_empty() {
        return;
    }
    element(w, "TypeDefinitions", &[], |w| {
        for e in interface.enumerations {
            element(w, "SimpleType", &[attr("name", e.name)], |w| {
                element(w, "Enumeration", &[], |w| {
                    for (k, item) in e.items.iter().enumerate() {
                        let attributes = [
                            attr("name", item.name),
                            attr("value", k + 1),
                            attr("description", item.description),
                        ];
                        empty(w, "Item", &attributes);
                    }
                });
            });
        }
    });
}

/// The `<LogCategories>`, their descriptions naming the functions of `api` ("fmi2" or
/// "fmi3").
pub(crate) fn log_categories(w: &mut Xml, api: &str) {
    element(w, "LogCategories", &[], |w| {
        for c in LOG_CATEGORIES {
            let description = c.description.replace("fmi2", api);
            empty(
                w,
                "Category",
                &[attr("name", c.name), attr("description", description)],
            );
        }
    });
}

pub(crate) fn default_experiment(w: &mut Xml, interface: &Interface) {
    let e = interface.default_experiment;
    let attributes = [
        attr("startTime", e.start_time),
        attr("stopTime", e.stop_time),
        attr("stepSize", e.step_size),
    ];
    empty(w, "DefaultExperiment", &attributes);
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The `initial` attribute: exact for parameters, calculated for computed values, and
/// none for inputs (the standard does not allow one).
pub(crate) fn initial_name(c: Causality) -> Option<&'static str> {
    match c {
        Causality::Parameter => Some("exact"),
        Causality::CalculatedParameter | Causality::Output => Some("calculated"),
        Causality::Input => None,
    }
}

fn model_variables(w: &mut Xml, interface: &Interface) {
    element(w, "ModelVariables", &[], |w| {
        for v in interface.variables {
            scalar_variable(w, interface, v);
        }
    });
}

/// The attributes both versions give every variable: name, value reference,
/// description, causality, variability and initial.
pub(crate) fn variable_attributes(v: &Variable) -> Vec<(&'static str, String)> {
    let mut attributes = vec![
        attr("name", v.name),
        attr("valueReference", v.vr),
        attr("description", v.description),
        attr("causality", causality_name(v.causality)),
        attr("variability", variability_name(v.variability)),
    ];
    if let Some(initial) = initial_name(v.causality) {
        attributes.push(attr("initial", initial));
    }
    attributes
}

fn scalar_variable(w: &mut Xml, interface: &Interface, v: &Variable) {
    element(w, "ScalarVariable", &variable_attributes(v), |w| {
        let (name, mut attributes) = type_element(v);
        // A state's derivative names the state by its 1-based index.
        if let Some(me) = interface.model_exchange {
            if let Some(k) = me.derivative_of(v.vr) {
                attributes.push(attr("derivative", me.states[k].state + 1));
            }
        }
        empty(w, name, &attributes);
    });
}

pub(crate) fn push_opt(
    attributes: &mut Vec<(&'static str, String)>,
    key: &'static str,
    value: Option<impl ToString>,
) {
    if let Some(v) = value {
        attributes.push(attr(key, v));
    }
}

fn type_element(v: &Variable) -> (&'static str, Vec<(&'static str, String)>) {
    let mut a = Vec::new();
    if let Kind::Real {
        unit, display_unit, ..
    } = v.kind
    {
        push_opt(&mut a, "unit", unit.map(|u| u.name));
        push_opt(&mut a, "displayUnit", display_unit);
    }
    range_and_start(&mut a, &v.kind);
    let name = match v.kind {
        Kind::Real { .. } => "Real",
        Kind::Integer { .. } => "Integer",
        Kind::Boolean { .. } => "Boolean",
        Kind::Enumeration { .. } => "Enumeration",
    };
    (name, a)
}

/// The attributes both versions write alike after a variable's units: the declared type
/// of an Enumeration, min, max and start.
pub(crate) fn range_and_start(a: &mut Vec<(&'static str, String)>, kind: &Kind) {
    match *kind {
        Kind::Real {
            start, min, max, ..
        } => {
            push_opt(a, "min", min);
            push_opt(a, "max", max);
            push_opt(a, "start", start);
        }
        Kind::Integer { start, min, max } => {
            push_opt(a, "min", min);
            push_opt(a, "max", max);
            push_opt(a, "start", start);
        }
        Kind::Boolean { start } => push_opt(a, "start", start),
        Kind::Enumeration {
            declared_type,
            start,
        } => {
            a.push(attr("declaredType", declared_type.name));
            push_opt(a, "start", start);
        }
    }
}

/// 1-based index of a variable in `<ModelVariables>`.
fn index(interface: &Interface, name: &str) -> usize {
    interface
        .variables
        .iter()
        .position(|v| v.name == name)
        .map(|k| k + 1)
        .expect("Interface::validate checks that dependencies name variables")
}

/// The continuous states an output depends on, for Model Exchange: a state output on
/// itself, any other output on every state (a safe over-approximation).
pub(crate) fn state_dependencies<'a>(
    interface: &'a Interface,
    v: &'a Variable,
) -> impl Iterator<Item = ValueReference> + 'a {
    let states = interface.model_exchange.map_or(&[][..], |me| me.states);
    let is_state = states.iter().any(|s| s.state == v.vr);
    states
        .iter()
        .map(|s| s.state)
        .filter(move |&vr| !is_state || vr == v.vr)
}

fn model_structure(w: &mut Xml, interface: &Interface) {
    element(w, "ModelStructure", &[], |w| {
        let outputs: Vec<&Variable> = interface
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect();
        if !outputs.is_empty() {
            element(w, "Outputs", &[], |w| {
                for v in &outputs {
                    let mut deps: Vec<String> = v
                        .depends_on
                        .iter()
                        .map(|d| index(interface, d).to_string())
                        .collect();
                    deps.extend(state_dependencies(interface, v).map(|vr| (vr + 1).to_string()));
                    let attributes = [
                        attr("index", index(interface, v.name)),
                        attr("dependencies", deps.join(" ")),
                    ];
                    empty(w, "Unknown", &attributes);
                }
            });
        }
        if let Some(me) = interface.model_exchange.filter(|me| !me.states.is_empty()) {
            element(w, "Derivatives", &[], |w| {
                for s in me.states {
                    empty(w, "Unknown", &[attr("index", s.derivative + 1)]);
                }
            });
        }
        let initial_unknowns: Vec<&Variable> = interface
            .variables
            .iter()
            .filter(|v| initial_name(v.causality) == Some("calculated"))
            .collect();
        if !initial_unknowns.is_empty() {
            element(w, "InitialUnknowns", &[], |w| {
                for v in initial_unknowns {
                    empty(w, "Unknown", &[attr("index", index(interface, v.name))]);
                }
            });
        }
    });
}

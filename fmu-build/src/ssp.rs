//! The SSP 1.0 writer: a [`System`] (what is wired and bound, see
//! [`crate::systems`]) as `<name>.ssp`, holding `SystemStructure.ssd` and the FMUs under
//! `resources/`.
//!
//! The SSD is generated from the interface tables of the catalogue, so it cannot drift
//! from the FMUs: every connector's name, kind and type is a variable of the FMU, every
//! connection joins an output to an input of the same base type, and every bound value
//! has the type and range of its parameter (all checked before anything is written).
//!
//! What each importer needs, and how the SSD provides it:
//!
//! - Components state `type="application/x-fmu-sharedlibrary"` (OMSimulator's Python API
//!   skips components that leave it to the schema default) and
//!   `implementation="CoSimulation"`.
//! - The system carries OMSimulator's solver annotation (`org.openmodelica`,
//!   `oms:SimulationInformation` / `oms:FixedStepMaster`), without which OMSimulator
//!   refuses the SSD; the DefaultExperiment carries the OSP annotation
//!   (`com.opensimulationplatform`, `osp:FixedStepAlgorithm`) from which libcosim takes
//!   its step size. Both use the system's communication step.
//! - Connectors are written for every parameter, calculated parameter and output of
//!   each FMU, and for the inputs the system connects. Unconnected inputs are left out
//!   (they keep their start values): fmpy's SSP master pairs every input connector with
//!   a connection and mis-wires one that has none. Enumeration variables get no
//!   connector: an `ssc:Integer` connector would contradict the FMU's type (an error in
//!   SSP 1.0) and libcosim's SSP parser aborts on `ssc:Enumeration`.
//! - Parameters are inline `ParameterBindings` of each component (`ssv:Real`,
//!   `ssv:Integer`, `ssv:Boolean`), one parameter set per system. An Enumeration
//!   parameter is bound through its Integer alias (`mode_item`, `shaper_item`, ...:
//!   0 keeps the Enumeration, an item number overrides it), because libcosim ignores FMI
//!   2.0 Enumeration variables and ecos finds no Integer variable of that name: a binding
//!   of the Enumeration itself would change the system in fmpy and OMSimulator but not in
//!   those two. Binding an Enumeration directly is refused.
//! - The XML uses the prefixes `ssd`, `ssc` and `ssv` literally: libcosim and ecos match
//!   element names with their prefixes, not by namespace.

use crate::archive;
use crate::catalogue::Fmu;
use antisway::fmi::interface::BaseType;
use antisway::fmi::{Causality, Interface, Kind, Unit, Variable};
use antisway::fmi2::model_description::GENERATION_TOOL;
use antisway::xml::{attr, document, element, empty, Xml};
use std::path::{Path, PathBuf};

/// A value a system binds to a parameter, of the parameter's base type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Binding {
    /// An `ssv:Real` for a Real parameter.
    Real(f64),
    /// An `ssv:Integer` for an Integer parameter (an Enumeration's alias among them).
    Integer(i32),
    /// An `ssv:Boolean` for a Boolean parameter.
    Boolean(bool),
}

/// One component of the system: an instance of an FMU of the catalogue.
#[derive(Debug)]
pub struct Component {
    /// The instance name in the system.
    pub name: &'static str,
    /// The FMU's model identifier (its file is `resources/<model>.fmu`).
    pub model: &'static str,
    /// The parameter values the system binds, in groups (shared groups such as the
    /// paper's crane are written once).
    pub parameters: &'static [&'static [(&'static str, Binding)]],
}

impl Component {
    /// Every binding, group after group.
    fn bindings(&self) -> impl Iterator<Item = (&'static str, Binding)> + '_ {
        self.parameters
            .iter()
            .flat_map(|group| group.iter().copied())
    }
}

/// A connection from an output to an input: (element, connector) -> (element, connector).
pub type Connection = ((&'static str, &'static str), (&'static str, &'static str));

/// A system: components, the connections between them, and its experiment.
#[derive(Debug)]
pub struct System {
    /// The name of the SSD and of its system.
    pub name: &'static str,
    /// What the system is, in one sentence.
    pub description: &'static str,
    /// The components, in the order they are written.
    pub components: &'static [Component],
    /// The connections.
    pub connections: &'static [Connection],
    /// The communication step of the fixed-step masters \[s\].
    pub step_size: f64,
    /// The stop time of the DefaultExperiment \[s\].
    pub stop_time: f64,
    /// The name of the parameter set that holds the bindings.
    pub parameter_set: &'static str,
}

/// What [`write`] did.
#[derive(Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The archive was written here.
    Written(PathBuf),
    /// The archive was not written, for this reason (an FMU of the system is missing).
    Skipped(String),
}

/// A component with the interface of its FMU.
struct Placed {
    component: &'static Component,
    interface: &'static Interface,
}

/// The interfaces of the system's FMUs from `catalogue`, or the names of those missing.
fn place(system: &System, catalogue: &[Fmu]) -> Result<Vec<Placed>, Vec<&'static str>> {
    let mut placed = Vec::new();
    let mut missing = Vec::new();
    for component in system.components {
        match catalogue
            .iter()
            .find(|f| f.interface.model_identifier == component.model)
        {
            Some(fmu) => placed.push(Placed {
                component,
                interface: fmu.interface,
            }),
            None => missing.push(component.model),
        }
    }
    if missing.is_empty() {
        Ok(placed)
    } else {
        Err(missing)
    }
}

fn variable(
    placed: &[Placed],
    (element, connector): (&str, &str),
) -> Result<&'static Variable, String> {
    let p = placed
        .iter()
        .find(|p| p.component.name == element)
        .ok_or_else(|| format!("{element} is not a component of the system"))?;
    p.interface.by_name(connector).ok_or_else(|| {
        format!(
            "{element}.{connector}: {} has no variable {connector}",
            p.interface.model_identifier
        )
    })
}

/// Check that `v` is a parameter of the binding's type and the value within its range.
fn check_binding(v: &Variable, binding: Binding, owner: &str) -> Result<(), String> {
    let name = format!("{owner}.{}", v.name);
    if v.causality != Causality::Parameter {
        return Err(format!("{name} is bound but is not a parameter"));
    }
    match (v.kind, binding) {
        (Kind::Real { .. }, Binding::Real(x)) if x.is_finite() => Ok(()),
        (Kind::Real { .. }, Binding::Real(x)) => Err(format!("{name}: {x} is not finite")),
        (Kind::Integer { min, max, .. }, Binding::Integer(k)) => {
            let (low, high) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
            if (low..=high).contains(&k) {
                Ok(())
            } else {
                Err(format!("{name}: {k} is outside [{low}, {high}]"))
            }
        }
        (Kind::Boolean { .. }, Binding::Boolean(_)) => Ok(()),
        (Kind::Enumeration { .. }, _) => Err(format!(
            "{name} is an Enumeration: bind its Integer alias {}_item instead \
             (libcosim and ecos cannot set Enumeration variables)",
            v.name
        )),
        (kind, binding) => Err(format!(
            "{name} is a {:?} parameter, bound with {binding:?}",
            kind.base_type()
        )),
    }
}

/// Check the system against the interfaces: components unique, connections from an
/// output to an input of the same base type, each input fed once, bindings valid.
fn check(system: &System, placed: &[Placed]) -> Result<(), String> {
    for (k, p) in placed.iter().enumerate() {
        if placed[..k]
            .iter()
            .any(|q| q.component.name == p.component.name)
        {
            return Err(format!("component name {} is not unique", p.component.name));
        }
        for (name, binding) in p.component.bindings() {
            let v = variable(placed, (p.component.name, name))?;
            check_binding(v, binding, p.component.name)?;
        }
    }
    for (k, &(start, end)) in system.connections.iter().enumerate() {
        let (from, to) = (variable(placed, start)?, variable(placed, end)?);
        let shown = format!("{}.{} -> {}.{}", start.0, start.1, end.0, end.1);
        if from.causality != Causality::Output || to.causality != Causality::Input {
            return Err(format!("{shown} does not join an output to an input"));
        }
        if from.kind.base_type() != to.kind.base_type()
            || matches!(from.kind, Kind::Enumeration { .. })
            || matches!(to.kind, Kind::Enumeration { .. })
        {
            return Err(format!(
                "{shown} joins variables of different or Enumeration types"
            ));
        }
        if system.connections[..k].iter().any(|&(_, e)| e == end) {
            return Err(format!("{}.{} is fed by two connections", end.0, end.1));
        }
    }
    Ok(())
}

fn is_connected_input(system: &System, component: &str, variable: &str) -> bool {
    system
        .connections
        .iter()
        .any(|&(_, end)| end == (component, variable))
}

/// The connectors of a component: (variable, SSP kind), in the FMU's variable order.
fn connectors(system: &System, p: &Placed) -> Vec<(&'static Variable, &'static str)> {
    p.interface
        .variables
        .iter()
        .filter(|v| !matches!(v.kind, Kind::Enumeration { .. }))
        .filter_map(|v| {
            let kind = match v.causality {
                Causality::Parameter => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                Causality::Output => "output",
                Causality::Input if is_connected_input(system, p.component.name, v.name) => "input",
                Causality::Input => return None,
            };
            Some((v, kind))
        })
        .collect()
}

fn connector_type(w: &mut Xml, v: &Variable) {
    match (v.kind.base_type(), v.kind) {
        (_, Kind::Real { unit: Some(u), .. }) => empty(w, "ssc:Real", &[attr("unit", u.name)]),
        (BaseType::Real, _) => empty(w, "ssc:Real", &[]),
        (BaseType::Integer | BaseType::Enumeration, _) => empty(w, "ssc:Integer", &[]),
        (BaseType::Boolean, _) => empty(w, "ssc:Boolean", &[]),
    }
}

fn parameter_bindings(w: &mut Xml, system: &System, p: &Placed) {
    if p.component.bindings().next().is_none() {
        return;
    }
    element(w, "ssd:ParameterBindings", &[], |w| {
        element(w, "ssd:ParameterBinding", &[], |w| {
            element(w, "ssd:ParameterValues", &[], |w| {
                let set = [attr("version", "1.0"), attr("name", system.parameter_set)];
                element(w, "ssv:ParameterSet", &set, |w| {
                    element(w, "ssv:Parameters", &[], |w| {
                        for (name, binding) in p.component.bindings() {
                            element(
                                w,
                                "ssv:Parameter",
                                &[attr("name", name)],
                                |w| match binding {
                                    Binding::Real(x) => empty(w, "ssv:Real", &[attr("value", x)]),
                                    Binding::Integer(k) => {
                                        empty(w, "ssv:Integer", &[attr("value", k)])
                                    }
                                    Binding::Boolean(b) => {
                                        empty(w, "ssv:Boolean", &[attr("value", b)])
                                    }
                                },
                            );
                        }
                    });
                });
            });
        });
    });
}

fn component(w: &mut Xml, system: &System, p: &Placed) {
    let attributes = [
        attr("name", p.component.name),
        attr("description", p.interface.description),
        attr("type", "application/x-fmu-sharedlibrary"),
        attr("source", format!("resources/{}.fmu", p.component.model)),
        attr("implementation", "CoSimulation"),
    ];
    element(w, "ssd:Component", &attributes, |w| {
        element(w, "ssd:Connectors", &[], |w| {
            for (v, kind) in connectors(system, p) {
                let attributes = [
                    attr("name", v.name),
                    attr("kind", kind),
                    attr("description", v.description),
                ];
                element(w, "ssd:Connector", &attributes, |w| connector_type(w, v));
            }
        });
        parameter_bindings(w, system, p);
    });
}

/// The units of the Real connectors, each once, in order of first use.
fn used_units(system: &System, placed: &[Placed]) -> Vec<Unit> {
    let mut units: Vec<Unit> = Vec::new();
    for p in placed {
        for (v, _) in connectors(system, p) {
            if let Kind::Real { unit: Some(u), .. } = v.kind {
                if !units.iter().any(|known| known.name == u.name) {
                    units.push(u);
                }
            }
        }
    }
    units
}

fn units(w: &mut Xml, system: &System, placed: &[Placed]) {
    element(w, "ssd:Units", &[], |w| {
        for unit in used_units(system, placed) {
            element(w, "ssc:Unit", &[attr("name", unit.name)], |w| {
                empty(w, "ssc:BaseUnit", &unit.base_unit_attributes());
            });
        }
    });
}

/// OMSimulator's solver annotation of the system: a fixed-step master.
fn openmodelica_annotation(w: &mut Xml, system: &System) {
    element(w, "ssd:Annotations", &[], |w| {
        element(
            w,
            "ssc:Annotation",
            &[attr("type", "org.openmodelica")],
            |w| {
                element(w, "oms:Annotations", &[], |w| {
                    element(w, "oms:SimulationInformation", &[], |w| {
                        let master = [
                            attr("description", "oms-ma"),
                            attr("stepSize", system.step_size),
                            attr("absoluteTolerance", 1e-4),
                            attr("relativeTolerance", 1e-4),
                        ];
                        empty(w, "oms:FixedStepMaster", &master);
                    });
                });
            },
        );
    });
}

/// The DefaultExperiment, with libcosim's algorithm annotation.
fn default_experiment(w: &mut Xml, system: &System) {
    let times = [attr("startTime", 0.0), attr("stopTime", system.stop_time)];
    element(w, "ssd:DefaultExperiment", &times, |w| {
        element(w, "ssd:Annotations", &[], |w| {
            let osp = [attr("type", "com.opensimulationplatform")];
            element(w, "ssc:Annotation", &osp, |w| {
                element(w, "osp:Algorithm", &[], |w| {
                    empty(
                        w,
                        "osp:FixedStepAlgorithm",
                        &[attr("baseStepSize", system.step_size)],
                    );
                });
            });
        });
    });
}

/// The SystemStructure.ssd of the placed (and checked) components.
fn system_structure(system: &System, placed: &[Placed]) -> String {
    let root = [
        attr(
            "xmlns:ssd",
            "http://ssp-standard.org/SSP1/SystemStructureDescription",
        ),
        attr(
            "xmlns:ssc",
            "http://ssp-standard.org/SSP1/SystemStructureCommon",
        ),
        attr(
            "xmlns:ssv",
            "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
        ),
        attr(
            "xmlns:oms",
            "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
        ),
        attr(
            "xmlns:osp",
            "http://opensimulationplatform.com/SSP/OSPAnnotations",
        ),
        attr("version", "1.0"),
        attr("name", system.name),
        attr("description", system.description),
        attr("generationTool", GENERATION_TOOL),
    ];
    document("ssd:SystemStructureDescription", &root, |w| {
        let attributes = [
            attr("name", system.name),
            attr("description", system.description),
        ];
        element(w, "ssd:System", &attributes, |w| {
            element(w, "ssd:Elements", &[], |w| {
                for p in placed {
                    component(w, system, p);
                }
            });
            element(w, "ssd:Connections", &[], |w| {
                for &((start_element, start_connector), (end_element, end_connector)) in
                    system.connections
                {
                    let attributes = [
                        attr("startElement", start_element),
                        attr("startConnector", start_connector),
                        attr("endElement", end_element),
                        attr("endConnector", end_connector),
                    ];
                    empty(w, "ssd:Connection", &attributes);
                }
            });
            openmodelica_annotation(w, system);
        });
        units(w, system, placed);
        default_experiment(w, system);
    })
}

/// The SystemStructure.ssd of `system` for the FMUs of `catalogue`: `Ok(Ok(text))`, or
/// `Ok(Err(reason))` when an FMU of the system is not in the catalogue; an inconsistent
/// system is an `Err`.
pub fn ssd(system: &System, catalogue: &[Fmu]) -> Result<Result<String, String>, String> {
    let placed = match place(system, catalogue) {
        Ok(placed) => placed,
        Err(missing) => {
            let needed: Vec<_> = system.components.iter().map(|c| c.model).collect();
            return Ok(Err(format!(
                "{} not in the catalogue; the system needs {}",
                missing.join(", "),
                needed.join(", ")
            )));
        }
    };
    check(system, &placed)?;
    Ok(Ok(system_structure(system, &placed)))
}

/// The archive's file name: `<system name>.ssp`.
pub fn file_name(system: &System) -> String {
    format!("{}.ssp", system.name)
}

/// Write the archive of `system` into `out_dir`, where the FMUs of `catalogue` have been
/// packaged. When an FMU of the system is missing, nothing is written (a stale archive
/// is removed) and the reason is returned; an inconsistent system is an error.
pub fn write(system: &System, out_dir: &Path, catalogue: &[Fmu]) -> Result<Outcome, String> {
    let path = out_dir.join(file_name(system));
    let skip = |reason: String| {
        if path.exists() {
            std::fs::remove_file(&path)
                .map_err(|e| format!("cannot remove the stale {}: {e}", path.display()))?;
        }
        Ok(Outcome::Skipped(reason))
    };
    let text = match ssd(system, catalogue)? {
        Ok(text) => text,
        Err(reason) => return skip(reason),
    };
    let mut entries = vec![archive::Entry::new(
        "SystemStructure.ssd",
        text.into_bytes(),
    )];
    for c in system.components {
        let fmu = out_dir.join(format!("{}.fmu", c.model));
        if !fmu.is_file() {
            return skip(format!("{} is missing", fmu.display()));
        }
        let bytes =
            std::fs::read(&fmu).map_err(|e| format!("cannot read {}: {e}", fmu.display()))?;
        entries.push(archive::Entry::new(
            &format!("resources/{}.fmu", c.model),
            bytes,
        ));
    }
    archive::write(&path, &entries).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(Outcome::Written(path))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalogue::FMUS;
    use crate::systems::{CRANE_HOISTING_SYSTEM, CRANE_SYSTEM};
    use quick_xml::events::Event;
    use quick_xml::{Reader, XmlVersion};
    use std::collections::BTreeMap;

    /// An element of the SSD: its name, its attributes, and the names of its ancestors.
    #[derive(Debug)]
    struct Node {
        name: String,
        attributes: BTreeMap<String, String>,
        ancestors: Vec<String>,
    }

    impl Node {
        fn get(&self, key: &str) -> &str {
            self.attributes.get(key).map_or("", String::as_str)
        }
    }

    fn nodes(text: &str) -> Vec<Node> {
        let mut reader = Reader::from_str(text);
        let mut stack: Vec<String> = Vec::new();
        let mut out = Vec::new();
        loop {
            let event = reader.read_event().expect("well-formed XML");
            let (start, is_empty) = match &event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(_) => {
                    stack.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = start.name().as_ref().to_string();
            let attributes = start
                .attributes()
                .map(|a| {
                    let a = a.unwrap();
                    let key = a.key.as_ref().to_string();
                    let value = a.normalized_value(XmlVersion::Implicit1_0).unwrap();
                    (key, value.into_owned())
                })
                .collect();
            out.push(Node {
                name: name.clone(),
                attributes,
                ancestors: stack.clone(),
            });
            if !is_empty {
                stack.push(name);
            }
        }
        out
    }

    fn crane_ssd() -> String {
        ssd(&CRANE_SYSTEM, FMUS)
            .expect("consistent system")
            .expect("all FMUs in the catalogue")
    }

    /// The connectors of the component called `component`, as (name, kind).
    fn connectors_of(nodes: &[Node], component: &str) -> Vec<(String, String)> {
        let mut current = "";
        let mut out = Vec::new();
        for n in nodes {
            if n.name == "ssd:Component" {
                current = n.get("name");
            } else if n.name == "ssd:Connector" && current == component {
                out.push((n.get("name").to_string(), n.get("kind").to_string()));
            }
        }
        out
    }

    #[test]
    fn components_state_their_type_and_source_and_connectors_follow_the_interfaces() {
        let text = crane_ssd();
        let nodes = nodes(&text);
        let components: Vec<_> = nodes.iter().filter(|n| n.name == "ssd:Component").collect();
        assert_eq!(components.len(), 3);
        for (c, spec) in components.iter().zip(CRANE_SYSTEM.components) {
            assert_eq!(c.get("name"), spec.name);
            assert_eq!(c.get("type"), "application/x-fmu-sharedlibrary");
            assert_eq!(c.get("source"), format!("resources/{}.fmu", spec.model));
            let interface = FMUS
                .iter()
                .find(|f| f.interface.model_identifier == spec.model)
                .unwrap()
                .interface;
            let written = connectors_of(&nodes, spec.name);
            // Every non-Enumeration parameter, calculated parameter and output, and the
            // connected inputs, in the FMU's order; nothing else.
            let expected: Vec<(String, String)> = interface
                .variables
                .iter()
                .filter(|v| !matches!(v.kind, Kind::Enumeration { .. }))
                .filter_map(|v| {
                    let kind = match v.causality {
                        Causality::Parameter => "parameter",
                        Causality::CalculatedParameter => "calculatedParameter",
                        Causality::Output => "output",
                        Causality::Input => {
                            let fed = CRANE_SYSTEM
                                .connections
                                .iter()
                                .any(|&(_, e)| e == (spec.name, v.name));
                            if !fed {
                                return None;
                            }
                            "input"
                        }
                    };
                    Some((v.name.to_string(), kind.to_string()))
                })
                .collect();
            assert_eq!(written, expected, "{}", spec.name);
        }
        // The crane's force and acceleration inputs are not connected, so not written.
        let crane = connectors_of(&nodes, "Crane");
        assert!(!crane.iter().any(|(n, _)| n == "f_x" || n == "a_x"));
        assert!(!crane.iter().any(|(n, _)| n == "mode" || n == "solver"));
    }

    #[test]
    fn connections_join_written_outputs_to_written_inputs() {
        let text = crane_ssd();
        let nodes = nodes(&text);
        let connections: Vec<_> = nodes
            .iter()
            .filter(|n| n.name == "ssd:Connection")
            .collect();
        assert_eq!(connections.len(), 4);
        for c in connections {
            let from = connectors_of(&nodes, c.get("startElement"));
            let to = connectors_of(&nodes, c.get("endElement"));
            assert!(from.contains(&(c.get("startConnector").into(), "output".into())));
            assert!(to.contains(&(c.get("endConnector").into(), "input".into())));
        }
        let first = nodes.iter().find(|n| n.name == "ssd:Connection").unwrap();
        assert_eq!(
            (first.get("startElement"), first.get("startConnector")),
            ("Profile", "x_ref")
        );
        assert_eq!(
            (first.get("endElement"), first.get("endConnector")),
            ("Shaper", "u_x")
        );
    }

    #[test]
    fn the_system_carries_the_openmodelica_and_osp_annotations() {
        let text = crane_ssd();
        let nodes = nodes(&text);
        let master = nodes
            .iter()
            .find(|n| n.name == "oms:FixedStepMaster")
            .expect("FixedStepMaster");
        assert_eq!(master.get("stepSize"), "0.01");
        assert_eq!(master.get("description"), "oms-ma");
        assert_eq!(
            master.ancestors,
            [
                "ssd:SystemStructureDescription",
                "ssd:System",
                "ssd:Annotations",
                "ssc:Annotation",
                "oms:Annotations",
                "oms:SimulationInformation"
            ]
        );
        let annotation = nodes
            .iter()
            .find(|n| n.name == "ssc:Annotation" && n.ancestors.len() == 3)
            .unwrap();
        assert_eq!(annotation.get("type"), "org.openmodelica");
        let osp = nodes
            .iter()
            .find(|n| n.name == "osp:FixedStepAlgorithm")
            .expect("OSP algorithm");
        assert_eq!(osp.get("baseStepSize"), "0.01");
        assert!(osp.ancestors.contains(&"ssd:DefaultExperiment".to_string()));
        let experiment = nodes
            .iter()
            .find(|n| n.name == "ssd:DefaultExperiment")
            .unwrap();
        assert_eq!(
            (experiment.get("startTime"), experiment.get("stopTime")),
            ("0", "95")
        );
    }

    /// The bindings of an SSD, as "Component.name=type:value".
    fn bindings(text: &str) -> Vec<String> {
        let nodes = nodes(text);
        let mut bound = Vec::new();
        let mut component = "";
        for (k, n) in nodes.iter().enumerate() {
            match n.name.as_str() {
                "ssd:Component" => component = n.get("name"),
                "ssv:Parameter" => {
                    let value = &nodes[k + 1];
                    bound.push(format!(
                        "{component}.{}={}:{}",
                        n.get("name"),
                        value.name,
                        value.get("value")
                    ));
                }
                _ => {}
            }
        }
        bound
    }

    #[test]
    fn parameters_are_bound_with_their_types_and_enumerations_through_their_aliases() {
        let text = crane_ssd();
        let bound = bindings(&text);
        for expected in [
            "Shaper.f_n=ssv:Real:0.3153",
            "Profile.X=ssv:Real:8",
            "Crane.m=ssv:Real:7000",
            "Shaper.shaper_item=ssv:Integer:2",
            "Crane.mode_item=ssv:Integer:1",
        ] {
            assert!(
                bound.contains(&expected.to_string()),
                "{expected}: {bound:?}"
            );
        }
        assert!(!bound.iter().any(|b| b.starts_with("Shaper.shaper=")));
        let sets: Vec<_> = nodes(&text)
            .into_iter()
            .filter(|n| n.name == "ssv:ParameterSet")
            .map(|n| n.get("name").to_string())
            .collect();
        assert_eq!(sets, ["paper"; 3]);
        let hoisting = bindings(
            &ssd(&CRANE_HOISTING_SYSTEM, FMUS)
                .expect("consistent system")
                .expect("all FMUs in the catalogue"),
        );
        for expected in [
            "Shaper.track_frequency=ssv:Boolean:true",
            "Shaper.jacobian_form=ssv:Boolean:true",
            "Shaper.shaper_item=ssv:Integer:3",
            "Crane.mode_item=ssv:Integer:3",
            "Profile.hoist_change=ssv:Real:-0.6",
        ] {
            assert!(
                hoisting.contains(&expected.to_string()),
                "{expected}: {hoisting:?}"
            );
        }
    }

    #[test]
    fn the_hoisting_system_closes_the_loop_and_has_its_own_experiment() {
        let text = ssd(&CRANE_HOISTING_SYSTEM, FMUS).unwrap().unwrap();
        let nodes = nodes(&text);
        let connection = |from: (&str, &str), to: (&str, &str)| {
            nodes.iter().any(|n| {
                n.name == "ssd:Connection"
                    && (n.get("startElement"), n.get("startConnector")) == from
                    && (n.get("endElement"), n.get("endConnector")) == to
            })
        };
        assert!(connection(("Crane", "f_pendulum"), ("Shaper", "f_n_in")));
        assert!(connection(("Profile", "l_dot_ref"), ("Crane", "l_dot")));
        assert!(connection(("Shaper", "y_x"), ("Crane", "a_x")));
        let step = nodes
            .iter()
            .find(|n| n.name == "osp:FixedStepAlgorithm")
            .unwrap();
        assert_eq!(step.get("baseStepSize"), "0.002");
        let experiment = nodes
            .iter()
            .find(|n| n.name == "ssd:DefaultExperiment")
            .unwrap();
        assert_eq!(experiment.get("stopTime"), "60");
    }

    #[test]
    fn a_system_whose_fmu_is_not_in_the_catalogue_is_skipped_with_its_name() {
        let without: Vec<Fmu> = FMUS
            .iter()
            .filter(|f| f.interface.model_identifier != "MotionProfile")
            .map(|f| Fmu {
                interface: f.interface,
                package: f.package,
                library: f.library,
                fmi3_package: f.fmi3_package,
                fmi3_library: f.fmi3_library,
            })
            .collect();
        let reason = ssd(&CRANE_SYSTEM, &without).unwrap().unwrap_err();
        assert!(
            reason.starts_with("MotionProfile not in the catalogue"),
            "{reason}"
        );
    }

    fn refused(system: &System) -> String {
        ssd(system, FMUS).expect_err("an inconsistent system")
    }

    const SHAPER: Component = Component {
        name: "Shaper",
        model: "InputShaper",
        parameters: &[],
    };
    const CRANE: Component = Component {
        name: "Crane",
        model: "OverheadCrane",
        parameters: &[],
    };

    fn system(components: &'static [Component], connections: &'static [Connection]) -> System {
        System {
            name: "Test",
            description: "",
            components,
            connections,
            step_size: 0.01,
            stop_time: 1.0,
            parameter_set: "test",
        }
    }

    #[test]
    fn inconsistent_systems_are_refused_with_the_reason() {
        let backwards = system(&[SHAPER, CRANE], &[(("Crane", "x_ref"), ("Shaper", "u_x"))]);
        assert!(refused(&backwards).contains("does not join an output to an input"));

        let unknown = system(&[SHAPER, CRANE], &[(("Shaper", "y_z"), ("Crane", "x_ref"))]);
        assert!(refused(&unknown).contains("InputShaper has no variable y_z"));

        let twice = system(
            &[SHAPER, CRANE],
            &[
                (("Shaper", "y_x"), ("Crane", "x_ref")),
                (("Shaper", "y_y"), ("Crane", "x_ref")),
            ],
        );
        assert!(refused(&twice).contains("Crane.x_ref is fed by two connections"));

        const ENUMERATION_BOUND: Component = Component {
            parameters: &[&[("shaper", Binding::Integer(6))]],
            ..SHAPER
        };
        let message = refused(&system(&[ENUMERATION_BOUND], &[]));
        assert!(
            message.contains("Shaper.shaper is an Enumeration: bind its Integer alias shaper_item"),
            "{message}"
        );

        const NO_SUCH_ITEM: Component = Component {
            parameters: &[&[("shaper_item", Binding::Integer(12))]],
            ..SHAPER
        };
        assert!(refused(&system(&[NO_SUCH_ITEM], &[])).contains("12 is outside [0, 11]"));

        const REAL_ON_BOOLEAN: Component = Component {
            parameters: &[&[("track_frequency", Binding::Real(1.0))]],
            ..SHAPER
        };
        assert!(refused(&system(&[REAL_ON_BOOLEAN], &[])).contains("is a Boolean parameter"));

        const NOT_FINITE: Component = Component {
            parameters: &[&[("f_n", Binding::Real(f64::NAN))]],
            ..SHAPER
        };
        assert!(refused(&system(&[NOT_FINITE], &[])).contains("is not finite"));

        const OUTPUT_BOUND: Component = Component {
            parameters: &[&[("y_x", Binding::Real(1.0))]],
            ..SHAPER
        };
        assert!(refused(&system(&[OUTPUT_BOUND], &[])).contains("is bound but is not a parameter"));

        let duplicate = system(&[SHAPER, SHAPER], &[]);
        assert!(refused(&duplicate).contains("Shaper is not unique"));
    }

    #[test]
    fn the_archive_holds_the_ssd_and_the_fmus_and_is_removed_when_one_is_missing() {
        let dir = std::env::temp_dir().join(format!("fmu-build-ssp-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for c in CRANE_SYSTEM.components {
            std::fs::write(dir.join(format!("{}.fmu", c.model)), c.model).unwrap();
        }
        let outcome = write(&CRANE_SYSTEM, &dir, FMUS).unwrap();
        let path = dir.join("CraneSystem.ssp");
        assert_eq!(outcome, Outcome::Written(path.clone()));
        let mut archive = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let names: Vec<_> = archive
            .file_names()
            .map(|n| n.unwrap().into_owned())
            .collect();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/MotionProfile.fmu",
                "resources/InputShaper.fmu",
                "resources/OverheadCrane.fmu"
            ]
        );
        let mut ssd_text = String::new();
        std::io::Read::read_to_string(
            &mut archive.by_name("SystemStructure.ssd").unwrap(),
            &mut ssd_text,
        )
        .unwrap();
        assert_eq!(ssd_text, crane_ssd());

        std::fs::remove_file(dir.join("InputShaper.fmu")).unwrap();
        let outcome = write(&CRANE_SYSTEM, &dir, FMUS).unwrap();
        assert!(
            matches!(outcome, Outcome::Skipped(ref r) if r.contains("InputShaper.fmu is missing"))
        );
        assert!(!path.exists(), "the stale archive is removed");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

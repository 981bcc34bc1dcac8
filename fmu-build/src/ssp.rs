//! `CraneSystem.ssp`: the paper's experiment as an SSP 1.0 system of the three FMUs,
//! MotionProfile -> InputShaper -> OverheadCrane (position mode).
//!
//! The archive holds `SystemStructure.ssd` and the FMUs under `resources/`. The SSD is
//! generated from the interface tables of the catalogue, so it cannot drift from the
//! FMUs: every connector's name, kind and type is a variable of the FMU, every connection
//! joins an output to an input of the same base type, every bound value is a finite
//! number for a Real parameter, and every Enumeration the system relies on has the
//! needed start value (all checked before anything is written).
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
//!   its step size. Both use the same communication step [`STEP_SIZE`].
//! - Connectors are written for every parameter, calculated parameter and output of
//!   each FMU, and for the inputs the system connects. Unconnected inputs are left out
//!   (they keep their start values): fmpy's SSP master pairs every input connector with
//!   a connection and mis-wires one that has none. Enumeration variables get no
//!   connector: an `ssc:Integer` connector would contradict the FMU's type (an error in
//!   SSP 1.0) and libcosim's SSP parser aborts on `ssc:Enumeration`.
//! - The paper's Real parameters are inline `ParameterBindings` of each component, one
//!   parameter set called [`PARAMETER_SET`]. Enumeration parameters (the shaper design,
//!   the drive mode) are not bound: libcosim ignores FMI 2.0 Enumeration variables and
//!   ecos finds no Integer variable of that name, so a binding would change the system
//!   in fmpy and OMSimulator but not in those two. The system instead relies on the FMUs'
//!   start values (ZV shaper, position mode), and the build fails if those change.
//! - The XML uses the prefixes `ssd`, `ssc` and `ssv` literally: libcosim and ecos match
//!   element names with their prefixes, not by namespace.

use crate::archive;
use crate::catalogue::Fmu;
use antisway::fmi::interface::BaseType;
use antisway::fmi::{Causality, Interface, Kind, Unit, Variable};
use antisway::fmi2::model_description::GENERATION_TOOL;
use antisway::xml::{attr, document, element, empty, Xml};
use std::path::{Path, PathBuf};

/// The communication step of the fixed-step masters, in seconds.
pub const STEP_SIZE: f64 = 0.01;

/// The stop time of the DefaultExperiment, in seconds: the shaped move ends at about
/// 21.8 s (20.24 s of profile plus half a pendulum period, 1.59 s, of ZV shaper; 23.4 s
/// with the one-period EI or ZVD shaper), followed by 70 s of residual swing.
pub const STOP_TIME: f64 = 95.0;

/// The name of the parameter set that holds the paper's parameters.
pub const PARAMETER_SET: &str = "paper";

/// One component of the system: an instance of an FMU of the catalogue.
#[derive(Debug)]
pub struct Component {
    /// The instance name in the system.
    pub name: &'static str,
    /// The FMU's model identifier (its file is `resources/<model>.fmu`).
    pub model: &'static str,
    /// The Real parameter values the system binds.
    pub parameters: &'static [(&'static str, f64)],
    /// The Enumeration parameters the system relies on, with the item it needs: these
    /// must be the FMU's start values (they are not bound, see the module notes).
    pub enumerations: &'static [(&'static str, &'static str)],
}

/// A connection from an output to an input: (element, connector) -> (element, connector).
pub type Connection = ((&'static str, &'static str), (&'static str, &'static str));

/// A system: components and the connections between them.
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
}

/// The paper's experiment: Profile -> Shaper -> Crane.
pub const CRANE_SYSTEM: System = System {
    name: "CraneSystem",
    description: "Anti-sway input shaping of an overhead crane: a trapezoidal motion profile, shaped by a ZV shaper, drives the crane's position loops",
    components: COMPONENTS,
    connections: CONNECTIONS,
};

/// The components: the paper's scenario (Table 1, an 8 m by 4 m move, a ZV shaper
/// designed for l = 2.5 m, the crane in position mode).
const COMPONENTS: &[Component] = &[
    Component {
        name: "Profile",
        model: "MotionProfile",
        parameters: &[
            ("X", 8.0),
            ("Y", 4.0),
            ("v_max", 0.525),
            ("a_max", 0.105),
            ("t_start", 0.0),
        ],
        enumerations: &[],
    },
    Component {
        name: "Shaper",
        model: "InputShaper",
        parameters: &[("f_n", 0.3153), ("zeta", 0.0), ("V_tol", 0.05)],
        enumerations: &[("shaper", "ZV")],
    },
    Component {
        name: "Crane",
        model: "OverheadCrane",
        parameters: &[
            ("M_x", 10000.0),
            ("M_y", 2000.0),
            ("m", 7000.0),
            ("l", 2.5),
            ("g", 9.81),
        ],
        enumerations: &[("mode", "position")],
    },
];

/// The connections: the profile's positions through the shaper into the crane's
/// position references.
const CONNECTIONS: &[Connection] = &[
    (("Profile", "x_ref"), ("Shaper", "u_x")),
    (("Profile", "y_ref"), ("Shaper", "u_y")),
    (("Shaper", "y_x"), ("Crane", "x_ref")),
    (("Shaper", "y_y"), ("Crane", "y_ref")),
];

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

/// Check that `v` is a Real parameter and `value` a finite number.
fn check_real(v: &Variable, value: f64, owner: &str) -> Result<(), String> {
    let name = format!("{owner}.{}", v.name);
    match (v.causality, v.kind) {
        (Causality::Parameter, Kind::Real { .. }) if value.is_finite() => Ok(()),
        (Causality::Parameter, Kind::Real { .. }) => Err(format!("{name}: {value} is not finite")),
        _ => Err(format!("{name} is bound but is not a Real parameter")),
    }
}

/// Check that `v` is an Enumeration parameter whose start value is `item`.
fn check_enumeration(v: &Variable, item: &str, owner: &str) -> Result<(), String> {
    let name = format!("{owner}.{}", v.name);
    let Kind::Enumeration {
        declared_type,
        start,
    } = v.kind
    else {
        return Err(format!("{name} is not an Enumeration"));
    };
    let wanted = declared_type
        .items
        .iter()
        .position(|i| i.name == item)
        .ok_or_else(|| {
            format!(
                "{name}: {item} is not an item of {} ({})",
                declared_type.name,
                declared_type.allowed()
            )
        })?;
    if v.causality != Causality::Parameter || start != Some(wanted as i32 + 1) {
        return Err(format!(
            "{name}: the system needs {item}, which must be the FMU's start value: \
             libcosim and ecos cannot set Enumeration variables, so the SSP does not bind it"
        ));
    }
    Ok(())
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
        for &(name, value) in p.component.parameters {
            let v = variable(placed, (p.component.name, name))?;
            check_real(v, value, p.component.name)?;
        }
        for &(name, item) in p.component.enumerations {
            let v = variable(placed, (p.component.name, name))?;
            check_enumeration(v, item, p.component.name)?;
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

fn parameter_bindings(w: &mut Xml, p: &Placed) {
    if p.component.parameters.is_empty() {
        return;
    }
    element(w, "ssd:ParameterBindings", &[], |w| {
        element(w, "ssd:ParameterBinding", &[], |w| {
            element(w, "ssd:ParameterValues", &[], |w| {
                let set = [attr("version", "1.0"), attr("name", PARAMETER_SET)];
                element(w, "ssv:ParameterSet", &set, |w| {
                    element(w, "ssv:Parameters", &[], |w| {
                        for &(name, value) in p.component.parameters {
                            element(w, "ssv:Parameter", &[attr("name", name)], |w| {
                                empty(w, "ssv:Real", &[attr("value", value)]);
                            });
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
        parameter_bindings(w, p);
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
fn openmodelica_annotation(w: &mut Xml) {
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
                            attr("stepSize", STEP_SIZE),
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
fn default_experiment(w: &mut Xml) {
    let times = [attr("startTime", 0.0), attr("stopTime", STOP_TIME)];
    element(w, "ssd:DefaultExperiment", &times, |w| {
        element(w, "ssd:Annotations", &[], |w| {
            let osp = [attr("type", "com.opensimulationplatform")];
            element(w, "ssc:Annotation", &osp, |w| {
                element(w, "osp:Algorithm", &[], |w| {
                    empty(
                        w,
                        "osp:FixedStepAlgorithm",
                        &[attr("baseStepSize", STEP_SIZE)],
                    );
                });
            });
        });
    });
}

/// What the system is, with the Enumeration values it takes from the FMUs.
fn system_description(system: &System) -> String {
    let chain: Vec<_> = system.components.iter().map(|c| c.name).collect();
    let fixed: Vec<_> = system
        .components
        .iter()
        .flat_map(|c| {
            c.enumerations
                .iter()
                .map(move |(name, item)| format!("{}.{name} = {item}", c.name))
        })
        .collect();
    format!(
        "{} with the paper's parameters; {} are the FMUs' start values (not bound: libcosim and ecos cannot set Enumeration variables)",
        chain.join(" -> "),
        fixed.join(", ")
    )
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
            attr("description", system_description(system)),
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
            openmodelica_annotation(w);
        });
        units(w, system, placed);
        default_experiment(w);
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

    #[test]
    fn the_papers_real_parameters_are_bound_and_enumerations_are_not() {
        let text = crane_ssd();
        let nodes = nodes(&text);
        let mut bound = Vec::new();
        let mut component = "";
        for (k, n) in nodes.iter().enumerate() {
            match n.name.as_str() {
                "ssd:Component" => component = n.get("name"),
                "ssv:ParameterSet" => assert_eq!(n.get("name"), PARAMETER_SET),
                "ssv:Parameter" => {
                    let value = &nodes[k + 1];
                    assert_eq!(value.name, "ssv:Real");
                    bound.push(format!(
                        "{component}.{}={}",
                        n.get("name"),
                        value.get("value")
                    ));
                }
                _ => {}
            }
        }
        assert!(
            bound.contains(&"Shaper.f_n=0.3153".to_string()),
            "{bound:?}"
        );
        assert!(bound.contains(&"Profile.X=8".to_string()));
        assert!(bound.contains(&"Crane.m=7000".to_string()));
        assert!(!bound.iter().any(|b| b.starts_with("Shaper.shaper")));
        assert!(!bound.iter().any(|b| b.starts_with("Crane.mode")));
        let system = nodes.iter().find(|n| n.name == "ssd:System").unwrap();
        assert!(system
            .get("description")
            .contains("Shaper.shaper = ZV, Crane.mode = position"));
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
        enumerations: &[],
    };
    const CRANE: Component = Component {
        name: "Crane",
        model: "OverheadCrane",
        parameters: &[],
        enumerations: &[],
    };

    fn system(components: &'static [Component], connections: &'static [Connection]) -> System {
        System {
            name: "Test",
            description: "",
            components,
            connections,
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

        const EI: Component = Component {
            enumerations: &[("shaper", "EI")],
            ..SHAPER
        };
        let message = refused(&system(&[EI], &[]));
        assert!(
            message.contains("Shaper.shaper: the system needs EI"),
            "{message}"
        );
        assert!(message.contains("libcosim and ecos"));

        const NO_SUCH_ITEM: Component = Component {
            enumerations: &[("shaper", "ZX")],
            ..SHAPER
        };
        assert!(refused(&system(&[NO_SUCH_ITEM], &[])).contains("ZX is not an item"));

        const REAL_ON_ENUMERATION: Component = Component {
            parameters: &[("shaper", 6.0)],
            ..SHAPER
        };
        assert!(refused(&system(&[REAL_ON_ENUMERATION], &[])).contains("not a Real parameter"));

        const NOT_FINITE: Component = Component {
            parameters: &[("f_n", f64::NAN)],
            ..SHAPER
        };
        assert!(refused(&system(&[NOT_FINITE], &[])).contains("is not finite"));

        const OUTPUT_BOUND: Component = Component {
            parameters: &[("y_x", 1.0)],
            ..SHAPER
        };
        assert!(refused(&system(&[OUTPUT_BOUND], &[])).contains("not a Real parameter"));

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

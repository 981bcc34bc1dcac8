//! The checked-in model descriptions are the ones the interface tables generate, and the
//! tables are consistent.

use antisway::fmi::{Interface, Model, Values};
use antisway::fmi2::{guid, model_description};
use antisway::fmi3;
use antisway::fmus::input_shaper::InputShaper;
use antisway::fmus::motion_profile::MotionProfile;
use antisway::fmus::overhead_crane::OverheadCrane;
use std::path::PathBuf;

fn interfaces() -> Vec<&'static Interface> {
    vec![
        InputShaper::INTERFACE,
        OverheadCrane::INTERFACE,
        MotionProfile::INTERFACE,
    ]
}

#[test]
fn checked_in_descriptions_match_the_generated_ones() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for interface in interfaces() {
        let file = format!("{}.xml", interface.model_identifier);
        let versions = [
            (dir.join(&file), model_description(interface)),
            (
                dir.join("fmi3").join(&file),
                fmi3::model_description(interface),
            ),
        ];
        for (path, generated) in versions {
            let checked_in = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
            assert!(
                checked_in == generated,
                "{} drifted from the interface table in src/fmus: regenerate it with \
             `cargo run -p fmu-build -- descriptions` and review the diff",
                path.display()
            );
        }
    }
}

#[test]
fn interface_tables_are_consistent() {
    for interface in interfaces() {
        interface.validate().unwrap();
    }
}

#[test]
fn guid_is_stable_and_changes_with_the_interface() {
    // Stable: two computations agree, and it is the one written into the description.
    let interface = InputShaper::INTERFACE;
    assert_eq!(guid(interface), guid(interface));
    assert!(model_description(interface).contains(&format!("guid=\"{}\"", guid(interface))));
    // Changes with the interface: the same table with one description changed.
    let mut variables = interface.variables.to_vec();
    variables[1].description = "changed";
    let changed = Interface {
        variables: Box::leak(variables.into_boxed_slice()),
        tokens: Default::default(),
        ..*interface
    };
    assert_ne!(guid(interface), guid(&changed));
    // The FMI 3.0 instantiation token likewise, and it is not the 2.0 GUID.
    let token = fmi3::instantiation_token(interface);
    assert!(fmi3::model_description(interface).contains(&format!("instantiationToken=\"{token}\"")));
    assert_ne!(token, fmi3::instantiation_token(&changed));
    assert_ne!(token, guid(interface));
}

#[test]
fn start_values_build_a_valid_model() {
    // The defaults of every parameter must pass the model's own checks.
    InputShaper::initialize(&Values::start(InputShaper::INTERFACE), 0.0).unwrap();
    OverheadCrane::initialize(&Values::start(OverheadCrane::INTERFACE), 0.0).unwrap();
    MotionProfile::initialize(&Values::start(MotionProfile::INTERFACE), 0.0).unwrap();
}

//! Helpers shared by the Rust integration tests (each includes this module with
//! `mod common;` and uses part of it).
#![allow(dead_code)]

use fmi::fmi2::import::Fmi2Import;
use std::path::PathBuf;

/// The built `target/fmu/<name>.fmu`, imported with the `fmi` crate.
pub fn import(name: &str) -> Fmi2Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with scripts/build-fmus",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate reads the FMU")
}

/// The built `target/fmu/fmi3/<name>.fmu`, imported with the `fmi` crate's FMI 3.0 side.
pub fn import3(name: &str) -> fmi::fmi3::import::Fmi3Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu/fmi3")
        .join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with scripts/build-fmus",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate reads the FMU")
}

//! The two FMI versions fmu-build packs: what differs between their archives.

use crate::catalogue::Fmu;
use crate::platform::Platform;
use antisway::fmi::Interface;
use std::path::{Path, PathBuf};

/// An FMI version of the archives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0: `target/fmu/<id>.fmu`.
    Fmi2,
    /// FMI 3.0: `target/fmu/fmi3/<id>.fmu`.
    Fmi3,
}

impl Version {
    /// Both, in build order.
    pub const ALL: [Version; 2] = [Version::Fmi2, Version::Fmi3];

    /// The platform's `binaries/` folder in this version, if the version names it.
    pub fn folder(self, platform: &Platform) -> Option<&'static str> {
        match self {
            Version::Fmi2 => platform.fmi2_folder,
            Version::Fmi3 => Some(platform.fmi3_folder),
        }
    }

    /// The cdylib package of `fmu` for this version.
    pub fn package(self, fmu: &Fmu) -> &'static str {
        match self {
            Version::Fmi2 => fmu.package,
            Version::Fmi3 => fmu.fmi3_package,
        }
    }

    /// The library crate name of `fmu` for this version.
    pub fn library(self, fmu: &Fmu) -> &'static str {
        match self {
            Version::Fmi2 => fmu.library,
            Version::Fmi3 => fmu.fmi3_library,
        }
    }

    /// The modelDescription.xml of `interface` in this version.
    pub fn model_description(self, interface: &Interface) -> String {
        match self {
            Version::Fmi2 => antisway::fmi2::model_description(interface),
            Version::Fmi3 => antisway::fmi3::model_description(interface),
        }
    }

    /// The GUID (2.0) or instantiation token (3.0) of `interface`.
    pub fn token(self, interface: &Interface) -> String {
        match self {
            Version::Fmi2 => antisway::fmi2::guid(interface),
            Version::Fmi3 => antisway::fmi3::instantiation_token(interface),
        }
    }

    /// What the token is called.
    pub fn token_name(self) -> &'static str {
        match self {
            Version::Fmi2 => "GUID",
            Version::Fmi3 => "instantiationToken",
        }
    }

    /// The version as users read it.
    pub fn label(self) -> &'static str {
        match self {
            Version::Fmi2 => "FMI 2.0",
            Version::Fmi3 => "FMI 3.0",
        }
    }

    /// Where the archives of this version go under the target folder.
    pub fn out_dir(self, target: &Path) -> PathBuf {
        match self {
            Version::Fmi2 => target.join("fmu"),
            Version::Fmi3 => target.join("fmu").join("fmi3"),
        }
    }
}

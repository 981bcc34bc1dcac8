//! The FMUs this workspace builds.

use antisway::fmi::{Interface, Model};
use antisway::fmus::input_shaper::InputShaper;
use antisway::fmus::motion_profile::MotionProfile;
use antisway::fmus::overhead_crane::OverheadCrane;

/// One FMU: its interface and the cdylib crates that export it.
pub struct Fmu {
    /// The interface table (model description source).
    pub interface: &'static Interface,
    /// The cargo package of the FMI 2.0 cdylib.
    pub package: &'static str,
    /// Its library's crate name (the file is `lib<library>.so`, `<library>.dll`, ...).
    pub library: &'static str,
    /// The cargo package of the FMI 3.0 cdylib.
    pub fmi3_package: &'static str,
    /// Its library's crate name.
    pub fmi3_library: &'static str,
}

/// Every FMU, in build order.
pub const FMUS: &[Fmu] = &[
    Fmu {
        interface: InputShaper::INTERFACE,
        package: "input-shaper-fmu",
        library: "input_shaper_fmu",
        fmi3_package: "input-shaper-fmi3",
        fmi3_library: "input_shaper_fmi3",
    },
    Fmu {
        interface: OverheadCrane::INTERFACE,
        package: "overhead-crane-fmu",
        library: "overhead_crane_fmu",
        fmi3_package: "overhead-crane-fmi3",
        fmi3_library: "overhead_crane_fmi3",
    },
    Fmu {
        interface: MotionProfile::INTERFACE,
        package: "motion-profile-fmu",
        library: "motion_profile_fmu",
        fmi3_package: "motion-profile-fmi3",
        fmi3_library: "motion_profile_fmi3",
    },
];

//! The FMUs this workspace builds.

use antisway::fmi::{Interface, Model};
use antisway::fmus::input_shaper::InputShaper;
use antisway::fmus::motion_profile::MotionProfile;
use antisway::fmus::overhead_crane::OverheadCrane;

/// One FMU: its interface and the cdylib crate that exports it.
pub struct Fmu {
    /// The interface table (model description source).
    pub interface: &'static Interface,
    /// The cargo package of the cdylib.
    pub package: &'static str,
    /// The library's crate name (the file is `lib<library>.so`).
    pub library: &'static str,
}

/// Every FMU, in build order.
pub const FMUS: &[Fmu] = &[
    Fmu {
        interface: InputShaper::INTERFACE,
        package: "input-shaper-fmu",
        library: "input_shaper_fmu",
    },
    Fmu {
        interface: OverheadCrane::INTERFACE,
        package: "overhead-crane-fmu",
        library: "overhead_crane_fmu",
    },
    Fmu {
        interface: MotionProfile::INTERFACE,
        package: "motion-profile-fmu",
        library: "motion_profile_fmu",
    },
];

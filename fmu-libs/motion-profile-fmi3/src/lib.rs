//! The MotionProfile FMU for FMI 3.0: exports the FMI 3.0 co-simulation functions for
//! [`antisway::fmus::motion_profile::MotionProfile`].
antisway::export_fmu3!(antisway::fmus::motion_profile::MotionProfile);

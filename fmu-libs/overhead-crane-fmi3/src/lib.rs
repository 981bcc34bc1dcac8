//! The OverheadCrane FMU for FMI 3.0: exports the FMI 3.0 co-simulation functions for
//! [`antisway::fmus::overhead_crane::OverheadCrane`].
antisway::export_fmu3!(antisway::fmus::overhead_crane::OverheadCrane);

//! The InputShaper FMU for FMI 3.0: exports the FMI 3.0 co-simulation functions for
//! [`antisway::fmus::input_shaper::InputShaper`].
antisway::export_fmu3!(antisway::fmus::input_shaper::InputShaper);

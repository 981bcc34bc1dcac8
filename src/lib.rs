//! Anti-sway input shaping for overhead cranes.
//!
//! The physics, signal processing and reference command ([`shaping`], [`crane`], [`ode`],
//! [`profile`]) never mention FMI; [`fmi2`] is a generic FMI 2.0 co-simulation export
//! layer and [`fmus`] holds one thin adapter per FMU that maps a model onto it.

pub mod crane;
pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod fmus;
pub mod instant;
pub mod math;
pub mod ode;
pub mod profile;
pub mod shaping;
pub mod validation;
pub mod xml;

//! Shapers for one or two modes: each mode's design (a closed form for one frequency, or SI
//! for a band), convolved into one impulse sequence, the standard multi-mode construction.
//! SI modes are designed together: one program over all their bands, never longer than
//! the convolution of their separate designs.

use super::band::{self, Band, BandError};
use super::design::{design as closed_form, ShaperKind};
use super::ImpulseSequence;

/// One mode's design: a closed form of [`ShaperKind`], or specified insensitivity over a band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaperDesign {
    /// A closed-form design for the mode's frequency `f_n`.
    Kind(ShaperKind),
    /// Specified insensitivity: the shortest shaper that keeps `V <= V_tol` over the band.
    Si,
}

impl ShaperDesign {
    /// Every design, in the order of the FMU's enumeration: the kinds, then SI.
    pub const ALL: [ShaperDesign; ShaperKind::ALL.len() + 1] = {
        let mut all = [ShaperDesign::Si; ShaperKind::ALL.len() + 1];
        let mut k = 0;
        while k < ShaperKind::ALL.len() {
            all[k] = ShaperDesign::Kind(ShaperKind::ALL[k]);
            k += 1;
        }
        all
    };

    /// Short name ("ZV", ..., "SI").
    pub const fn name(self) -> &'static str {
        match self {
            ShaperDesign::Kind(kind) => kind.name(),
            ShaperDesign::Si => "SI",
        }
    }

    /// One sentence for the FMU's enumeration item.
    pub const fn description(self) -> &'static str {
        match self {
            ShaperDesign::Kind(kind) => kind.description(),
            ShaperDesign::Si => {
                "Specified insensitivity: the shortest shaper with V <= V_tol over the whole band [f_low, f_high], designed at initialization."
            }
        }
    }
}

/// One mode to shape for: its design, frequency, damping and band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// How the mode's shaper is designed.
    pub design: ShaperDesign,
    /// Design frequency of the closed forms \[Hz\].
    pub f_n: f64,
    /// Damping ratio, in [0, 1) (the band's damping too).
    pub zeta: f64,
    /// The band of an SI design.
    pub band: Band,
}

/// Check every parameter of `modes` at tolerance `v_tol`, designing the closed forms (which
/// is cheap) but not the SI programs.
pub fn check(modes: &[Mode], v_tol: f64) -> Result<(), BandError> {
    for mode in modes {
        closed(mode, v_tol)?;
        if mode.design == ShaperDesign::Si {
            mode.band.check_si_damping()?;
        }
    }
    Ok(())
}

/// The shaper for `modes` at tolerance `v_tol`: the closed-form designs and the joint SI
/// design over the bands of every SI mode (no longer than `duration_max`), convolved.
pub fn design(modes: &[Mode], v_tol: f64, duration_max: f64) -> Result<ImpulseSequence, BandError> {
    let mut shaper = ImpulseSequence::identity();
    for mode in modes {
        shaper = shaper.convolve(&closed(mode, v_tol)?);
    }
    let bands: Vec<Band> = modes
        .iter()
        .filter(|m| m.design == ShaperDesign::Si)
        .map(|m| m.band)
        .collect();
    if !bands.is_empty() {
        shaper = shaper.convolve(&band::design(&bands, v_tol, duration_max)?.shaper);
    }
    Ok(shaper)
}

/// The closed-form design of `mode`, the identity for SI (designed jointly); every
/// parameter is checked whatever the design.
fn closed(mode: &Mode, v_tol: f64) -> Result<ImpulseSequence, BandError> {
    let kind = match mode.design {
        ShaperDesign::Kind(kind) => kind,
        ShaperDesign::Si => ShaperKind::None,
    };
    Ok(closed_form(kind, mode.f_n, mode.zeta, v_tol)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shaping::band::largest_residual;
    use crate::shaping::residual_vibration;
    use std::f64::consts::PI;

    fn mode(design: ShaperDesign, f_n: f64, zeta: f64) -> Mode {
        let band = Band::new(("f_low", 0.9 * f_n), ("f_high", 1.1 * f_n), ("zeta", zeta)).unwrap();
        Mode {
            design,
            f_n,
            zeta,
            band,
        }
    }

    #[test]
    fn names_end_with_si() {
        let names: Vec<_> = ShaperDesign::ALL.iter().map(|d| d.name()).collect();
        assert_eq!(names.len(), 11);
        assert_eq!(names[..10], ShaperKind::ALL.map(|k| k.name()));
        assert_eq!(names[10], "SI");
        assert!(ShaperDesign::Si.description().ends_with('.'));
    }

    #[test]
    fn two_zv_modes_cancel_both_frequencies() {
        // ZV for 0.3 Hz convolved with ZV for 1.2 Hz: four impulses, both modes at V = 0,
        // and the duration the sum of the half periods (1.6667 + 0.4167 s).
        let zv = ShaperDesign::Kind(ShaperKind::Zv);
        let modes = [mode(zv, 0.3, 0.0), mode(zv, 1.2, 0.05)];
        let shaper = design(&modes, 0.05, 60.0).unwrap();
        assert_eq!(shaper.len(), 4);
        let second_half_period = 0.5 / (1.2 * (1.0 - 0.05f64 * 0.05).sqrt());
        assert!((shaper.duration() - (0.5 / 0.3 + second_half_period)).abs() < 1e-12);
        assert!(residual_vibration(&shaper, 2.0 * PI * 0.3, 0.0) < 1e-12);
        assert!(residual_vibration(&shaper, 2.0 * PI * 1.2, 0.05) < 1e-12);
    }

    #[test]
    fn a_second_none_mode_changes_nothing() {
        let zvd = ShaperDesign::Kind(ShaperKind::Zvd);
        let none = ShaperDesign::Kind(ShaperKind::None);
        let one = design(&[mode(zvd, 0.3, 0.0)], 0.05, 60.0).unwrap();
        let two = design(&[mode(zvd, 0.3, 0.0), mode(none, 1.0, 0.0)], 0.05, 60.0).unwrap();
        assert_eq!(one, two);
    }

    #[test]
    fn si_with_a_closed_form_is_their_convolution_and_two_si_modes_are_one_design() {
        let modes = [
            mode(ShaperDesign::Si, 0.3, 0.0),
            mode(ShaperDesign::Kind(ShaperKind::Zv), 1.2, 0.0),
        ];
        let mixed = design(&modes, 0.05, 60.0).unwrap();
        let si = band::design(&[modes[0].band], 0.05, 60.0).unwrap().shaper;
        let zv = closed_form(ShaperKind::Zv, 1.2, 0.0, 0.05).unwrap();
        assert_eq!(mixed, zv.convolve(&si));
        let both = [modes[0], mode(ShaperDesign::Si, 1.2, 0.0)];
        let joint = design(&both, 0.05, 60.0).unwrap();
        let bands = [both[0].band, both[1].band];
        assert_eq!(joint, band::design(&bands, 0.05, 60.0).unwrap().shaper);
        assert!(largest_residual(&joint, &bands) <= 0.05 * (1.0 + 1e-8));
    }

    #[test]
    fn check_refuses_what_design_refuses_without_the_program() {
        let mut bad = mode(ShaperDesign::Si, 0.3, 0.0);
        bad.f_n = -1.0;
        let err = check(&[bad], 0.05).unwrap_err();
        assert!(err.to_string().contains("f_n = -1"), "{err}");
        assert!(check(&[mode(ShaperDesign::Si, 0.3, 0.0)], 0.05).is_ok());
        assert!(check(&[mode(ShaperDesign::Si, 0.3, 0.0)], 1.5).is_err());
        // SI handles damping up to 0.8; the closed forms any in [0, 1).
        let err = check(&[mode(ShaperDesign::Si, 0.3, 0.9)], 0.05).unwrap_err();
        assert!(
            err.to_string()
                .contains("zeta = 0.9 is not allowed: the allowed range is [0, 0.8] for SI"),
            "{err}"
        );
        assert!(check(&[mode(ShaperDesign::Kind(ShaperKind::Zv), 0.3, 0.9)], 0.05).is_ok());
    }
}

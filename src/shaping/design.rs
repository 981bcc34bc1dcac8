//! Shaper design (DESIGN.md section 3): the kinds on offer, the parameter checks, and the
//! z-domain designs, the ZV, ZVD, ZVDD, ZVDDD family and the one-hump extra-insensitive (EI)
//! shaper, as impulse sequences whose taps are half a damped period apart. The
//! continuous-time designs (MZV, SinghoseEI, TwoHumpEI, ThreeHumpEI) are in `continuous`.

use crate::math;
use std::f64::consts::PI;

use num_complex::Complex64;

use super::continuous;
use super::ImpulseSequence;
use crate::validation::{check, positive, RangeError};

/// A refused design parameter: names the FMI variable (`f_n`, `zeta` or `V_tol`), the value
/// and the allowed range.
pub type DesignError = RangeError;

const ZETA_ALLOWED: &str = "[0, 1)";
const V_TOL_ALLOWED: &str = "(0, 1)";
const F_N_FINITE_DURATION: &str = "(0, inf), and large enough that the longest shaper's \
     duration, 2.02/(f_n sqrt(1 - zeta^2)), is finite";
/// The longest design, ThreeHumpEI's fit at `zeta = 0.2` (last impulse at 2.011 `T_d`), ends
/// before this many damped periods.
const LONGEST_SPAN: f64 = 2.02;

/// The shaper designs on offer, in the order of the FMU's enumeration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaperKind {
    /// No shaping: the identity.
    None,
    /// Zero vibration: two impulses.
    Zv,
    /// Zero vibration and derivative: three impulses.
    Zvd,
    /// ZVD with the second derivative also zero: four impulses.
    Zvdd,
    /// ZVD with the second and third derivatives also zero: five impulses.
    Zvddd,
    /// Extra-insensitive, one hump: three impulses, `V_tol` residual at the design frequency.
    Ei,
    /// Modified ZV: three impulses over 3/4 of a period, zero residual at the design mode.
    Mzv,
    /// Singhose's one-hump EI, continuous time: three impulses, exact for `zeta > 0` (the
    /// curve fit refined by Newton's method).
    SinghoseEi,
    /// Two-hump EI: four impulses, zero residual at the design frequency between two humps.
    TwoHumpEi,
    /// Three-hump EI: five impulses, `V_tol` at the design frequency and two humps beside it.
    ThreeHumpEi,
}

impl ShaperKind {
    /// Every kind, in enumeration order.
    pub const ALL: [ShaperKind; 10] = [
        ShaperKind::None,
        ShaperKind::Zv,
        ShaperKind::Zvd,
        ShaperKind::Zvdd,
        ShaperKind::Zvddd,
        ShaperKind::Ei,
        ShaperKind::Mzv,
        ShaperKind::SinghoseEi,
        ShaperKind::TwoHumpEi,
        ShaperKind::ThreeHumpEi,
    ];

    /// Short name, as in the literature ("none", "ZV", ..., "EI", "MZV", "SinghoseEI", ...).
    pub const fn name(self) -> &'static str {
        match self {
            ShaperKind::None => "none",
            ShaperKind::Zv => "ZV",
            ShaperKind::Zvd => "ZVD",
            ShaperKind::Zvdd => "ZVDD",
            ShaperKind::Zvddd => "ZVDDD",
            ShaperKind::Ei => "EI",
            ShaperKind::Mzv => "MZV",
            ShaperKind::SinghoseEi => "SinghoseEI",
            ShaperKind::TwoHumpEi => "TwoHumpEI",
            ShaperKind::ThreeHumpEi => "ThreeHumpEI",
        }
    }

    /// One sentence for the FMU's enumeration item.
    pub const fn description(self) -> &'static str {
        match self {
            ShaperKind::None => "No shaping: the command passes through unchanged.",
            ShaperKind::Zv => {
                "Zero vibration: 2 impulses over half a period, no residual sway at the design frequency."
            }
            ShaperKind::Zvd => {
                "Zero vibration and derivative: 3 impulses over one period, robust to frequency errors."
            }
            ShaperKind::Zvdd => {
                "ZVD with zero second derivative: 4 impulses over 1.5 periods, more robust still."
            }
            ShaperKind::Zvddd => {
                "ZVD with zero second and third derivatives: 5 impulses over 2 periods, the most robust of the ZV family."
            }
            ShaperKind::Ei => {
                "Extra-insensitive: 3 impulses over one period, V_tol residual at the design frequency, a wide V_tol band."
            }
            ShaperKind::Mzv => {
                "Modified ZV: 3 impulses over 3/4 period, no residual sway at the design mode, shorter than ZVD."
            }
            ShaperKind::SinghoseEi => {
                "Singhose's EI: 3 impulses over one period, V_tol at the design frequency; exact when damped, zeta <= 0.3."
            }
            ShaperKind::TwoHumpEi => {
                "Two-hump EI: 4 impulses over 1.5 periods, two V_tol humps, very wide band; V_tol 5 % if zeta > 0 (<= 0.3)."
            }
            ShaperKind::ThreeHumpEi => {
                "Three-hump EI: 5 impulses over 2 periods, three V_tol humps, widest band; V_tol 5 % if zeta > 0 (<= 0.2)."
            }
        }
    }
}

/// Design the impulse sequence of `kind` for a mode of frequency `f_n` (Hz) and damping
/// ratio `zeta`; `v_tol` is the tolerance of the EI kinds (a fraction, 0.05 = 5 %).
///
/// All three parameters are checked whatever the kind, so a wrong value is reported even
/// while the current kind ignores it; the curve-fitted kinds (SinghoseEI, TwoHumpEI,
/// ThreeHumpEI) then also refuse a `zeta` beyond their fit and, for `zeta > 0`, a `V_tol` the
/// fit was not made for (see `continuous`). Allowed ranges:
/// - `f_n` in (0, inf) (and not so small that the shaper duration overflows);
/// - `zeta` in [0, 1);
/// - `V_tol` in (0, 1): at 0 the EI's two zeros merge (Delta = 0) and it degenerates into the
///   ZVD; at 1 (Delta = 1/2) its middle impulse vanishes and the design frequency is not
///   attenuated at all; above 1 the middle impulse is negative. Every value in between gives
///   a proper one-hump EI with positive impulses, for every `zeta` in [0, 1).
///
/// The z-domain kinds' taps are `T = pi/omega_d` apart (half the damped period, `omega_d = 2 pi f_n
/// sqrt(1 - zeta^2)`), the first at t = 0, and the amplitudes sum to one (unity DC gain).
/// With `p = -exp(-zeta pi/sqrt(1 - zeta^2))` the mode's pole sampled at `T`:
/// - ZV, ZVD, ZVDD, ZVDDD: `H(z) = (1 - p z^-1)^n / (1 - p)^n`, n = 1, 2, 3, 4;
/// - EI: zeros `r e^{±j pi (1 - Delta)}`, `r = |p|`, `Delta = (2/pi) atan(sqrt(V_tol))`, so
///   `H(z) = (1 + 2 r c z^-1 + r^2 z^-2) / (1 + 2 r c + r^2)` with `c = cos(Delta pi)`.
///
/// For `zeta > 0` the EI keeps the paper's zero angles at the damped pole's radius (the
/// reasons are on `ei_zeros` in the source): its taps stay positive,
/// `V(omega_n) = 2 r^2 (1 - c)/(1 + 2 r c + r^2)` never exceeds `V_tol` (equality at
/// `zeta = 0`), and the band where `V <= V_tol` is at least as wide as the undamped one.
pub fn design(
    kind: ShaperKind,
    f_n: f64,
    zeta: f64,
    v_tol: f64,
) -> Result<ImpulseSequence, DesignError> {
    let period = validated_period(f_n, zeta, v_tol)?;
    let r = pole_radius(zeta);
    let pole = Complex64::new(-r, 0.0);
    let in_periods = match kind {
        ShaperKind::None => z_domain(&[]),
        ShaperKind::Zv => z_domain(&[pole]),
        ShaperKind::Zvd => z_domain(&[pole; 2]),
        ShaperKind::Zvdd => z_domain(&[pole; 3]),
        ShaperKind::Zvddd => z_domain(&[pole; 4]),
        ShaperKind::Ei => z_domain(&ei_zeros(r, ei_delta(v_tol))),
        ShaperKind::Mzv => continuous::mzv(zeta),
        ShaperKind::SinghoseEi => continuous::singhose_ei(zeta, v_tol)?,
        ShaperKind::TwoHumpEi => continuous::two_hump_ei(zeta, v_tol)?,
        ShaperKind::ThreeHumpEi => continuous::three_hump_ei(zeta, v_tol)?,
    };
    Ok(ImpulseSequence {
        times: in_periods.times.iter().map(|t| t * period).collect(),
        amplitudes: in_periods.amplitudes,
    })
}

/// Check the three parameters (whatever the kind) and return the damped period `T_d`.
fn validated_period(f_n: f64, zeta: f64, v_tol: f64) -> Result<f64, DesignError> {
    positive("f_n", f_n)?;
    check("zeta", zeta, ZETA_ALLOWED, |z| (0.0..1.0).contains(&z))?;
    check("V_tol", v_tol, V_TOL_ALLOWED, |v| v > 0.0 && v < 1.0)?;
    let period = damped_period(f_n, zeta);
    check("f_n", f_n, F_N_FINITE_DURATION, |_| {
        (LONGEST_SPAN * period).is_finite()
    })?;
    Ok(period)
}

/// `sqrt(1 - zeta^2)`, accurate for `zeta` near 1.
pub(super) fn damped_fraction(zeta: f64) -> f64 {
    ((1.0 - zeta) * (1.0 + zeta)).sqrt()
}

/// The damped period `T_d = 2 pi/omega_d = 1/(f_n sqrt(1 - zeta^2))`, in seconds.
fn damped_period(f_n: f64, zeta: f64) -> f64 {
    1.0 / (f_n * damped_fraction(zeta))
}

/// The z-domain FIR filter in `z^-1` with these zeros (the mode's sampled pole `-r` for the
/// ZV family, the EI's pair): taps half a damped period apart, times in `T_d`.
fn z_domain(zeros: &[Complex64]) -> ImpulseSequence {
    let amplitudes = taps_from_zeros(zeros);
    let times = (0..amplitudes.len()).map(|k| 0.5 * k as f64).collect();
    ImpulseSequence { amplitudes, times }
}

/// `|p| = exp(-zeta pi/sqrt(1 - zeta^2))`: the mode's decay over half a damped period.
fn pole_radius(zeta: f64) -> f64 {
    math::exp(-zeta * PI / damped_fraction(zeta))
}

/// EI zero offset Delta (fraction of `omega_n`) from the tolerance, inverting
/// `V(omega_n) = tan^2(Delta pi/2)` of the undamped design.
fn ei_delta(v_tol: f64) -> f64 {
    2.0 / PI * math::atan(v_tol.sqrt())
}

/// The EI's conjugate pair `r e^{±j pi (1 - Delta)}`, `r` the damped pole's radius.
///
/// DESIGN.md puts the zeros at the sampled poles of the modes at `omega_n (1 -/+ Delta)`,
/// `R_lo e^{j pi (1 - Delta)}` and `R_hi e^{j pi (1 + Delta)}` with `R = r^{1 -/+ Delta}`. For
/// `zeta > 0` they are no conjugate pair (the conjugate of the second has the first's angle
/// but radius `R_hi != R_lo`), so three real taps cannot hold both. We keep their angles and
/// give both the geometric-mean radius `sqrt(R_lo R_hi) = r`. In log-polar coordinates, where
/// the damped mode's locus `omega -> exp(-(zeta omega + j omega_d) T)` is a straight line
/// through the pole `p = -r`, the pair then lies point-symmetrically about `p`, so the notches
/// near `omega_n (1 -/+ Delta)` are about equally deep: exact zeros at `zeta = 0`, a small
/// floor for `zeta > 0` (0.43 % and 0.41 % at `zeta = 0.05`, `V_tol = 5 %`). This gives a
/// closed form with positive taps for every `zeta` in [0, 1) and `V_tol` in (0, 1), the
/// paper's EI at `zeta = 0`, the damped ZVD as `V_tol -> 0`, and
/// `V(omega_n) = 2 r^2 (1 - c)/(1 + 2 r c + r^2)`, `c = cos(Delta pi)`, which grows with `r`
/// and so never exceeds its undamped value `tan^2(Delta pi/2) = V_tol`: damping only lowers
/// the hump.
///
/// Re-solving Delta so that `V(omega_n) = V_tol` exactly under damping was rejected: the
/// hump's maximum then moves below `omega_n` and exceeds `V_tol` (by 7e-6 at `zeta = 0.05`),
/// which splits the `V <= V_tol` band in two, and above `zeta` of about 0.5 no positive taps
/// reach `V_tol` at all.
fn ei_zeros(r: f64, delta: f64) -> Vec<Complex64> {
    let zero = math::from_polar(r, PI * (1.0 - delta));
    vec![zero, zero.conj()]
}

/// Taps of `prod_k (1 - z_k z^-1)` for zeros closed under conjugation (so the taps are
/// real), scaled to unity DC gain. The gain `prod_k (1 - z_k)` is positive: every zero lies
/// in the left half of the unit disc.
fn taps_from_zeros(zeros: &[Complex64]) -> Vec<f64> {
    let mut poly = vec![Complex64::new(1.0, 0.0)];
    for &zero in zeros {
        poly.push(Complex64::new(0.0, 0.0));
        for k in (1..poly.len()).rev() {
            let lower = poly[k - 1];
            poly[k] -= zero * lower;
        }
    }
    let dc_gain: f64 = poly.iter().map(|c| c.re).sum();
    poly.iter().map(|c| c.re / dc_gain).collect()
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::shaping::sensitivity::{insensitivity, residual_vibration};

    /// The paper's design frequency: f_n = sqrt(9.81/2.5)/(2 pi) Hz (DESIGN.md section 2).
    const F_N: f64 = 0.3153;
    /// The usual EI tolerance, 5 %.
    const V_TOL: f64 = 0.05;

    fn omega_n() -> f64 {
        2.0 * PI * F_N
    }

    fn shaper(kind: ShaperKind, zeta: f64, v_tol: f64) -> ImpulseSequence {
        design(kind, F_N, zeta, v_tol).expect("valid parameters")
    }

    fn assert_close(actual: &[f64], expected: &[f64], tol: f64) {
        assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
        for (a, e) in actual.iter().zip(expected) {
            assert!(
                (a - e).abs() <= tol,
                "{actual:?} vs {expected:?} (tol {tol})"
            );
        }
    }

    fn binomial(n: u32, k: u32) -> f64 {
        (0..k).fold(1.0, |acc, i| acc * f64::from(n - i) / f64::from(i + 1))
    }

    /// Damped ZV^n closed form: A_k = C(n, k) K^k / (1 + K)^n, K = exp(-zeta pi/sqrt(1-zeta^2)).
    fn damped_zv_family(n: u32, zeta: f64) -> Vec<f64> {
        let k = math::exp(-zeta * PI / (1.0 - zeta * zeta).sqrt());
        (0..=n)
            .map(|i| binomial(n, i) * k.powi(i as i32) / (1.0 + k).powi(n as i32))
            .collect()
    }

    const ZV_FAMILY: [(ShaperKind, u32); 4] = [
        (ShaperKind::Zv, 1),
        (ShaperKind::Zvd, 2),
        (ShaperKind::Zvdd, 3),
        (ShaperKind::Zvddd, 4),
    ];

    #[test]
    fn names_and_descriptions() {
        let names: Vec<_> = ShaperKind::ALL.iter().map(|k| k.name()).collect();
        assert_eq!(
            names,
            [
                "none",
                "ZV",
                "ZVD",
                "ZVDD",
                "ZVDDD",
                "EI",
                "MZV",
                "SinghoseEI",
                "TwoHumpEI",
                "ThreeHumpEI"
            ]
        );
        for kind in ShaperKind::ALL {
            let text = kind.description();
            assert!(text.ends_with('.') && text.len() < 120, "{text}");
        }
    }

    #[test]
    fn none_is_the_identity() {
        assert_eq!(
            shaper(ShaperKind::None, 0.1, V_TOL),
            ImpulseSequence::identity()
        );
    }

    #[test]
    fn undamped_zv_family_is_binomial() {
        // zeta = 0: p = -1, H(z) = (1 + z^-1)^n / 2^n (DESIGN.md section 3).
        let expected: [&[f64]; 4] = [
            &[0.5, 0.5],
            &[0.25, 0.5, 0.25],
            &[1.0 / 8.0, 3.0 / 8.0, 3.0 / 8.0, 1.0 / 8.0],
            &[1.0 / 16.0, 4.0 / 16.0, 6.0 / 16.0, 4.0 / 16.0, 1.0 / 16.0],
        ];
        for ((kind, _), amplitudes) in ZV_FAMILY.iter().zip(expected) {
            assert_close(&shaper(*kind, 0.0, V_TOL).amplitudes, amplitudes, 1e-15);
        }
    }

    /// The kinds that refuse part of the general ranges: the curve-fitted EI designs.
    const FITTED: [ShaperKind; 3] = [
        ShaperKind::SinghoseEi,
        ShaperKind::TwoHumpEi,
        ShaperKind::ThreeHumpEi,
    ];

    #[test]
    fn undamped_times_are_multiples_of_half_the_period() {
        // zeta = 0: T = pi/omega_n = 1/(2 f_n) = 1.5858 s for the paper's crane; every kind but
        // MZV (impulses 3/8 of a period apart) puts its impulses on that grid.
        let half_period = 1.0 / (2.0 * F_N);
        for kind in ShaperKind::ALL
            .into_iter()
            .filter(|&k| k != ShaperKind::Mzv)
        {
            let s = shaper(kind, 0.0, V_TOL);
            let expected: Vec<f64> = (0..s.len()).map(|k| k as f64 * half_period).collect();
            assert_close(&s.times, &expected, 1e-12);
        }
    }

    #[test]
    fn ei_from_the_papers_delta_reproduces_its_taps() {
        // The paper: Delta = 0.14 gives taps [0.26249, 0.47502, 0.26249], i.e.
        // [1, 2 cos(0.14 pi), 1] / (2 + 2 cos(0.14 pi)).
        let taps = taps_from_zeros(&ei_zeros(1.0, 0.14));
        assert_close(&taps, &[0.26249, 0.47502, 0.26249], 1e-5);
    }

    #[test]
    fn ei_delta_for_five_percent_is_the_papers() {
        // tan^2(Delta pi/2) = 0.05 gives Delta = (2/pi) atan(sqrt(0.05)) = 0.140049, which the
        // paper rounds to 0.14 (and Delta = 0.14 gives tan^2(0.07 pi) = 4.996 %).
        assert!((ei_delta(V_TOL) - 0.14).abs() < 1e-3);
        assert!((ei_delta(V_TOL) - 0.140_049).abs() < 1e-6);
        assert!((math::tan(0.07 * PI).powi(2) - 0.049_964).abs() < 1e-6);
    }

    #[test]
    fn undamped_ei_for_five_percent() {
        // With c = cos(Delta pi) = (1 - V)/(1 + V) the taps are exactly Singhose's undamped EI
        // [(1 + V)/4, (1 - V)/2, (1 + V)/4] = [0.2625, 0.475, 0.2625]; the paper's printed
        // [0.26249, 0.47502, 0.26249] come from Delta rounded down to 0.14, hence 2e-5.
        let s = shaper(ShaperKind::Ei, 0.0, V_TOL);
        assert_close(&s.amplitudes, &[0.2625, 0.475, 0.2625], 1e-15);
        assert_close(&s.amplitudes, &[0.26249, 0.47502, 0.26249], 2e-5);
    }

    #[test]
    fn damped_zv_family_matches_the_closed_form() {
        // Expanding (1 - p z^-1)^n with p = -K: A_k = C(n, k) K^k / (1 + K)^n, taps
        // t_k = k pi/omega_d. n = 1 is the classic damped ZV A = [1, K]/(1 + K), t_2 = pi/omega_d;
        // n = 2 the damped ZVD [1, 2K, K^2]/(1 + K)^2.
        for zeta in [0.05_f64, 0.1, 0.3] {
            let omega_d = omega_n() * (1.0 - zeta * zeta).sqrt();
            for (kind, n) in ZV_FAMILY {
                let s = shaper(kind, zeta, V_TOL);
                assert_close(&s.amplitudes, &damped_zv_family(n, zeta), 1e-14);
                let times: Vec<f64> = (0..=n).map(|k| f64::from(k) * PI / omega_d).collect();
                assert_close(&s.times, &times, 1e-12);
            }
        }
    }

    #[test]
    fn damped_zv_family_cancels_the_mode() {
        // Every design in the family has a zero at the sampled pole, so the continuous-time
        // residual vibration V(omega_n, zeta) is zero up to rounding.
        for zeta in [0.0, 0.05, 0.1, 0.3] {
            for (kind, _) in ZV_FAMILY {
                let v = residual_vibration(&shaper(kind, zeta, V_TOL), omega_n(), zeta);
                assert!(v < 1e-12, "{} zeta {zeta}: V = {v:e}", kind.name());
            }
        }
    }

    /// sum A_i = 1, A_i >= 0, t_1 = 0, times ascending, and within the overflow guard.
    pub(in crate::shaping) fn assert_proper(s: &ImpulseSequence, f_n: f64, zeta: f64) {
        let sum: f64 = s.amplitudes.iter().sum();
        assert!((sum - 1.0).abs() < 1e-14, "sum {sum}: {s:?}");
        assert!(s.amplitudes.iter().all(|&a| a >= 0.0), "{s:?}");
        assert_eq!(s.times[0], 0.0);
        assert!(s.times.windows(2).all(|w| w[0] < w[1]), "{s:?}");
        assert!(
            s.duration() <= LONGEST_SPAN * damped_period(f_n, zeta),
            "{s:?}"
        );
    }

    #[test]
    fn every_design_is_a_proper_impulse_sequence() {
        // Over the whole general range; the fitted kinds refuse part of it (their own ranges
        // are covered in `continuous`), and only with zeta > 0 or beyond their fit.
        for zeta in [0.0, 0.05, 0.3, 0.9, 0.999_999, 1.0 - f64::EPSILON] {
            for v_tol in [1e-9, V_TOL, 0.5, 0.999] {
                for kind in ShaperKind::ALL {
                    match design(kind, F_N, zeta, v_tol) {
                        Ok(s) => assert_proper(&s, F_N, zeta),
                        Err(e) => assert!(FITTED.contains(&kind) && zeta > 0.0, "{e}"),
                    }
                }
            }
        }
    }

    #[test]
    fn damped_ei_hump_at_the_design_frequency_follows_the_closed_form() {
        // V(omega_n) = 2 r^2 (1 - c)/(1 + 2 r c + r^2), r = K, c = cos(Delta pi): below V_tol
        // for zeta > 0, equal to it for zeta = 0 (tan^2(Delta pi/2)).
        for v_tol in [0.01, V_TOL, 0.2] {
            let c = math::cos(ei_delta(v_tol) * PI);
            for zeta in [0.0, 0.05, 0.1, 0.3, 0.6] {
                let r = pole_radius(zeta);
                let expected = 2.0 * r * r * (1.0 - c) / (1.0 + 2.0 * r * c + r * r);
                let v = residual_vibration(&shaper(ShaperKind::Ei, zeta, v_tol), omega_n(), zeta);
                assert!(
                    (v - expected).abs() < 1e-12,
                    "zeta {zeta}: {v} vs {expected}"
                );
                assert!(v <= v_tol * (1.0 + 1e-12));
            }
            let v0 = residual_vibration(&shaper(ShaperKind::Ei, 0.0, v_tol), omega_n(), 0.0);
            assert!((v0 - v_tol).abs() < 1e-12);
        }
    }

    #[test]
    fn damped_ei_hump_never_exceeds_v_tol() {
        // The whole hump between the notches stays at or below V_tol, so the V <= V_tol band
        // is one piece and at least as wide as the undamped one.
        for v_tol in [0.01, V_TOL, 0.2] {
            let delta = ei_delta(v_tol);
            let undamped =
                insensitivity(&shaper(ShaperKind::Ei, 0.0, v_tol), omega_n(), 0.0, v_tol);
            for zeta in [0.01, 0.05, 0.1, 0.3, 0.6, 0.9] {
                let s = shaper(ShaperKind::Ei, zeta, v_tol);
                let hump = (0..=2000)
                    .map(|i| 1.0 - delta + 2.0 * delta * f64::from(i) / 2000.0)
                    .map(|ratio| residual_vibration(&s, ratio * omega_n(), zeta))
                    .fold(0.0, f64::max);
                assert!(hump <= v_tol, "zeta {zeta}: hump {hump}");
                let band = insensitivity(&s, omega_n(), zeta, v_tol);
                assert!(band >= undamped, "zeta {zeta}: {band} < {undamped}");
            }
        }
    }

    #[test]
    fn damped_ei_notches_stay_deep_and_balanced() {
        // Zeros at the damped pole's radius, point-symmetric about it on the mode's log-polar
        // line: the notches at omega_n (1 -/+ Delta) are exact for zeta = 0 and, for zeta > 0,
        // equally deep to within 10 % (zeta = 0.05: 0.43 % and 0.41 %) and far below V_tol.
        let delta = ei_delta(V_TOL);
        let notches = |zeta: f64| {
            let s = shaper(ShaperKind::Ei, zeta, V_TOL);
            [1.0 - delta, 1.0 + delta].map(|ratio| residual_vibration(&s, ratio * omega_n(), zeta))
        };
        assert!(notches(0.0).iter().all(|&v| v < 1e-15));
        for (zeta, floor) in [(0.01, 0.1), (0.05, 0.1), (0.1, 0.2), (0.3, 0.25)] {
            let [lo, hi] = notches(zeta);
            assert!(lo.max(hi) < floor * V_TOL, "zeta {zeta}: {lo} {hi}");
            if zeta <= 0.05 {
                assert!((lo / hi - 1.0).abs() < 0.1, "zeta {zeta}: {lo} {hi}");
            }
        }
    }

    #[test]
    fn ei_tends_to_zvd_as_the_tolerance_vanishes() {
        // V_tol -> 0 merges the two zeros at the pole: the damped ZVD [1, 2K, K^2]/(1 + K)^2.
        for zeta in [0.0, 0.1, 0.3] {
            let ei = shaper(ShaperKind::Ei, zeta, 1e-12);
            assert_close(&ei.amplitudes, &damped_zv_family(2, zeta), 1e-11);
            assert_eq!(ei.times, shaper(ShaperKind::Zvd, zeta, V_TOL).times);
        }
    }

    fn assert_refused(result: Result<ImpulseSequence, DesignError>, name: &str, value: f64) {
        let err = result.expect_err("must be refused");
        assert_eq!(err.name, name);
        assert!(
            err.value.to_bits() == value.to_bits(),
            "{} vs {value}",
            err.value
        );
        assert!(err.to_string().contains(name), "{err}");
        assert!(err.to_string().contains(&*err.allowed), "{err}");
    }

    #[test]
    fn bad_f_n_is_refused_for_every_kind() {
        for kind in ShaperKind::ALL {
            for f_n in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert_refused(design(kind, f_n, 0.0, V_TOL), "f_n", f_n);
            }
            assert_eq!(
                design(kind, -1.0, 0.0, V_TOL).unwrap_err().allowed,
                "(0, inf)"
            );
            // So small that the shaper's duration overflows to infinity.
            assert_refused(design(kind, 1e-310, 0.0, V_TOL), "f_n", 1e-310);
        }
    }

    #[test]
    fn bad_zeta_is_refused_for_every_kind() {
        for kind in ShaperKind::ALL {
            for zeta in [-0.1, -f64::MIN_POSITIVE, 1.0, 1.5, f64::NAN, f64::INFINITY] {
                assert_refused(design(kind, F_N, zeta, V_TOL), "zeta", zeta);
            }
            assert_eq!(design(kind, F_N, 1.0, V_TOL).unwrap_err().allowed, "[0, 1)");
        }
    }

    #[test]
    fn bad_v_tol_is_refused_for_every_kind() {
        for kind in ShaperKind::ALL {
            for v_tol in [0.0, -0.05, 1.0, 1.5, f64::NAN, f64::INFINITY] {
                assert_refused(design(kind, F_N, 0.0, v_tol), "V_tol", v_tol);
            }
            assert_eq!(design(kind, F_N, 0.0, 1.0).unwrap_err().allowed, "(0, 1)");
        }
    }

    #[test]
    fn range_ends_that_are_allowed() {
        for kind in ShaperKind::ALL {
            assert!(design(kind, F_N, 0.0, 1e-300).is_ok());
            assert!(design(kind, F_N, 0.0, 1.0 - f64::EPSILON).is_ok());
            let zeta = if FITTED.contains(&kind) { 0.2 } else { 0.5 };
            assert!(design(kind, 1e-300, zeta, V_TOL).is_ok());
            assert!(design(kind, 1e300, zeta, V_TOL).is_ok());
            if !FITTED.contains(&kind) {
                assert!(design(kind, F_N, 1.0 - f64::EPSILON, 1.0 - f64::EPSILON).is_ok());
            }
        }
    }
}

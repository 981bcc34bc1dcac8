//! Residual vibration of an impulse sequence and the width of its insensitivity band
//! (DESIGN.md section 3, the paper's eq. 4 and Fig. 1).

use crate::math;
use std::f64::consts::PI;

use num_complex::Complex64;

use super::ImpulseSequence;

/// The band is searched for `omega/omega_n` in `[0, MAX_RATIO]` and cut at those bounds.
const MAX_RATIO: f64 = 10.0;
/// Relative slack on `level`, so that a shaper designed to reach `level` exactly at
/// `omega_n` (the undamped EI at `level = V_tol`) is not pushed out of its band by rounding.
const LEVEL_SLACK: f64 = 1e-12;
/// Scan points per period of the fastest oscillation of V in `omega/omega_n`.
const SAMPLES_PER_PERIOD: f64 = 64.0;
/// Coarsest and finest scan steps in `omega/omega_n`.
const MAX_STEP: f64 = 1.0 / 256.0;
const MIN_STEP: f64 = 1e-6;
/// Bisection halvings of a scan step: enough to reach the spacing of f64 near 1.
const BISECTIONS: usize = 64;

/// V(omega, zeta) of DESIGN.md section 3 for any impulse sequence, `omega` in rad/s: the
/// residual vibration of the shaped command relative to the unshaped one at true frequency
/// `omega` and damping `zeta` (1 for the identity, 0 at a perfectly cancelled mode).
///
/// Evaluated as `|sum_i A_i exp((zeta omega + j omega_d)(t_i - t_N))|`, `omega_d = omega
/// sqrt(1 - zeta^2)`: the same quantity with the factor `exp(-zeta omega t_N)` taken inside
/// the sum, so no term can overflow. `zeta` must be in [0, 1) (NaN otherwise).
pub fn residual_vibration(shaper: &ImpulseSequence, omega: f64, zeta: f64) -> f64 {
    let omega_d = omega * ((1.0 - zeta) * (1.0 + zeta)).sqrt();
    let s = Complex64::new(zeta * omega, omega_d);
    let t_n = shaper.duration();
    let sum = shaper
        .iter()
        .map(|(a, t)| a * math::complex_exp(s * (t - t_n)))
        .sum::<Complex64>();
    math::norm(sum)
}

/// Width of the band of `omega/omega_n` where `V <= level`: the connected interval around
/// `omega/omega_n = 1` (so I_5% for `level = 0.05`), `omega_n` in rad/s.
///
/// Returns 0 when `V(omega_n) > level` (no band contains the design frequency) or `level` is
/// NaN, and NaN when `omega_n` is not positive and finite. The edges are those of
/// [`band_edges`].
pub fn insensitivity(shaper: &ImpulseSequence, omega_n: f64, zeta: f64, level: f64) -> f64 {
    if !(omega_n > 0.0 && omega_n.is_finite()) {
        return f64::NAN;
    }
    band_edges(shaper, omega_n, zeta, level).map_or(0.0, |(low, high)| high - low)
}

/// The edges `(low, high)` in `omega/omega_n` of the band where `V <= level` around
/// `omega/omega_n = 1`, or `None` when `V(omega_n) > level`, `level` is NaN or `omega_n` is
/// not positive and finite.
///
/// The band is found by scanning outwards from 1, in steps of at most 1/256 and 1/64 of the
/// fastest oscillation of V (period `2 pi/(omega_n t_N)`), then bisecting each edge to full
/// precision. It is searched within `0 <= omega/omega_n <= 10` and cut at those bounds;
/// `level` is compared with a relative slack of 1e-12 so that a hump designed to touch
/// `level` counts as inside.
pub fn band_edges(
    shaper: &ImpulseSequence,
    omega_n: f64,
    zeta: f64,
    level: f64,
) -> Option<(f64, f64)> {
    if !(omega_n > 0.0 && omega_n.is_finite()) {
        return None;
    }
    let inside = |ratio: f64| {
        residual_vibration(shaper, ratio * omega_n, zeta) <= level * (1.0 + LEVEL_SLACK)
    };
    if !inside(1.0) {
        return None;
    }
    let step = scan_step(omega_n * shaper.duration());
    Some((
        band_edge(&inside, -step, 0.0),
        band_edge(&inside, step, MAX_RATIO),
    ))
}

/// Scan step in `omega/omega_n` for a sequence spanning `omega_n t_N` radians at `omega_n`.
fn scan_step(phase_span: f64) -> f64 {
    let period = 2.0 * PI / phase_span;
    (period / SAMPLES_PER_PERIOD).clamp(MIN_STEP, MAX_STEP)
}

/// Walk from ratio 1 by `step` towards `limit` while inside, and bisect the first crossing;
/// a band that reaches `limit` ends there.
fn band_edge(inside: &impl Fn(f64) -> bool, step: f64, limit: f64) -> f64 {
    let steps = ((limit - 1.0) / step).ceil() as usize;
    let mut last_inside = 1.0;
    for k in 1..=steps {
        let ratio = if k == steps {
            limit
        } else {
            1.0 + k as f64 * step
        };
        if !inside(ratio) {
            return bisect(inside, last_inside, ratio);
        }
        last_inside = ratio;
    }
    limit
}

/// Edge between `in_ratio` (inside) and `out_ratio` (outside), to full precision.
fn bisect(inside: &impl Fn(f64) -> bool, mut in_ratio: f64, mut out_ratio: f64) -> f64 {
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (in_ratio + out_ratio);
        if mid == in_ratio || mid == out_ratio {
            break;
        }
        if inside(mid) {
            in_ratio = mid;
        } else {
            out_ratio = mid;
        }
    }
    0.5 * (in_ratio + out_ratio)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shaping::design::{design, ShaperKind};

    /// The paper's design frequency (l = 2.5 m), Hz.
    const F_N: f64 = 0.3153;
    const V_TOL: f64 = 0.05;
    /// Rope at 1.9 m with the shaper designed for 2.5 m: omega/omega_n = sqrt(2.5/1.9) = 1.147.
    const DETUNED: f64 = 1.147;

    fn omega_n() -> f64 {
        2.0 * PI * F_N
    }

    fn undamped(kind: ShaperKind) -> ImpulseSequence {
        design(kind, F_N, 0.0, V_TOL).expect("valid parameters")
    }

    fn i5(kind: ShaperKind) -> f64 {
        insensitivity(&undamped(kind), omega_n(), 0.0, 0.05)
    }

    fn v_detuned(kind: ShaperKind) -> f64 {
        residual_vibration(&undamped(kind), DETUNED * omega_n(), 0.0)
    }

    #[test]
    fn detuned_ratio_is_the_rope_length_ratio() {
        assert!(((2.5_f64 / 1.9).sqrt() - DETUNED).abs() < 5e-4);
    }

    #[test]
    fn identity_passes_every_frequency() {
        // One impulse at t = 0: V = |A_1| = 1 at every omega (and every zeta, as t_N = 0).
        let identity = ImpulseSequence::identity();
        for i in 0..=1000 {
            let omega = 0.1 * f64::from(i);
            assert_eq!(residual_vibration(&identity, omega, 0.0), 1.0);
            assert!((residual_vibration(&identity, omega, 0.3) - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn matches_the_literal_formula() {
        // DESIGN.md: V = exp(-zeta omega t_N) sqrt(C^2 + S^2), C and S the cos and sin sums.
        let s = ImpulseSequence {
            amplitudes: vec![0.2, 0.5, -0.1, 0.4],
            times: vec![0.0, 0.7, 1.9, 2.6],
        };
        for (omega, zeta) in [(0.3_f64, 0.0_f64), (1.7, 0.05), (4.0, 0.3), (9.0, 0.7)] {
            let omega_d = omega * (1.0 - zeta * zeta).sqrt();
            let (c, sn) = s.iter().fold((0.0, 0.0), |(c, sn), (a, t)| {
                let e = a * math::exp(zeta * omega * t);
                (
                    c + e * math::cos(omega_d * t),
                    sn + e * math::sin(omega_d * t),
                )
            });
            let literal = math::exp(-zeta * omega * s.duration()) * math::hypot(c, sn);
            let v = residual_vibration(&s, omega, zeta);
            assert!((v - literal).abs() < 1e-14, "{v} vs {literal}");
        }
    }

    #[test]
    fn undamped_closed_forms() {
        // zeta = 0: ZV V = |cos(pi x/2)|, ZVD V = cos^2(pi x/2), x = omega/omega_n.
        for i in 0..=300 {
            let x = 0.01 * f64::from(i);
            let cos = math::cos(PI * x / 2.0);
            let zv = residual_vibration(&undamped(ShaperKind::Zv), x * omega_n(), 0.0);
            let zvd = residual_vibration(&undamped(ShaperKind::Zvd), x * omega_n(), 0.0);
            assert!((zv - cos.abs()).abs() < 1e-12);
            assert!((zvd - cos * cos).abs() < 1e-12);
        }
    }

    #[test]
    fn insensitivity_matches_the_closed_form_band() {
        // The undamped ZV^n has V = |cos(pi x/2)|^n, which is <= level on
        // |x - 1| <= (2/pi) asin(level^(1/n)): I = (4/pi) asin(level^(1/n)) for ZV (n = 1), ZVD,
        // ZVDD and ZVDDD (n = 4); bisection makes the edges exact (the 1e-12 level slack moves
        // them by ~1e-13).
        let family = [
            ShaperKind::Zv,
            ShaperKind::Zvd,
            ShaperKind::Zvdd,
            ShaperKind::Zvddd,
        ];
        for level in [1e-3, 0.05, 0.2] {
            for (n, kind) in (1..=4).zip(family) {
                let width = insensitivity(&undamped(kind), omega_n(), 0.0, level);
                let closed = 4.0 / PI * math::asin(math::pow(level, 1.0 / f64::from(n)));
                assert!((width - closed).abs() < 1e-10, "{}: {width}", kind.name());
            }
        }
    }

    #[test]
    fn insensitivity_of_the_other_designs_at_five_percent() {
        // I_5% at zeta = 0 (V_tol = 5 %), to 0.01: ZVDD 0.48 and ZVDDD 0.63 (the closed form
        // (4/pi) asin(0.05^(1/n)) above: 0.4804, 0.6271); MZV 0.10 (its single notch is
        // narrower than ZVD's: 0.1035); TwoHumpEI 0.72 (0.7245) and ThreeHumpEI 0.96 (0.9639),
        // whose humps touch 5 % so the band spans all of them (the values of an independent
        // numpy evaluation of V on a 1e-5 grid).
        let cases = [
            (ShaperKind::Zvdd, 0.48),
            (ShaperKind::Zvddd, 0.63),
            (ShaperKind::Mzv, 0.10),
            (ShaperKind::TwoHumpEi, 0.72),
            (ShaperKind::ThreeHumpEi, 0.96),
        ];
        for (kind, expected) in cases {
            assert!(
                (i5(kind) - expected).abs() <= 0.01,
                "{}: {}",
                kind.name(),
                i5(kind)
            );
        }
    }

    #[test]
    fn paper_insensitivity_at_five_percent() {
        // DESIGN.md reference values I_5%: ZV 0.064, ZVD 0.287 (printed to 3 decimals, so
        // +/- 0.0005; closed forms 0.06369 and 0.28713), EI 0.40 (printed to 2 decimals,
        // +/- 0.005; this design gives 0.39945).
        assert!(
            (i5(ShaperKind::Zv) - 0.064).abs() <= 5e-4,
            "{}",
            i5(ShaperKind::Zv)
        );
        assert!(
            (i5(ShaperKind::Zvd) - 0.287).abs() <= 5e-4,
            "{}",
            i5(ShaperKind::Zvd)
        );
        assert!(
            (i5(ShaperKind::Ei) - 0.40).abs() <= 5e-3,
            "{}",
            i5(ShaperKind::Ei)
        );
    }

    #[test]
    fn paper_residual_vibration_with_the_rope_at_1_9_m() {
        // DESIGN.md reference values at omega/omega_n = 1.147, printed to 0.1 % (+/- 0.05 %):
        // ZV 22.9 % (|cos(1.147 pi/2)| = 0.2289), ZVD 5.2 % (0.0524), EI 0.5 % (0.0050).
        let cases = [
            (ShaperKind::Zv, 0.229),
            (ShaperKind::Zvd, 0.052),
            (ShaperKind::Ei, 0.005),
        ];
        for (kind, expected) in cases {
            let v = v_detuned(kind);
            assert!((v - expected).abs() <= 5e-4, "{}: {v}", kind.name());
        }
    }

    #[test]
    fn no_band_when_the_design_frequency_is_above_the_level() {
        // The identity has V = 1 > 0.5; the undamped EI has V(omega_n) = 5 % > 4 %.
        let identity = ImpulseSequence::identity();
        assert_eq!(insensitivity(&identity, omega_n(), 0.0, 0.5), 0.0);
        assert_eq!(
            insensitivity(&undamped(ShaperKind::Ei), omega_n(), 0.0, 0.04),
            0.0
        );
        assert_eq!(insensitivity(&identity, omega_n(), 0.0, f64::NAN), 0.0);
    }

    #[test]
    fn band_is_cut_at_the_search_bounds() {
        // The identity has V = 1 everywhere: at level 1 the band is all of [0, 10].
        let identity = ImpulseSequence::identity();
        assert_eq!(insensitivity(&identity, omega_n(), 0.0, 1.0), MAX_RATIO);
    }

    #[test]
    fn invalid_omega_n_gives_nan() {
        let zv = undamped(ShaperKind::Zv);
        for omega_n in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(insensitivity(&zv, omega_n, 0.0, V_TOL).is_nan());
        }
    }

    #[test]
    fn wider_shapers_are_more_insensitive() {
        // Each extra derivative constraint widens the 5 % band (DESIGN.md, paper Fig. 1).
        let family = [
            ShaperKind::Zv,
            ShaperKind::Zvd,
            ShaperKind::Zvdd,
            ShaperKind::Zvddd,
        ];
        let widths: Vec<f64> = family.iter().map(|&k| i5(k)).collect();
        assert!(widths.windows(2).all(|w| w[0] < w[1]), "{widths:?}");
    }
}

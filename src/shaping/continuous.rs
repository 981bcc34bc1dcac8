//! Continuous-time shaper designs (Singer, Seering, Singhose): the modified ZV (MZV) and the
//! one-, two- and three-hump extra-insensitive shapers, as closed forms at `zeta = 0` and,
//! for `zeta > 0`, Singhose's published curve fits refined by Newton's method on each
//! design's defining equations (`refine`), so that they are exact.
//!
//! Every design here returns its impulses with the times in damped periods
//! `T_d = 1/(f_n sqrt(1 - zeta^2))`; `design::design` scales them to seconds. `zeta` and
//! `v_tol` have already passed the general checks (`zeta` in [0, 1), `v_tol` in (0, 1)); the
//! limits of each fit are checked here.
//!
//! Sources: Singhose, Seering & Singer (the EI fit); Singhose, Porter, Tuttle & Singer,
//! "Vibration reduction using multi-hump input shapers", ASME J. Dyn. Sys. Meas. Control 1997
//! (the multi-hump fits); the modified ZV as widely used in motion-control firmware (MZV).

use crate::math;
use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

use super::design::{damped_fraction, DesignError};
use super::refine::{refine_fit, Feature, Place};
use super::ImpulseSequence;
use crate::validation::check;

/// The tolerance the published multi-hump fits were made for.
const FIT_V_TOL: f64 = 0.05;
/// How close `V_tol` must be to `FIT_V_TOL` to count as it (it is typed in, so exact in practice).
const FIT_V_TOL_SLACK: f64 = 1e-12;

const SINGHOSE_EI_ZETA: &str = "[0, 0.3] for SinghoseEI (the range of Singhose's fit)";
const SINGHOSE_EI_V_TOL: &str = "[0.001, 0.2] for SinghoseEI with zeta > 0 (where the exact \
     damped design exists up to zeta = 0.3); any value in (0, 1) at zeta = 0";
const TWO_HUMP_ZETA: &str = "[0, 0.3] for TwoHumpEI (the range of the published fit)";
const TWO_HUMP_V_TOL: &str = "0.05 only for TwoHumpEI with zeta > 0 (the published fit is for \
     V_tol = 5 %); any value in (0, 1) at zeta = 0";
const THREE_HUMP_ZETA: &str = "[0, 0.2] for ThreeHumpEI (the range of the published fit)";
const THREE_HUMP_V_TOL: &str = "0.05 only for ThreeHumpEI with zeta > 0 (the published fit is \
     for V_tol = 5 %); any value in (0, 1) at zeta = 0";

/// Largest damping ratio of the SinghoseEI and TwoHumpEI fits.
const ZETA_MAX_EI: f64 = 0.3;
/// Largest damping ratio of the ThreeHumpEI fit.
const ZETA_MAX_THREE_HUMP: f64 = 0.2;
/// `V_tol` range of the damped SinghoseEI (`zeta > 0`).
const SINGHOSE_EI_V_TOL_MIN: f64 = 0.001;
const SINGHOSE_EI_V_TOL_MAX: f64 = 0.2;

/// MZV: impulses at 0, 3/8 and 3/4 `T_d`, amplitudes proportional to `[a, c K, a K^2]` with
/// `a = 1 - 1/sqrt(2)`, `c = sqrt(2) - 1`, `K = exp(-0.75 zeta pi/sqrt(1 - zeta^2))`.
///
/// Exact for every `zeta` in [0, 1): at the design mode the three terms are `a`,
/// `c e^{j 3 pi/4}` and `a e^{j 3 pi/2}`, whose sum is zero because `c/sqrt(2) = a`.
pub(super) fn mzv(zeta: f64) -> ImpulseSequence {
    let k = math::exp(-0.75 * zeta * PI / damped_fraction(zeta));
    let (a, c) = (1.0 - FRAC_1_SQRT_2, SQRT_2 - 1.0);
    normalized(&[a, c * k, a * k * k], &[0.0, 0.375, 0.75])
}

/// One-hump EI after Singhose: `V(omega_n) = V_tol` and two notches beside it.
///
/// `zeta = 0`: `[(1 + V)/4, (1 - V)/2, (1 + V)/4]` at 0, 1/2, 1 `T_d` (the z-domain EI at
/// `zeta = 0`). `zeta` in (0, 0.3]: the exact design (`V(omega_n) = V_tol`, a maximum there,
/// and two zeros), from Singhose's fit (which alone misses `V_tol` by up to 8.7 %) by
/// Newton's method. It exists with positive impulses for `V_tol` up to about 0.21 at
/// `zeta = 0.3` (at 0.3 the solution ends at `zeta` = 0.236), so `V_tol` is allowed in
/// [0.001, 0.2] for `zeta > 0`.
pub(super) fn singhose_ei(zeta: f64, v_tol: f64) -> Result<ImpulseSequence, DesignError> {
    check("zeta", zeta, SINGHOSE_EI_ZETA, |z| z <= ZETA_MAX_EI)?;
    let v = v_tol;
    if zeta == 0.0 {
        let side = (1.0 + v) / 4.0;
        return Ok(normalized(&[side, (1.0 - v) / 2.0, side], &[0.0, 0.5, 1.0]));
    }
    check("V_tol", v, SINGHOSE_EI_V_TOL, |v| {
        (SINGHOSE_EI_V_TOL_MIN..=SINGHOSE_EI_V_TOL_MAX).contains(&v)
    })?;
    let fit = |z| singhose_ei_fit(z, v);
    Ok(refine_fit(fit, zeta, v, Feature::Hump(Place::Design), 1).unwrap_or_else(|| fit(zeta)))
}

/// Singhose's damped EI fit, unchecked (`zeta` > 0), times in damped periods.
pub(super) fn singhose_ei_fit(zeta: f64, v_tol: f64) -> ImpulseSequence {
    let (z, v) = (zeta, v_tol);
    let a1 = 0.24968
        + 0.24961 * v
        + 0.80008 * z
        + 1.23328 * v * z
        + 0.49599 * z * z
        + 3.17316 * v * z * z;
    let a3 = 0.25149 + 0.21474 * v - 0.83249 * z + 1.41498 * v * z + 0.85181 * z * z
        - 4.90094 * v * z * z;
    let t2 = 0.49990
        + poly(z, &[0.0, 0.46159, 4.26169, 1.75601]) * v
        + poly(z, &[0.0, 8.57843, -108.644, 336.989]) * v * v;
    normalized(&[a1, 1.0 - a1 - a3, a3], &[0.0, t2, 1.0])
}

/// Two-hump EI: `V(omega_n) = 0` between two humps of height `V_tol`.
///
/// `zeta = 0` (any `V_tol`): `X = (V^2 (sqrt(1 - V^2) + 1))^(1/3)`,
/// `A1 = A4 = (3 X^2 + 2 X + 3 V^2)/(16 X)`, `A2 = A3 = 1/2 - A1` at 0, 1/2, 1, 3/2 `T_d`.
/// `zeta` in (0, 0.3], `V_tol = 5 %` only: the exact design (a zero at `omega_n`, humps of
/// `V_tol` beside it and a zero beyond each), from the published fit (which alone leaves
/// `V(omega_n)` up to 0.0124) by Newton's method.
pub(super) fn two_hump_ei(zeta: f64, v_tol: f64) -> Result<ImpulseSequence, DesignError> {
    check("zeta", zeta, TWO_HUMP_ZETA, |z| z <= ZETA_MAX_EI)?;
    let v = v_tol;
    if zeta == 0.0 {
        let x = math::cbrt(v * v * ((1.0 - v * v).sqrt() + 1.0));
        let a1 = (3.0 * x * x + 2.0 * x + 3.0 * v * v) / (16.0 * x);
        let a2 = 0.5 - a1;
        return Ok(normalized(&[a1, a2, a2, a1], &[0.0, 0.5, 1.0, 1.5]));
    }
    check_fit_v_tol(v, TWO_HUMP_V_TOL)?;
    Ok(
        refine_fit(two_hump_ei_fit, zeta, v, Feature::Zero(Place::Design), 2)
            .unwrap_or_else(|| two_hump_ei_fit(zeta)),
    )
}

/// The published damped two-hump EI fit (`V_tol = 5 %`), unchecked, times in damped periods.
fn two_hump_ei_fit(z: f64) -> ImpulseSequence {
    let a1 = poly(z, &[0.16054, 0.76699, 2.26560, -1.22750]);
    let a2 = poly(z, &[0.33911, 0.45081, -2.58080, 1.73650]);
    let a3 = poly(z, &[0.34089, -0.61533, -0.68765, 0.42261]);
    let times = [
        0.0,
        poly(z, &[0.49890, 0.16270, -0.54262, 6.16180]),
        poly(z, &[0.99748, 0.18382, -1.58270, 8.17120]),
        poly(z, &[1.49920, -0.09297, -0.28338, 1.85710]),
    ];
    normalized(&[a1, a2, a3, 1.0 - a1 - a2 - a3], &times)
}

/// Three-hump EI: `V(omega_n) = V_tol` and two more humps of height `V_tol` beside it.
///
/// `zeta = 0` (any `V_tol`): `A1 = A5 = (1 + 3 V + 2 sqrt(2 V (V + 1)))/16`,
/// `A2 = A4 = (1 - V)/4`, `A3 = 1 - 2 (A1 + A2)` at 0, 1/2, 1, 3/2, 2 `T_d`.
/// `zeta` in (0, 0.2], `V_tol = 5 %` only: the exact design (`V_tol` at `omega_n` and at a
/// hump on each side, a zero between and beyond), from the published fit (which alone gives
/// `V(omega_n)` of 0.042 to 0.0505) by Newton's method.
pub(super) fn three_hump_ei(zeta: f64, v_tol: f64) -> Result<ImpulseSequence, DesignError> {
    check("zeta", zeta, THREE_HUMP_ZETA, |z| z <= ZETA_MAX_THREE_HUMP)?;
    let v = v_tol;
    if zeta == 0.0 {
        let a1 = (1.0 + 3.0 * v + 2.0 * (2.0 * v * (v + 1.0)).sqrt()) / 16.0;
        let a2 = (1.0 - v) / 4.0;
        let a3 = 1.0 - 2.0 * (a1 + a2);
        return Ok(normalized(
            &[a1, a2, a3, a2, a1],
            &[0.0, 0.5, 1.0, 1.5, 2.0],
        ));
    }
    check_fit_v_tol(v, THREE_HUMP_V_TOL)?;
    Ok(
        refine_fit(three_hump_ei_fit, zeta, v, Feature::Hump(Place::Design), 3)
            .unwrap_or_else(|| three_hump_ei_fit(zeta)),
    )
}

/// The published damped three-hump EI fit (`V_tol = 5 %`), unchecked, times in damped
/// periods.
fn three_hump_ei_fit(z: f64) -> ImpulseSequence {
    let a = [
        poly(z, &[0.11275, 0.76632, 3.29160, -1.44380]),
        poly(z, &[0.23698, 0.61164, -2.57850, 4.85220]),
        poly(z, &[0.30008, -0.19062, -2.14560, 0.13744]),
        poly(z, &[0.23775, -0.73297, 0.46885, -2.08650]),
    ];
    let times = [
        0.0,
        poly(z, &[0.49974, 0.23834, 0.44559, 12.4720]),
        poly(z, &[0.99849, 0.29808, -2.36460, 23.3990]),
        poly(z, &[1.49870, 0.10306, -2.01390, 17.0320]),
        poly(z, &[1.99960, -0.28231, 0.61536, 5.40450]),
    ];
    let a5 = 1.0 - a.iter().sum::<f64>();
    normalized(&[a[0], a[1], a[2], a[3], a5], &times)
}

/// The multi-hump fits exist for `V_tol = 5 %` only.
fn check_fit_v_tol(v_tol: f64, allowed: &'static str) -> Result<f64, DesignError> {
    check("V_tol", v_tol, allowed, |v| {
        (v - FIT_V_TOL).abs() <= FIT_V_TOL_SLACK
    })
}

/// `sum_k c_k x^k` (Horner).
fn poly(x: f64, coefficients: &[f64]) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// The sequence with `weights` scaled to sum to one, at `times` (damped periods).
fn normalized(weights: &[f64], times: &[f64]) -> ImpulseSequence {
    let total: f64 = weights.iter().sum();
    ImpulseSequence {
        amplitudes: weights.iter().map(|w| w / total).collect(),
        times: times.to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shaping::design::tests::assert_proper;
    use crate::shaping::{design, residual_vibration, ShaperKind};

    /// The paper's design frequency, Hz.
    const F_N: f64 = 0.3153;

    fn omega_n() -> f64 {
        2.0 * PI * F_N
    }

    fn shaper(kind: ShaperKind, zeta: f64, v_tol: f64) -> ImpulseSequence {
        design(kind, F_N, zeta, v_tol).expect("valid parameters")
    }

    /// V at `ratio` omega_n for the design damping.
    fn v_at(s: &ImpulseSequence, ratio: f64, zeta: f64) -> f64 {
        residual_vibration(s, ratio * omega_n(), zeta)
    }

    /// The local maxima of V over `omega/omega_n` in [0.2, 1.8] (step 1e-4), in order.
    fn humps(s: &ImpulseSequence, zeta: f64) -> Vec<f64> {
        let v: Vec<f64> = (2000..=18000)
            .map(|i| v_at(s, f64::from(i) * 1e-4, zeta))
            .collect();
        v.windows(3)
            .filter(|w| w[1] > w[0] && w[1] >= w[2])
            .map(|w| w[1])
            .collect()
    }

    /// `n` points spread over (0, max], the end included.
    fn damping_grid(max: f64, n: u32) -> impl Iterator<Item = f64> {
        (1..=n).map(move |i| max * f64::from(i) / f64::from(n))
    }

    fn assert_symmetric(amplitudes: &[f64]) {
        let reversed: Vec<f64> = amplitudes.iter().rev().copied().collect();
        for (a, b) in amplitudes.iter().zip(&reversed) {
            assert!((a - b).abs() < 1e-15, "{amplitudes:?}");
        }
    }

    #[test]
    fn undamped_mzv_amplitudes_are_a_c_a() {
        // zeta = 0: K = 1 and 2a + c = 2 - sqrt(2) + sqrt(2) - 1 = 1, so the amplitudes are
        // [a, c, a] = [0.29289, 0.41421, 0.29289] as they stand, at 0, 3/8, 3/4 of a period.
        let s = shaper(ShaperKind::Mzv, 0.0, 0.05);
        let (a, c) = (1.0 - FRAC_1_SQRT_2, SQRT_2 - 1.0);
        for (got, want) in s.amplitudes.iter().zip([a, c, a]) {
            assert!((got - want).abs() < 1e-15, "{s:?}");
        }
        for (got, want) in s.times.iter().zip([0.0, 0.375, 0.75]) {
            assert!((got - want / F_N).abs() < 1e-12, "{s:?}");
        }
    }

    #[test]
    fn mzv_cancels_the_mode_at_every_damping() {
        // The three terms at the design mode are a, c e^{j 3pi/4}, a e^{j 3pi/2}: their sum is
        // zero for every zeta, so V(omega_n) is zero to rounding up to zeta = 0.9 and beyond.
        for i in 0..=99 {
            let zeta = 0.01 * f64::from(i);
            let v = v_at(&shaper(ShaperKind::Mzv, zeta, 0.05), 1.0, zeta);
            assert!(v < 1e-14, "zeta {zeta}: V = {v:e}");
        }
    }

    #[test]
    fn undamped_singhose_ei_is_the_z_domain_ei() {
        // [(1 + V)/4, (1 - V)/2, (1 + V)/4] at 0, 1/2, 1 period: the z-domain EI at zeta = 0,
        // whose single hump is V(omega_n) = V_tol.
        for v_tol in [0.01, 0.05, 0.2, 0.6] {
            let s = shaper(ShaperKind::SinghoseEi, 0.0, v_tol);
            let ei = shaper(ShaperKind::Ei, 0.0, v_tol);
            for (a, b) in s.amplitudes.iter().zip(&ei.amplitudes) {
                assert!((a - b).abs() < 1e-15, "{s:?} vs {ei:?}");
            }
            for (a, b) in s.times.iter().zip(&ei.times) {
                assert!((a - b).abs() < 1e-12, "{s:?} vs {ei:?}");
            }
            assert!((s.amplitudes[0] - (1.0 + v_tol) / 4.0).abs() < 1e-15);
            assert!((v_at(&s, 1.0, 0.0) - v_tol).abs() < 1e-12);
            let h = humps(&s, 0.0);
            assert!(h.iter().any(|v| (v - v_tol).abs() < 1e-9), "{h:?}");
        }
    }

    #[test]
    fn undamped_two_hump_ei_has_a_zero_between_two_humps_at_v_tol() {
        // The closed form puts V(omega_n) = 0 and makes both humps (and only they, in
        // [0.2, 1.8] omega_n) exactly V_tol high; the amplitudes are symmetric, A2 = 1/2 - A1.
        for v_tol in [0.01, 0.05, 0.2] {
            let s = shaper(ShaperKind::TwoHumpEi, 0.0, v_tol);
            assert_symmetric(&s.amplitudes);
            assert!((s.amplitudes[0] + s.amplitudes[1] - 0.5).abs() < 1e-15);
            assert!(v_at(&s, 1.0, 0.0) < 1e-12, "{}", v_at(&s, 1.0, 0.0));
            let h = humps(&s, 0.0);
            assert_eq!(h.len(), 2, "{h:?}");
            assert!(h.iter().all(|v| (v / v_tol - 1.0).abs() < 1e-6), "{h:?}");
        }
    }

    #[test]
    fn undamped_three_hump_ei_has_three_humps_at_v_tol() {
        // V(omega_n) = V_tol is the middle hump, and the two beside it are V_tol high too;
        // symmetric amplitudes with A2 = A4 = (1 - V)/4.
        for v_tol in [0.01, 0.05, 0.2] {
            let s = shaper(ShaperKind::ThreeHumpEi, 0.0, v_tol);
            assert_symmetric(&s.amplitudes);
            assert!((s.amplitudes[1] - (1.0 - v_tol) / 4.0).abs() < 1e-15);
            assert!((v_at(&s, 1.0, 0.0) - v_tol).abs() < 1e-12);
            let h = humps(&s, 0.0);
            assert_eq!(h.len(), 3, "{h:?}");
            assert!(h.iter().all(|v| (v / v_tol - 1.0).abs() < 1e-6), "{h:?}");
        }
    }

    #[test]
    fn every_design_is_proper_over_its_allowed_range() {
        // Positive amplitudes summing to one, ascending times from 0, duration under the
        // overflow guard: at zeta = 0 for V_tol across (0, 1), and over each fit's range.
        for kind in [
            ShaperKind::Mzv,
            ShaperKind::SinghoseEi,
            ShaperKind::TwoHumpEi,
            ShaperKind::ThreeHumpEi,
        ] {
            for v_tol in [1e-9, 0.01, 0.05, 0.3, 0.9, 0.999] {
                assert_proper(&shaper(kind, 0.0, v_tol), F_N, 0.0);
            }
        }
        for zeta in damping_grid(0.9, 90) {
            assert_proper(&shaper(ShaperKind::Mzv, zeta, 0.05), F_N, zeta);
        }
        for zeta in damping_grid(0.3, 120) {
            assert_proper(&shaper(ShaperKind::TwoHumpEi, zeta, 0.05), F_N, zeta);
            for v_tol in [0.001, 0.01, 0.025, 0.05, 0.1, 0.15, 0.2] {
                assert_proper(&shaper(ShaperKind::SinghoseEi, zeta, v_tol), F_N, zeta);
            }
        }
        for zeta in damping_grid(0.2, 120) {
            assert_proper(&shaper(ShaperKind::ThreeHumpEi, zeta, 0.05), F_N, zeta);
        }
    }

    /// The refusal names `name`, the value, the allowed range (which names the design).
    fn assert_refused(kind: ShaperKind, zeta: f64, v_tol: f64, name: &str, value: f64) {
        let err = design(kind, F_N, zeta, v_tol).expect_err("must be refused");
        let text = err.to_string();
        assert_eq!(err.name, name, "{text}");
        assert_eq!(err.value.to_bits(), value.to_bits(), "{text}");
        assert!(text.contains(&format!("{name} = {value}")), "{text}");
        assert!(err.allowed.contains(kind.name()), "{text}");
    }

    #[test]
    fn damping_beyond_a_fit_is_refused() {
        for (kind, max) in [
            (ShaperKind::SinghoseEi, 0.3),
            (ShaperKind::TwoHumpEi, 0.3),
            (ShaperKind::ThreeHumpEi, 0.2),
        ] {
            assert!(design(kind, F_N, max, 0.05).is_ok());
            for zeta in [max + 1e-9, 0.5, 0.99] {
                assert_refused(kind, zeta, 0.05, "zeta", zeta);
            }
            let allowed = design(kind, F_N, 0.5, 0.05).unwrap_err().allowed;
            assert!(
                allowed.starts_with(&format!("[0, {max}] for ")),
                "{allowed}"
            );
        }
    }

    #[test]
    fn multi_hump_fits_refuse_other_tolerances_with_damping() {
        for kind in [ShaperKind::TwoHumpEi, ShaperKind::ThreeHumpEi] {
            for v_tol in [0.01, 0.049, 0.051, 0.2] {
                assert_refused(kind, 0.1, v_tol, "V_tol", v_tol);
                assert!(
                    design(kind, F_N, 0.0, v_tol).is_ok(),
                    "closed form at zeta = 0"
                );
            }
            let allowed = design(kind, F_N, 0.1, 0.2).unwrap_err().allowed;
            assert!(
                allowed.starts_with("0.05 only") && allowed.contains("5 %"),
                "{allowed}"
            );
        }
    }

    #[test]
    fn singhose_ei_refuses_tolerances_its_fit_misses() {
        for v_tol in [0.0009, 0.201, 0.5] {
            assert_refused(ShaperKind::SinghoseEi, 0.1, v_tol, "V_tol", v_tol);
            assert!(design(ShaperKind::SinghoseEi, F_N, 0.0, v_tol).is_ok());
        }
        for v_tol in [0.001, 0.2] {
            assert!(design(ShaperKind::SinghoseEi, F_N, 0.1, v_tol).is_ok());
        }
        let allowed = design(ShaperKind::SinghoseEi, F_N, 0.1, 0.5)
            .unwrap_err()
            .allowed;
        assert!(
            allowed.starts_with("[0.001, 0.2] for SinghoseEI"),
            "{allowed}"
        );
    }

    #[test]
    fn above_the_allowed_tolerance_the_exact_damped_ei_ends() {
        // Why V_tol is limited to 0.2 for zeta > 0: at V_tol = 0.3 the exact design stops
        // existing near zeta = 0.236 (Newton's method and the continuation find none at 0.3),
        // at 0.2 it is there up to zeta = 0.3.
        let fit = |v: f64| move |z| singhose_ei_fit(z, v);
        let refined = |z, v| refine_fit(fit(v), z, v, Feature::Hump(Place::Design), 1);
        assert!(refined(0.3, 0.3).is_none());
        assert!(refined(0.23, 0.3).is_some());
        assert!(refined(0.3, 0.2).is_some());
    }

    /// The extrema of V over `omega/omega_n` in [0.3, 2.2]: (ratio, V, is a maximum).
    fn extrema(s: &ImpulseSequence, zeta: f64) -> Vec<(f64, f64, bool)> {
        let step = 1e-4;
        let v = |r: f64| v_at(s, r, zeta);
        (1..19_000)
            .map(|i| 0.3 + i as f64 * step)
            .filter_map(|r| {
                let (a, b, c) = (v(r - step), v(r), v(r + step));
                let max = b > a && b > c;
                (max || (b < a && b < c)).then_some((r, b, max))
            })
            .collect()
    }

    /// The smallest value of `f` within 1e-4 of `r`, by golden-section search.
    fn local_min(f: impl Fn(f64) -> f64, r: f64) -> f64 {
        let (mut a, mut b) = (r - 1e-4, r + 1e-4);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..80 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if f(c) < f(d) {
                b = d;
            } else {
                a = c;
            }
        }
        f(0.5 * (a + b))
    }

    #[test]
    fn damped_fits_are_refined_to_their_defining_equations() {
        // Over each fit's damping range the refined designs put V(omega_n) at V_tol (EI,
        // three-hump) or 0 (two-hump) to 1e-10, and every side hump at V_tol and every
        // notch at 0 to 1e-9 (each found by a scan and a golden-section search here).
        let cases: [(ShaperKind, f64, &[f64]); 3] = [
            (ShaperKind::SinghoseEi, ZETA_MAX_EI, &[0.001, 0.05, 0.2]),
            (ShaperKind::TwoHumpEi, ZETA_MAX_EI, &[FIT_V_TOL]),
            (ShaperKind::ThreeHumpEi, ZETA_MAX_THREE_HUMP, &[FIT_V_TOL]),
        ];
        for (kind, zeta_max, v_tols) in cases {
            for &v_tol in v_tols {
                for i in 1..=10 {
                    let zeta = zeta_max * f64::from(i) / 10.0;
                    let s = shaper(kind, zeta, v_tol);
                    let at_design = v_at(&s, 1.0, zeta);
                    let expected = if kind == ShaperKind::TwoHumpEi {
                        0.0
                    } else {
                        v_tol
                    };
                    assert!(
                        (at_design - expected).abs() < 1e-10,
                        "{kind:?} {zeta} {v_tol}: {at_design}"
                    );
                    for (r, _, max) in extrema(&s, zeta) {
                        if (r - 1.0).abs() > 0.01 && (0.45..=1.55).contains(&r) {
                            let (v, target) = if max {
                                (-local_min(|r| -v_at(&s, r, zeta), r), v_tol)
                            } else {
                                (local_min(|r| v_at(&s, r, zeta), r), 0.0)
                            };
                            assert!((v - target).abs() < 1e-9, "{kind:?} {zeta}: V({r}) = {v}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn refined_designs_meet_the_closed_forms_as_zeta_vanishes() {
        // No jump between zeta = 0 (closed form) and zeta > 0 (refined fit).
        for kind in [
            ShaperKind::SinghoseEi,
            ShaperKind::TwoHumpEi,
            ShaperKind::ThreeHumpEi,
        ] {
            let (undamped, damped) = (shaper(kind, 0.0, FIT_V_TOL), shaper(kind, 1e-9, FIT_V_TOL));
            for (a, b) in undamped.amplitudes.iter().zip(&damped.amplitudes) {
                assert!((a - b).abs() < 1e-7, "{kind:?} {undamped:?} {damped:?}");
            }
            for (a, b) in undamped.times.iter().zip(&damped.times) {
                assert!(
                    (a - b).abs() < 1e-7 * F_N.recip(),
                    "{kind:?} {undamped:?} {damped:?}"
                );
            }
        }
    }
}

//! Continuous-time shaper designs (Singer, Seering, Singhose): the modified ZV (MZV) and the
//! one-, two- and three-hump extra-insensitive shapers, as closed forms at `zeta = 0` and
//! Singhose's published curve fits for `zeta > 0`.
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
use super::ImpulseSequence;
use crate::validation::check;

/// The tolerance the published multi-hump fits were made for.
const FIT_V_TOL: f64 = 0.05;
/// How close `V_tol` must be to `FIT_V_TOL` to count as it (it is typed in, so exact in practice).
const FIT_V_TOL_SLACK: f64 = 1e-12;

const SINGHOSE_EI_ZETA: &str = "[0, 0.3] for SinghoseEI (the range of Singhose's fit)";
const SINGHOSE_EI_V_TOL: &str = "[0.025, 0.3] for SinghoseEI with zeta > 0 (where Singhose's fit \
     keeps V(omega_n) within 9 % of V_tol); any value in (0, 1) at zeta = 0";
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
/// `V_tol` range of the SinghoseEI fit for `zeta > 0`.
const SINGHOSE_EI_V_TOL_MIN: f64 = 0.025;
const SINGHOSE_EI_V_TOL_MAX: f64 = 0.3;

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
/// `zeta = 0`). `zeta` in (0, 0.3]: Singhose's fit, which holds `V(omega_n)` within 8.7 % of
/// `V_tol` over the allowed `V_tol` in [0.025, 0.3] (measured; 4.0 % at `V_tol = 5 %`, worst
/// at `zeta = 0.3`); below 0.025 it drifts off (13 % at 0.02, 50 % at 0.01), above 0.3 too
/// (14 % at 0.32, a negative impulse at 0.4), so those are refused for `zeta > 0`.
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
    Ok(singhose_ei_fit(zeta, v))
}

/// Singhose's damped EI fit, unchecked (`zeta` > 0), times in damped periods.
fn singhose_ei_fit(zeta: f64, v_tol: f64) -> ImpulseSequence {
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
/// `zeta` in (0, 0.3]: the published fit for `V_tol = 5 %` only, which leaves
/// `V(omega_n)` between 0.0002 and 0.0124 (measured; 0.0036 as `zeta -> 0`, 0.0124 at 0.3).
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
    let z = zeta;
    let a1 = poly(z, &[0.16054, 0.76699, 2.26560, -1.22750]);
    let a2 = poly(z, &[0.33911, 0.45081, -2.58080, 1.73650]);
    let a3 = poly(z, &[0.34089, -0.61533, -0.68765, 0.42261]);
    let times = [
        0.0,
        poly(z, &[0.49890, 0.16270, -0.54262, 6.16180]),
        poly(z, &[0.99748, 0.18382, -1.58270, 8.17120]),
        poly(z, &[1.49920, -0.09297, -0.28338, 1.85710]),
    ];
    Ok(normalized(&[a1, a2, a3, 1.0 - a1 - a2 - a3], &times))
}

/// Three-hump EI: `V(omega_n) = V_tol` and two more humps of height `V_tol` beside it.
///
/// `zeta = 0` (any `V_tol`): `A1 = A5 = (1 + 3 V + 2 sqrt(2 V (V + 1)))/16`,
/// `A2 = A4 = (1 - V)/4`, `A3 = 1 - 2 (A1 + A2)` at 0, 1/2, 1, 3/2, 2 `T_d`.
/// `zeta` in (0, 0.2]: the published fit for `V_tol = 5 %` only, which leaves
/// `V(omega_n)` between 0.0420 and 0.0505 (measured; 0.0505 as `zeta -> 0`, 0.0420 at 0.2).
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
    let z = zeta;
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
    Ok(normalized(&[a[0], a[1], a[2], a[3], a5], &times))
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
    fn singhose_ei_fit_holds_v_tol_within_nine_percent() {
        // Measured: |V(omega_n)/V_tol - 1| <= 8.7 % over zeta in (0, 0.3] and the allowed
        // V_tol in [0.025, 0.3] (worst at V_tol = 0.3, zeta = 0.3), 4.0 % at V_tol = 5 %.
        let mut worst: f64 = 0.0;
        for i in 5..=60 {
            let v_tol = f64::from(i) / 200.0;
            for zeta in damping_grid(0.3, 60) {
                let v = v_at(&shaper(ShaperKind::SinghoseEi, zeta, v_tol), 1.0, zeta);
                worst = worst.max((v / v_tol - 1.0).abs());
            }
        }
        assert!(worst < 0.087 + 1e-3 && worst > 0.08, "worst {worst}");
        for zeta in damping_grid(0.3, 60) {
            let v = v_at(&shaper(ShaperKind::SinghoseEi, zeta, 0.05), 1.0, zeta);
            assert!((v / 0.05 - 1.0).abs() < 0.041, "zeta {zeta}: {v}");
        }
    }

    #[test]
    fn singhose_ei_fit_drifts_outside_the_allowed_tolerances() {
        // Why V_tol is limited to [0.025, 0.3] for zeta > 0: evaluated past the check, the fit
        // misses V_tol by 13 % at V_tol = 0.02 and by 14 % at 0.32 (both at zeta = 0.3), and at
        // 0.4 its middle impulse is negative. (Times in periods: T_d = 1 s.)
        let zeta = 0.3;
        let omega_n = 2.0 * PI / damped_fraction(zeta);
        let miss = |v_tol: f64| {
            let v = residual_vibration(&singhose_ei_fit(zeta, v_tol), omega_n, zeta);
            (v / v_tol - 1.0).abs()
        };
        assert!(
            miss(0.02) > 0.12 && miss(0.32) > 0.12,
            "{} {}",
            miss(0.02),
            miss(0.32)
        );
        assert!(singhose_ei_fit(zeta, 0.4)
            .amplitudes
            .iter()
            .any(|&a| a < 0.0));
    }

    #[test]
    fn two_hump_ei_fit_nearly_cancels_the_mode() {
        // The design promises V(omega_n) = 0; the published fit (V_tol = 5 %) leaves between
        // 0.0002 and 0.0124 over zeta in (0, 0.3] (measured: 0.0036 near 0, 0.0124 at 0.3).
        let v: Vec<f64> = damping_grid(0.3, 300)
            .map(|zeta| v_at(&shaper(ShaperKind::TwoHumpEi, zeta, 0.05), 1.0, zeta))
            .collect();
        let max = v.iter().copied().fold(0.0, f64::max);
        assert!(max < 0.0125 && max > 0.012, "max {max}");
        assert!((v[0] - 0.0036).abs() < 5e-4, "near zeta = 0: {}", v[0]);
    }

    #[test]
    fn three_hump_ei_fit_holds_v_tol_at_the_design_frequency() {
        // The design promises V(omega_n) = V_tol = 5 %; the published fit gives 0.042 to
        // 0.0506 over zeta in (0, 0.2] (measured: 0.0505 near 0, 0.0420 at 0.2).
        for zeta in damping_grid(0.2, 200) {
            let v = v_at(&shaper(ShaperKind::ThreeHumpEi, zeta, 0.05), 1.0, zeta);
            assert!((0.0419..0.0506).contains(&v), "zeta {zeta}: {v}");
        }
        let end = v_at(&shaper(ShaperKind::ThreeHumpEi, 0.2, 0.05), 1.0, 0.2);
        assert!((end - 0.042).abs() < 1e-3, "{end}");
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
            for i in 1..=12 {
                let v_tol = f64::from(i) / 40.0;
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
        for v_tol in [0.01, 0.024, 0.301, 0.5] {
            assert_refused(ShaperKind::SinghoseEi, 0.1, v_tol, "V_tol", v_tol);
            assert!(design(ShaperKind::SinghoseEi, F_N, 0.0, v_tol).is_ok());
        }
        for v_tol in [0.025, 0.3] {
            assert!(design(ShaperKind::SinghoseEi, F_N, 0.1, v_tol).is_ok());
        }
        let allowed = design(ShaperKind::SinghoseEi, F_N, 0.1, 0.5)
            .unwrap_err()
            .allowed;
        assert!(
            allowed.starts_with("[0.025, 0.3] for SinghoseEI"),
            "{allowed}"
        );
    }
}

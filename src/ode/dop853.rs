//! Adaptive Dormand-Prince 8(5,3) ("DOP853", Hairer, Norsett & Wanner, *Solving Ordinary
//! Differential Equations I*, II.10): an eighth-order step with the combined fifth- and
//! third-order error estimate of Hairer's code, landing exactly on the end of the interval.

use super::combine::combine;
use super::control::{Pair, Settings, Tolerances, DEFAULT_MAX_STEPS};
use super::{OdeError, Outcome};
use crate::validation::RangeError;

/// Nodes c_i of the twelve stages.
const C: [f64; 12] = [
    0.0,
    0.05260015195876773,
    0.0789002279381516,
    0.1183503419072274,
    0.2816496580927726,
    0.3333333333333333,
    0.25,
    0.3076923076923077,
    0.6512820512820513,
    0.6,
    0.8571428571428571,
    1.0,
];
/// Rows of the matrix a_ij of the twelve stages.
const A: [&[f64]; 12] = [
    &[],
    &[0.05260015195876773],
    &[0.0197250569845379, 0.0591751709536137],
    &[0.02958758547680685, 0.0, 0.08876275643042054],
    &[
        0.2413651341592667,
        0.0,
        -0.8845494793282861,
        0.924834003261792,
    ],
    &[
        0.037037037037037035,
        0.0,
        0.0,
        0.17082860872947386,
        0.12546768756682242,
    ],
    &[
        0.037109375,
        0.0,
        0.0,
        0.17025221101954405,
        0.06021653898045596,
        -0.017578125,
    ],
    &[
        0.03709200011850479,
        0.0,
        0.0,
        0.17038392571223998,
        0.10726203044637328,
        -0.015319437748624402,
        0.008273789163814023,
    ],
    &[
        0.6241109587160757,
        0.0,
        0.0,
        -3.3608926294469414,
        -0.868219346841726,
        27.59209969944671,
        20.154067550477894,
        -43.48988418106996,
    ],
    &[
        0.47766253643826434,
        0.0,
        0.0,
        -2.4881146199716677,
        -0.590290826836843,
        21.230051448181193,
        15.279233632882423,
        -33.28821096898486,
        -0.020331201708508627,
    ],
    &[
        -0.9371424300859873,
        0.0,
        0.0,
        5.186372428844064,
        1.0914373489967295,
        -8.149787010746927,
        -18.52006565999696,
        22.739487099350505,
        2.4936055526796523,
        -3.0467644718982196,
    ],
    &[
        2.273310147516538,
        0.0,
        0.0,
        -10.53449546673725,
        -2.0008720582248625,
        -17.9589318631188,
        27.94888452941996,
        -2.8589982771350235,
        -8.87285693353063,
        12.360567175794303,
        0.6433927460157636,
    ],
];
/// The eighth-order weights.
const B: [f64; 12] = [
    0.054293734116568765,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    0.3111643669578199,
    -0.1521609496625161,
    0.20136540080403034,
    0.04471061572777259,
];
/// Difference between the eighth-order and the embedded third-order weights.
const E3: [f64; 12] = [
    -0.18980075407240762,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    -0.4226823213237919,
    -0.1521609496625161,
    0.20136540080403034,
    0.02265179219836082,
];
/// Difference between the eighth-order and the embedded fifth-order weights.
const E5: [f64; 12] = [
    0.01312004499419488,
    0.0,
    0.0,
    0.0,
    0.0,
    -1.2251564463762044,
    -0.4957589496572502,
    1.6643771824549864,
    -0.35032884874997366,
    0.3341791187130175,
    0.08192320648511571,
    -0.022355307863886294,
];

/// The controller's exponent: the error estimate is of order 7.
const EXPONENT: f64 = -0.125;

/// Dormand-Prince 8(5,3): twelve stages per step, the first of them the derivative at the
/// end of the step before (12 evaluations per step: 11 stages and the derivative at its
/// end; 11 for the step that lands on the end of the interval), accepting a step when the
/// combined error norm `e5^2 / sqrt(e5^2 + 0.01 e3^2)` is at most 1, where `e5`, `e3` are
/// the RMS of the two embedded estimates scaled by `atol + rtol max(|x_i|, |x_new_i|)`.
///
/// For smooth problems at tight tolerances it takes far longer steps than Dormand-Prince
/// 5(4): about half the evaluations at `rtol = 1e-8`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dop853 {
    settings: Settings,
}

impl Dop853 {
    /// Default limit on steps (accepted and rejected) per interval.
    pub const DEFAULT_MAX_STEPS: u64 = DEFAULT_MAX_STEPS;

    /// An integrator with relative and absolute tolerances (finite, > 0; errors named
    /// `"rtol"` and `"atol"`).
    pub fn new(rtol: f64, atol: f64) -> Result<Self, RangeError> {
        Settings::new(rtol, atol).map(|settings| Self { settings })
    }

    /// The same integrator with another limit on steps per interval.
    pub fn with_max_steps(self, max_steps: u64) -> Self {
        let settings = Settings {
            max_steps,
            ..self.settings
        };
        Self { settings }
    }

    /// Integrate `x' = f(t, x)` from `(t0, x0)` over `h`, landing exactly on `t0 + h`.
    ///
    /// `step` is the step size to try first: the `next_step` of the previous interval's
    /// [`Outcome`], or `None` to pick one from the problem. The first stage is evaluated
    /// afresh at every call, because inputs may jump at interval boundaries.
    pub fn integrate<const N: usize>(
        &self,
        f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        h: f64,
        step: Option<f64>,
    ) -> Result<Outcome<N>, OdeError> {
        let stages = Stages([[0.0; N]; 12]);
        self.settings.integrate(stages, f, t0, x0, h, step)
    }
}

/// The twelve stages of one step.
struct Stages<const N: usize>([[f64; N]; 12]);

impl<const N: usize> Pair<N> for Stages<N> {
    const EXPONENT: f64 = EXPONENT;
    const TRIAL_EVALUATIONS: u64 = 11;

    fn trial(
        &mut self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        tolerances: &Tolerances,
        t: f64,
        x: &[f64; N],
        rate: &[f64; N],
        h: f64,
    ) -> ([f64; N], f64) {
        let k = &mut self.0;
        k[0] = *rate;
        for i in 1..12 {
            k[i] = f(t + C[i] * h, &combine(x, h, A[i], &k[..i]));
        }
        let x_new = combine(x, h, &B, k);
        let e5 = tolerances.error_squares(x, &x_new, &combine(&[0.0; N], h, &E5, k));
        let e3 = tolerances.error_squares(x, &x_new, &combine(&[0.0; N], h, &E3, k));
        let denominator = e5 + 0.01 * e3;
        let err = if denominator == 0.0 {
            0.0
        } else {
            e5 / (denominator * N as f64).sqrt()
        };
        (x_new, err)
    }

    fn end_rate(
        &mut self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t: f64,
        x_new: &[f64; N],
    ) -> ([f64; N], u64) {
        (f(t, x_new), 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;
    use crate::ode::DormandPrince;

    /// Harmonic oscillator x'' = -x as a first-order system.
    fn oscillator(_: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -x[0]]
    }

    /// y' = cos(t) y, solved by y = exp(sin t): time-dependent, smooth everywhere.
    fn exp_sin(t: f64, y: &[f64; 1]) -> [f64; 1] {
        [math::cos(t) * y[0]]
    }

    #[test]
    fn the_tableau_is_consistent() {
        // Each node is the sum of its row (c_i = sum_j a_ij), the weights sum to 1 and
        // both error weight sets to 0 (differences of two consistent weight sets): a
        // mistyped coefficient breaks one of these to far more than rounding.
        for (i, row) in A.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - C[i]).abs() < 1e-14,
                "row {i}: {sum} against c = {}",
                C[i]
            );
        }
        assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!(E3.iter().sum::<f64>().abs() < 1e-14);
        assert!(E5.iter().sum::<f64>().abs() < 1e-14);
    }

    #[test]
    fn fixed_steps_converge_with_order_eight() {
        // The global error of an order-8 method over [0, 4] falls as h^8: 256 times per
        // halving of the step. One wrong coefficient drops the order to 7 or less (128 or
        // less); the order-5 estimate's weights would give 32.
        let tolerances = Tolerances::new(1e-6, 1e-6).unwrap();
        let solution = |t: f64| math::exp(math::sin(t));
        let error = |n: u32| {
            let h = 4.0 / f64::from(n);
            let mut stages = Stages([[0.0; 1]; 12]);
            let mut y = [solution(0.0)];
            for i in 0..n {
                let t = f64::from(i) * h;
                let rate = exp_sin(t, &y);
                y = stages.trial(&mut exp_sin, &tolerances, t, &y, &rate, h).0;
            }
            (y[0] - solution(4.0)).abs()
        };
        // Measured: about 300 from 8 and from 12 steps (errors 3e-9 and 1e-10); from 16
        // steps on, rounding (1e-14) takes over.
        for n in [8, 12] {
            let ratio = error(n) / error(2 * n);
            assert!((200.0..400.0).contains(&ratio), "{n} steps: ratio {ratio}");
        }
    }

    #[test]
    fn oscillator_error_follows_the_tolerance_in_fewer_evaluations() {
        // cos(10) after 10 s at rtol = atol = 1e-10: within 1e-8 as Dormand-Prince 5(4),
        // with well under half its evaluations (eighth order against fifth).
        let dop = Dop853::new(1e-10, 1e-10).unwrap();
        let out = dop
            .integrate(oscillator, 0.0, &[1.0, 0.0], 10.0, None)
            .unwrap();
        let err = (out.state[0] - math::cos(10f64)).abs();
        assert!(err < 1e-8, "err = {err:e}");
        let dp = DormandPrince::new(1e-10, 1e-10).unwrap();
        let five = dp
            .integrate(oscillator, 0.0, &[1.0, 0.0], 10.0, None)
            .unwrap();
        assert!(
            2 * out.rhs_evaluations < five.rhs_evaluations,
            "{} against {}",
            out.rhs_evaluations,
            five.rhs_evaluations
        );
    }

    #[test]
    fn carried_steps_count_their_evaluations() {
        // Ten intervals of 1 s carrying the step size agree with one of 10 s to the
        // tolerance scale. Each call evaluates its first stage (1; the first also estimates
        // a step: 1 more), each trial 11 stages, and each accepted step that does not land
        // 1 more for its successor's first stage.
        let dop = Dop853::new(1e-9, 1e-9).unwrap();
        let whole = dop
            .integrate(oscillator, 0.0, &[1.0, 0.0], 10.0, None)
            .unwrap();
        let (mut x, mut step, mut evals) = ([1.0, 0.0], None, 0);
        for i in 0..10 {
            let out = dop.integrate(oscillator, i as f64, &x, 1.0, step).unwrap();
            (x, step, evals) = (out.state, out.next_step, evals + out.rhs_evaluations);
        }
        assert!((x[0] - whole.state[0]).abs() < 1e-7);
        assert!((x[0] - math::cos(10f64)).abs() < 1e-7);
        // 2 + 9 first stages, 10 landing trials of 11 and 12 for each step that does not
        // land: evals - 11 - 110 is a multiple of 12 (no rejections on this smooth problem).
        assert_eq!((evals - 11 - 110) % 12, 0, "{evals}");
    }

    #[test]
    fn lands_exactly_on_a_tiny_interval() {
        // One step of 1e-6 on x' = 1: the first stage, the step estimate and one landing
        // trial of 11 stages.
        let dop = Dop853::new(1e-6, 1e-6).unwrap();
        let out = dop
            .integrate(|_, _| [1.0], 5.0, &[0.0], 1e-6, None)
            .unwrap();
        assert!((out.state[0] - 1e-6).abs() < 1e-15);
        assert_eq!(out.rhs_evaluations, 13);
    }

    #[test]
    fn refuses_bad_tolerances_and_intervals_and_blow_up() {
        assert_eq!(Dop853::new(0.0, 1.0).unwrap_err().name, "rtol");
        assert_eq!(Dop853::new(1.0, f64::NAN).unwrap_err().name, "atol");
        let dop = Dop853::new(1e-8, 1e-8).unwrap();
        let err = dop.integrate(oscillator, 0.0, &[1.0, 0.0], 0.0, None);
        assert!(matches!(err, Err(OdeError::InvalidInterval { .. })));
        // x' = x^2 from 1 reaches infinity at t = 1.
        match dop.integrate(|_, x| [x[0] * x[0]], 0.0, &[1.0], 2.0, None) {
            Err(OdeError::StepSizeUnderflow { t, .. } | OdeError::NonFinite { t }) => {
                assert!((t - 1.0).abs() < 1e-6, "t = {t}")
            }
            other => panic!("unexpected {other:?}"),
        }
        let limited = dop.with_max_steps(3);
        let err = limited.integrate(oscillator, 0.0, &[1.0, 0.0], 100.0, None);
        assert!(matches!(
            err,
            Err(OdeError::TooManySteps { max_steps: 3, .. })
        ));
    }
}

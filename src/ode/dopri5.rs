//! Adaptive Dormand-Prince 5(4) with FSAL, scaled error control and an exact landing.

use super::combine::combine;
use super::control::{
    accepted, controller_factor, growth_limit, rejection_factor, too_small, Pair, Settings, Start,
    Tolerances, DEFAULT_MAX_STEPS,
};
use super::dense::DenseStep;
use super::{check_interval, OdeError, Outcome};
use crate::validation::RangeError;

/// Nodes c_i of the Dormand-Prince tableau.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Rows of the Dormand-Prince matrix a_ij; the last row is also the 5th-order weights.
const A: [&[f64]; 7] = [
    &[],
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ],
    &[
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
    &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Difference between the 5th- and the embedded 4th-order weights (the error estimate).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Dormand-Prince 5(4): an error-controlled explicit Runge-Kutta method (local
/// extrapolation, first-same-as-last), accepting a step when the RMS of
/// `err_i / (atol + rtol max(|x_i|, |x_new_i|))` is at most 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DormandPrince {
    settings: Settings,
}

/// The controller's exponent: the error estimate is of order 4.
const EXPONENT: f64 = -0.2;

impl DormandPrince {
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
        let stages = Stages([[0.0; N]; 7]);
        self.settings.integrate(stages, f, t0, x0, h, step)
    }

    /// Integrate `x' = f(t, x)` from `(t0, x0)` with steps of the method's own choosing, at
    /// most `h_max` each, until one reaches `t_end`, and return that step with its dense
    /// output (read the state at `t_end` with [`DenseStep::at`]) and the evaluations
    /// taken. `step` is the step size to try first, as for [`integrate`](Self::integrate).
    ///
    /// Unlike `integrate`, no step is cut short to land on `t_end`: for a right-hand side
    /// that stays the same past `t_end` (inputs held), [`continue_past`](Self::continue_past)
    /// goes on from the returned step without a fresh first stage.
    pub fn integrate_past<const N: usize>(
        &self,
        mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        t_end: f64,
        step: Option<f64>,
        h_max: f64,
    ) -> Result<(DenseStep<N>, u64), OdeError> {
        let (start, evaluations) = self.start(&mut f, t0, x0, t_end - t0, step)?;
        self.run_past(f, start, t_end, h_max, evaluations)
    }

    /// [`integrate_past`](Self::integrate_past) from the end of `previous`, a step of the
    /// same right-hand side: its end state, its end rate as the first stage (first same as
    /// last) and its proposed step size. A `t_end` inside `previous` costs nothing.
    pub fn continue_past<const N: usize>(
        &self,
        f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        previous: &DenseStep<N>,
        t_end: f64,
        h_max: f64,
    ) -> Result<(DenseStep<N>, u64), OdeError> {
        if previous.covers(t_end) {
            return Ok((*previous, 0));
        }
        let (x, rate) = previous.end();
        let t = previous.end_time();
        check_interval(t, x, t_end - t)?;
        let start = Start {
            t,
            x: *x,
            rate: *rate,
            h_try: previous.next_step(),
        };
        self.run_past(f, start, t_end, h_max, 0)
    }

    /// The first stage and the step to try of a run over `span` (see [`Tolerances::start`]).
    fn start<const N: usize>(
        &self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        span: f64,
        step: Option<f64>,
    ) -> Result<(Start<N>, u64), OdeError> {
        self.settings
            .tolerances
            .start(f, t0, x0, span, step, -EXPONENT)
    }

    /// The steps of [`integrate_past`](Self::integrate_past) from `start`.
    fn run_past<const N: usize>(
        &self,
        mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        start: Start<N>,
        t_end: f64,
        h_max: f64,
        mut evaluations: u64,
    ) -> Result<(DenseStep<N>, u64), OdeError> {
        let Start {
            mut t,
            mut x,
            mut rate,
            mut h_try,
        } = start;
        let mut stages = Stages([[0.0; N]; 7]);
        let h_min = 16.0 * f64::EPSILON * t.abs().max(t_end.abs()).max(t_end - t);
        let (mut rejected, mut diverged) = (false, false);
        for _ in 0..self.settings.max_steps {
            h_try = h_try.min(h_max);
            if h_try < h_min {
                return Err(too_small(diverged, t, h_try));
            }
            let (x_new, err) = stages.trial(&mut f, &self.settings.tolerances, t, &x, &rate, h_try);
            evaluations += 6;
            if accepted(err, &x_new) {
                let proposal = h_try * controller_factor(err, EXPONENT).min(growth_limit(rejected));
                if t + h_try >= t_end {
                    let dense = DenseStep::new(t, h_try, &x, &x_new, &stages.0, proposal);
                    return Ok((dense, evaluations));
                }
                t += h_try;
                x = x_new;
                rate = stages.0[6];
                h_try = proposal;
                (rejected, diverged) = (false, false);
            } else {
                diverged = !err.is_finite();
                h_try *= rejection_factor(err, EXPONENT);
                rejected = true;
            }
        }
        Err(OdeError::TooManySteps {
            t,
            max_steps: self.settings.max_steps,
        })
    }
}

/// The seven stages of one Dormand-Prince step; the last is the derivative at its end.
struct Stages<const N: usize>([[f64; N]; 7]);

impl<const N: usize> Pair<N> for Stages<N> {
    const EXPONENT: f64 = EXPONENT;
    const TRIAL_EVALUATIONS: u64 = 6;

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
        for i in 1..7 {
            k[i] = f(t + C[i] * h, &combine(x, h, A[i], &k[..i]));
        }
        let x_new = combine(x, h, A[6], &k[..6]);
        let err = tolerances.error_norm(x, &x_new, &combine(&[0.0; N], h, &E, k));
        (x_new, err)
    }

    fn end_rate(
        &mut self,
        _: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        _: f64,
        _: &[f64; N],
    ) -> ([f64; N], u64) {
        (self.0[6], 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;

    /// Harmonic oscillator x'' = -x as a first-order system.
    fn oscillator(_: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -x[0]]
    }

    #[test]
    fn oscillator_error_follows_the_tolerance() {
        // cos(10) after 10 s; with rtol = atol = 1e-10 the global error stays within
        // ~100 tol (local errors of ~tol per step accumulate over a few hundred steps).
        let dp = DormandPrince::new(1e-10, 1e-10).unwrap();
        let out = dp
            .integrate(oscillator, 0.0, &[1.0, 0.0], 10.0, None)
            .unwrap();
        let err = (out.state[0] - math::cos(10f64)).abs();
        assert!(err < 1e-8, "err = {err:e}");
        assert!(out.next_step.unwrap() > 0.0);
    }

    #[test]
    fn carried_step_reproduces_one_long_interval_closely() {
        // Splitting [0, 10] into 10 calls that carry the step size agrees with one call to
        // within the tolerance scale (different step grids, same error control).
        let dp = DormandPrince::new(1e-9, 1e-9).unwrap();
        let whole = dp
            .integrate(oscillator, 0.0, &[1.0, 0.0], 10.0, None)
            .unwrap();
        let (mut x, mut step, mut evals) = ([1.0, 0.0], None, 0);
        for i in 0..10 {
            let out = dp.integrate(oscillator, i as f64, &x, 1.0, step).unwrap();
            (x, step, evals) = (out.state, out.next_step, evals + out.rhs_evaluations);
        }
        assert!((x[0] - whole.state[0]).abs() < 1e-7);
        // Only the first call estimates a step (one extra evaluation); each call starts FSAL
        // afresh (one evaluation) and every step costs six: evaluations = 1 + 10 + 6 n.
        assert_eq!((evals - 11) % 6, 0);
    }

    #[test]
    fn a_free_run_continued_in_pieces_is_one_run_bit_for_bit() {
        // Continuing from each returned step (its end, end rate and proposed step) takes
        // the very steps one run to the last end takes: the same step covers t = 10, with
        // the same evaluations in all, whatever the points asked for on the way.
        let dp = DormandPrince::new(1e-9, 1e-9).unwrap();
        let (whole, whole_evaluations) = dp
            .integrate_past(oscillator, 0.0, &[1.0, 0.0], 10.0, None, 1.0)
            .unwrap();
        let (mut step, mut evaluations) = dp
            .integrate_past(oscillator, 0.0, &[1.0, 0.0], 0.01, None, 1.0)
            .unwrap();
        let mut inside = 0;
        for k in 2..=1000 {
            let (next, n) = dp
                .continue_past(oscillator, &step, 0.01 * k as f64, 1.0)
                .unwrap();
            inside += u64::from(n == 0);
            (step, evaluations) = (next, evaluations + n);
        }
        assert_eq!((step, evaluations), (whole, whole_evaluations));
        // Most points fall inside a step already taken (steps of ~0.08 s) and cost nothing.
        assert!(inside > 800, "{inside} of 999 points inside a step");
        let exact = math::cos(10f64);
        assert!((step.at(10.0)[0] - exact).abs() < 1e-8);
    }

    #[test]
    fn a_free_run_keeps_its_steps_within_h_max() {
        // x' = 0 allows any step; h_max = 0.5 bounds the step that covers t = 3.
        let dp = DormandPrince::new(1e-6, 1e-6).unwrap();
        let (step, evaluations) = dp
            .integrate_past(|_, _| [0.0], 0.0, &[1.0], 3.0, None, 0.5)
            .unwrap();
        assert!(step.covers(3.0), "{step:?}");
        assert!(
            !step.covers(step.end_time() - 0.5 - 1e-9),
            "{step:?} is longer than 0.5"
        );
        assert_eq!(step.at(3.0), [1.0]);
        // From the estimated first step of 1e-6 the steps grow fivefold (1e-6 ... 0.39)
        // until h_max: 9 steps to t = 0.488, then 6 of 0.5, the last from 2.988 covering
        // t = 3; 15 steps of 6 evaluations, plus the first stage and the estimate.
        assert_eq!(evaluations, 2 + 6 * 15, "{step:?}");
    }

    #[test]
    fn lands_exactly_on_a_tiny_interval() {
        // One step of 1e-6 on x' = 1: x = 1e-6 up to the rounding of t0 + h at t0 = 5
        // (half an ulp of 5, 4.4e-16), in one step (1 + 1 + 6 evaluations).
        let dp = DormandPrince::new(1e-6, 1e-6).unwrap();
        let out = dp.integrate(|_, _| [1.0], 5.0, &[0.0], 1e-6, None).unwrap();
        assert!((out.state[0] - 1e-6).abs() < 1e-15);
        assert_eq!(out.rhs_evaluations, 8);
    }

    #[test]
    fn refuses_bad_tolerances_and_intervals() {
        assert_eq!(DormandPrince::new(0.0, 1.0).unwrap_err().name, "rtol");
        assert_eq!(DormandPrince::new(1.0, -1.0).unwrap_err().name, "atol");
        assert_eq!(
            DormandPrince::new(f64::INFINITY, 1.0).unwrap_err().name,
            "rtol"
        );
        let dp = DormandPrince::new(1e-6, 1e-6).unwrap();
        let err = dp.integrate(oscillator, 0.0, &[1.0, 0.0], -1.0, None);
        assert!(matches!(err, Err(OdeError::InvalidInterval { .. })));
        let err = dp.integrate(oscillator, 0.0, &[f64::NAN, 0.0], 1.0, None);
        assert!(matches!(err, Err(OdeError::NonFinite { t }) if t == 0.0));
    }

    #[test]
    fn finite_time_blow_up_is_an_error() {
        // x' = x^2 from 1 reaches infinity at t = 1: the step size collapses there (the
        // numerical solution lags the true one by ~rtol, so possibly just after t = 1).
        let dp = DormandPrince::new(1e-8, 1e-8).unwrap();
        let err = dp
            .integrate(|_, x| [x[0] * x[0]], 0.0, &[1.0], 2.0, None)
            .unwrap_err();
        match err {
            OdeError::StepSizeUnderflow { t, .. } | OdeError::NonFinite { t } => {
                assert!((t - 1.0).abs() < 1e-6, "t = {t}")
            }
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn step_limit_is_an_error() {
        let dp = DormandPrince::new(1e-12, 1e-12).unwrap().with_max_steps(10);
        let err = dp.integrate(oscillator, 0.0, &[1.0, 0.0], 100.0, None);
        assert!(matches!(
            err,
            Err(OdeError::TooManySteps { max_steps: 10, .. })
        ));
    }

    #[test]
    fn error_messages_say_what_happened() {
        let msg = OdeError::StepSizeUnderflow { t: 1.5, h: 1e-18 }.to_string();
        assert!(msg.contains("step size underflow at t = 1.5"), "{msg}");
        let msg = OdeError::NonFinite { t: 2.0 }.to_string();
        assert!(msg.contains("NaN or infinite at t = 2"), "{msg}");
    }
}

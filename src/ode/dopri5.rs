//! Adaptive Dormand-Prince 5(4) with FSAL, scaled error control and an exact landing.

use super::combine::combine;
use super::dense::DenseStep;
use super::{all_finite, check_interval, OdeError, Outcome};
use crate::math;
use crate::validation::{positive, RangeError};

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

/// Safety factor of the step-size controller.
const SAFETY: f64 = 0.9;
/// Smallest factor by which one step may shrink the step size.
const FAC_MIN: f64 = 0.2;
/// Largest factor by which one step may grow the step size.
const FAC_MAX: f64 = 5.0;
/// A step that would leave less than this fraction of itself to the end is stretched to it.
const STRETCH: f64 = 0.01;

/// Dormand-Prince 5(4): an error-controlled explicit Runge-Kutta method (local
/// extrapolation, first-same-as-last), accepting a step when the RMS of
/// `err_i / (atol + rtol max(|x_i|, |x_new_i|))` is at most 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DormandPrince {
    rtol: f64,
    atol: f64,
    max_steps: u64,
}

impl DormandPrince {
    /// Default limit on steps (accepted and rejected) per interval.
    pub const DEFAULT_MAX_STEPS: u64 = 1_000_000;

    /// An integrator with relative and absolute tolerances (finite, > 0; errors named
    /// `"rtol"` and `"atol"`).
    pub fn new(rtol: f64, atol: f64) -> Result<Self, RangeError> {
        Ok(Self {
            rtol: positive("rtol", rtol)?,
            atol: positive("atol", atol)?,
            max_steps: Self::DEFAULT_MAX_STEPS,
        })
    }

    /// The same integrator with another limit on steps per interval.
    pub fn with_max_steps(self, max_steps: u64) -> Self {
        Self { max_steps, ..self }
    }

    /// Integrate `x' = f(t, x)` from `(t0, x0)` over `h`, landing exactly on `t0 + h`.
    ///
    /// `step` is the step size to try first: the `next_step` of the previous interval's
    /// [`Outcome`], or `None` to pick one from the problem. The first stage is evaluated
    /// afresh at every call, because inputs may jump at interval boundaries.
    pub fn integrate<const N: usize>(
        &self,
        mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        h: f64,
        step: Option<f64>,
    ) -> Result<Outcome<N>, OdeError> {
        let (start, mut evaluations) = self.start(&mut f, t0, x0, h, step)?;
        let t_end = t0 + h;
        let mut k = [[0.0; N]; 7];
        k[0] = start.rate;
        let mut h_try = start.h_try;
        // Smallest step that still moves the time at this scale.
        let h_min = 16.0 * f64::EPSILON * t0.abs().max(t_end.abs()).max(h);
        let (mut t, mut x) = (t0, *x0);
        let mut rejected = false;
        let mut diverged = false;
        for _ in 0..self.max_steps {
            if h_try < h_min {
                return Err(too_small(diverged, t, h_try));
            }
            let last = t + (1.0 + STRETCH) * h_try >= t_end;
            let h_step = if last { t_end - t } else { h_try };
            let (x_new, err) = self.trial(&mut f, t, &x, &mut k, h_step);
            evaluations += 6;
            if accepted(err, &x_new) {
                let growth = if rejected { 1.0 } else { FAC_MAX };
                let proposal = h_step * controller_factor(err).min(growth);
                if last {
                    // A step cut short to land on the end says little about the next one:
                    // keep the planned size unless the error asks for a smaller one.
                    let next = if h_step < h_try && proposal >= h_step {
                        proposal.max(h_try)
                    } else {
                        proposal
                    };
                    return Ok(Outcome {
                        state: x_new,
                        rhs_evaluations: evaluations,
                        next_step: Some(next),
                    });
                }
                t += h_step;
                x = x_new;
                k[0] = k[6];
                h_try = proposal;
                rejected = false;
                diverged = false;
            } else {
                diverged = !err.is_finite();
                h_try = h_step * rejection_factor(err);
                rejected = true;
            }
        }
        Err(OdeError::TooManySteps {
            t,
            max_steps: self.max_steps,
        })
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

    /// Where a run over `span` from `(t0, x0)` starts: the first stage, and `step` (if a
    /// usable size) or an estimated first step; with the evaluations taken.
    fn start<const N: usize>(
        &self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        span: f64,
        step: Option<f64>,
    ) -> Result<(Start<N>, u64), OdeError> {
        check_interval(t0, x0, span)?;
        let rate = f(t0, x0);
        if !all_finite(&rate) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let (h_try, evaluations) = match step.filter(|s| s.is_finite() && *s > 0.0) {
            Some(s) => (s, 1),
            None => (self.initial_step(f, t0, x0, &rate, span), 2),
        };
        let start = Start {
            t: t0,
            x: *x0,
            rate,
            h_try,
        };
        Ok((start, evaluations))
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
            rate,
            mut h_try,
        } = start;
        let mut k = [[0.0; N]; 7];
        k[0] = rate;
        let h_min = 16.0 * f64::EPSILON * t.abs().max(t_end.abs()).max(t_end - t);
        let (mut rejected, mut diverged) = (false, false);
        for _ in 0..self.max_steps {
            h_try = h_try.min(h_max);
            if h_try < h_min {
                return Err(too_small(diverged, t, h_try));
            }
            let (x_new, err) = self.trial(&mut f, t, &x, &mut k, h_try);
            evaluations += 6;
            if accepted(err, &x_new) {
                let growth = if rejected { 1.0 } else { FAC_MAX };
                let proposal = h_try * controller_factor(err).min(growth);
                if t + h_try >= t_end {
                    let dense = DenseStep::new(t, h_try, &x, &x_new, &k, proposal);
                    return Ok((dense, evaluations));
                }
                t += h_try;
                x = x_new;
                k[0] = k[6];
                h_try = proposal;
                (rejected, diverged) = (false, false);
            } else {
                diverged = !err.is_finite();
                h_try *= rejection_factor(err);
                rejected = true;
            }
        }
        Err(OdeError::TooManySteps {
            t,
            max_steps: self.max_steps,
        })
    }

    /// One trial step from `(t, x)` over `h` with `k[0] = f(t, x)`: fills the stages
    /// `k[1..7]` and returns the fifth-order state and the scaled error norm.
    fn trial<const N: usize>(
        &self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t: f64,
        x: &[f64; N],
        k: &mut [[f64; N]; 7],
        h: f64,
    ) -> ([f64; N], f64) {
        for i in 1..7 {
            k[i] = f(t + C[i] * h, &combine(x, h, A[i], &k[..i]));
        }
        let x_new = combine(x, h, A[6], &k[..6]);
        let err = self.error_norm(x, &x_new, &combine(&[0.0; N], h, &E, k));
        (x_new, err)
    }

    /// RMS of `delta` scaled by `atol + rtol max(|x|, |x_new|)`.
    fn error_norm<const N: usize>(&self, x: &[f64; N], x_new: &[f64; N], delta: &[f64; N]) -> f64 {
        self.rms(delta, |i| x[i].abs().max(x_new[i].abs()))
    }

    /// RMS of `v_i / (atol + rtol size(i))`.
    fn rms<const N: usize>(&self, v: &[f64; N], size: impl Fn(usize) -> f64) -> f64 {
        let sum: f64 = v
            .iter()
            .enumerate()
            .map(|(i, vi)| (vi / (self.atol + self.rtol * size(i))).powi(2))
            .sum();
        (sum / N.max(1) as f64).sqrt()
    }

    /// A first step size from the problem's scales (Hairer, Norsett & Wanner, II.4),
    /// at most the interval length `h`; costs one evaluation.
    fn initial_step<const N: usize>(
        &self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        f0: &[f64; N],
        h: f64,
    ) -> f64 {
        let size = |i: usize| x0[i].abs();
        let (d0, d1) = (self.rms(x0, size), self.rms(f0, size));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(h);
        let f1 = f(t0 + h0, &combine(x0, h0, &[1.0], std::slice::from_ref(f0)));
        let mut diff = [0.0; N];
        for (d, (a, b)) in diff.iter_mut().zip(f1.iter().zip(f0)) {
            *d = (a - b) / h0;
        }
        let d2 = self.rms(&diff, size);
        let dmax = d1.max(d2);
        let h1 = if !dmax.is_finite() {
            h0
        } else if dmax <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            math::pow(0.01 / dmax, 0.2)
        };
        (100.0 * h0).min(h1).min(h)
    }
}

/// Where a free run starts: the time, the state, its derivative and the step to try.
struct Start<const N: usize> {
    t: f64,
    x: [f64; N],
    rate: [f64; N],
    h_try: f64,
}

/// Why the step size fell below the smallest one at `t`: the state blew up (`diverged`),
/// or the error control asked for ever smaller steps.
fn too_small(diverged: bool, t: f64, h: f64) -> OdeError {
    if diverged {
        OdeError::NonFinite { t }
    } else {
        OdeError::StepSizeUnderflow { t, h }
    }
}

/// Whether a trial step with error norm `err` to `x_new` is accepted.
fn accepted<const N: usize>(err: f64, x_new: &[f64; N]) -> bool {
    err.is_finite() && err <= 1.0 && all_finite(x_new)
}

/// The factor by which a rejected step shrinks: the controller's, at most 1, or
/// [`FAC_MIN`] where the error was not even finite.
fn rejection_factor(err: f64) -> f64 {
    if err.is_finite() {
        controller_factor(err).min(1.0)
    } else {
        FAC_MIN
    }
}

/// The elementary controller's factor `SAFETY err^(-1/5)`, clamped to `[FAC_MIN, FAC_MAX]`.
fn controller_factor(err: f64) -> f64 {
    if err == 0.0 {
        FAC_MAX
    } else {
        (SAFETY * math::pow(err, -0.2)).clamp(FAC_MIN, FAC_MAX)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

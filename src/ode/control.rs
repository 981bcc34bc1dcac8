//! What the adaptive methods share: the scaled error norm, the step-size controller, the
//! first step, and the loop that steps across an interval and lands exactly on its end.

use super::combine::combine;
use super::{all_finite, check_interval, OdeError, Outcome};
use crate::math;
use crate::validation::{positive, RangeError};

/// Safety factor of the step-size controller.
const SAFETY: f64 = 0.9;
/// Smallest factor by which one step may shrink the step size.
const FAC_MIN: f64 = 0.2;
/// Largest factor by which one step may grow the step size.
const FAC_MAX: f64 = 5.0;
/// A step that would leave less than this fraction of itself to the end is stretched to it.
const STRETCH: f64 = 0.01;

/// Default limit on steps (accepted and rejected) per interval.
pub(super) const DEFAULT_MAX_STEPS: u64 = 1_000_000;

/// The settings of an adaptive method: its tolerances and its limit on steps per interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Settings {
    pub(super) tolerances: Tolerances,
    pub(super) max_steps: u64,
}

impl Settings {
    /// Finite tolerances > 0 (errors named `"rtol"` and `"atol"`) and the default limit.
    pub(super) fn new(rtol: f64, atol: f64) -> Result<Self, RangeError> {
        Ok(Self {
            tolerances: Tolerances::new(rtol, atol)?,
            max_steps: DEFAULT_MAX_STEPS,
        })
    }

    /// Integrate `x' = f(t, x)` with `pair` from `(t0, x0)` over `h`, landing exactly on
    /// `t0 + h`, trying `step` first (else an estimated first step).
    pub(super) fn integrate<const N: usize, P: Pair<N>>(
        &self,
        mut pair: P,
        mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        h: f64,
        step: Option<f64>,
    ) -> Result<Outcome<N>, OdeError> {
        let (start, mut evaluations) =
            self.tolerances
                .start(&mut f, t0, x0, h, step, -P::EXPONENT)?;
        let Start {
            mut t,
            mut x,
            mut rate,
            mut h_try,
        } = start;
        let t_end = t0 + h;
        // Smallest step that still moves the time at this scale.
        let h_min = 16.0 * f64::EPSILON * t0.abs().max(t_end.abs()).max(h);
        let mut rejected = false;
        let mut diverged = false;
        for _ in 0..self.max_steps {
            if h_try < h_min {
                return Err(too_small(diverged, t, h_try));
            }
            let last = t + (1.0 + STRETCH) * h_try >= t_end;
            let h_step = if last { t_end - t } else { h_try };
            let (x_new, err) = pair.trial(&mut f, &self.tolerances, t, &x, &rate, h_step);
            evaluations += P::TRIAL_EVALUATIONS;
            if accepted(err, &x_new) {
                let growth = growth_limit(rejected);
                let proposal = h_step * controller_factor(err, P::EXPONENT).min(growth);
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
                let (end_rate, n) = pair.end_rate(&mut f, t, &x);
                (rate, evaluations) = (end_rate, evaluations + n);
                h_try = proposal;
                rejected = false;
                diverged = false;
            } else {
                diverged = !err.is_finite();
                h_try = h_step * rejection_factor(err, P::EXPONENT);
                rejected = true;
            }
        }
        Err(OdeError::TooManySteps {
            t,
            max_steps: self.max_steps,
        })
    }
}

/// Relative and absolute tolerances, and the error norms scaled by them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Tolerances {
    rtol: f64,
    atol: f64,
}

impl Tolerances {
    /// Finite tolerances > 0 (errors named `"rtol"` and `"atol"`).
    pub(super) fn new(rtol: f64, atol: f64) -> Result<Self, RangeError> {
        Ok(Self {
            rtol: positive("rtol", rtol)?,
            atol: positive("atol", atol)?,
        })
    }

    /// RMS of `delta` scaled by `atol + rtol max(|x|, |x_new|)`.
    pub(super) fn error_norm<const N: usize>(
        &self,
        x: &[f64; N],
        x_new: &[f64; N],
        delta: &[f64; N],
    ) -> f64 {
        (self.error_squares(x, x_new, delta) / N.max(1) as f64).sqrt()
    }

    /// Sum of the squares of `delta` scaled by `atol + rtol max(|x|, |x_new|)`.
    pub(super) fn error_squares<const N: usize>(
        &self,
        x: &[f64; N],
        x_new: &[f64; N],
        delta: &[f64; N],
    ) -> f64 {
        self.squares(delta, |i| x[i].abs().max(x_new[i].abs()))
    }

    /// RMS of `v_i / (atol + rtol size(i))`.
    fn rms<const N: usize>(&self, v: &[f64; N], size: impl Fn(usize) -> f64) -> f64 {
        (self.squares(v, size) / N.max(1) as f64).sqrt()
    }

    /// Sum of `(v_i / (atol + rtol size(i)))^2`.
    fn squares<const N: usize>(&self, v: &[f64; N], size: impl Fn(usize) -> f64) -> f64 {
        v.iter()
            .enumerate()
            .map(|(i, vi)| (vi / (self.atol + self.rtol * size(i))).powi(2))
            .sum()
    }

    /// Where a run over `span` from `(t0, x0)` starts: the first stage, and `step` (if a
    /// usable size) or an estimated first step for a method whose local error grows as
    /// `h^(1/root)`; with the evaluations taken.
    pub(super) fn start<const N: usize>(
        &self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        span: f64,
        step: Option<f64>,
        root: f64,
    ) -> Result<(Start<N>, u64), OdeError> {
        check_interval(t0, x0, span)?;
        let rate = f(t0, x0);
        if !all_finite(&rate) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let (h_try, evaluations) = match step.filter(|s| s.is_finite() && *s > 0.0) {
            Some(s) => (s, 1),
            None => (self.initial_step(f, t0, x0, &rate, span, root), 2),
        };
        let start = Start {
            t: t0,
            x: *x0,
            rate,
            h_try,
        };
        Ok((start, evaluations))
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
        root: f64,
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
            math::pow(0.01 / dmax, root)
        };
        (100.0 * h0).min(h1).min(h)
    }
}

/// Where a run starts: the time, the state, its derivative and the step to try.
pub(super) struct Start<const N: usize> {
    pub(super) t: f64,
    pub(super) x: [f64; N],
    pub(super) rate: [f64; N],
    pub(super) h_try: f64,
}

/// An embedded Runge-Kutta pair as [`Settings::integrate`] drives it.
pub(super) trait Pair<const N: usize> {
    /// The controller's exponent, `-1 / (q + 1)` for an error estimate of order `q`.
    const EXPONENT: f64;
    /// Evaluations one trial step takes.
    const TRIAL_EVALUATIONS: u64;

    /// One trial step from `(t, x)` with `rate = f(t, x)` over `h`: the new state and the
    /// scaled error norm.
    fn trial(
        &mut self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        tolerances: &Tolerances,
        t: f64,
        x: &[f64; N],
        rate: &[f64; N],
        h: f64,
    ) -> ([f64; N], f64);

    /// The derivative at the end `(t, x_new)` of the last trial, with the evaluations it
    /// took (none where the last stage is already there: first same as last).
    fn end_rate(
        &mut self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t: f64,
        x_new: &[f64; N],
    ) -> ([f64; N], u64);
}

/// Why the step size fell below the smallest one at `t`: the state blew up (`diverged`),
/// or the error control asked for ever smaller steps.
pub(super) fn too_small(diverged: bool, t: f64, h: f64) -> OdeError {
    if diverged {
        OdeError::NonFinite { t }
    } else {
        OdeError::StepSizeUnderflow { t, h }
    }
}

/// Whether a trial step with error norm `err` to `x_new` is accepted.
pub(super) fn accepted<const N: usize>(err: f64, x_new: &[f64; N]) -> bool {
    err.is_finite() && err <= 1.0 && all_finite(x_new)
}

/// The factor by which an accepted step's successor may grow after a rejection (`1`) or
/// otherwise ([`FAC_MAX`]).
pub(super) fn growth_limit(rejected: bool) -> f64 {
    if rejected {
        1.0
    } else {
        FAC_MAX
    }
}

/// The factor by which a rejected step shrinks: the controller's, at most 1, or
/// [`FAC_MIN`] where the error was not even finite.
pub(super) fn rejection_factor(err: f64, exponent: f64) -> f64 {
    if err.is_finite() {
        controller_factor(err, exponent).min(1.0)
    } else {
        FAC_MIN
    }
}

/// The elementary controller's factor `SAFETY err^exponent`, clamped to
/// `[FAC_MIN, FAC_MAX]`.
pub(super) fn controller_factor(err: f64, exponent: f64) -> f64 {
    if err == 0.0 {
        FAC_MAX
    } else {
        (SAFETY * math::pow(err, exponent)).clamp(FAC_MIN, FAC_MAX)
    }
}

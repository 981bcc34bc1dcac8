//! The causal shaping filter y(t) = sum_i A_i u(t - t_i) in continuous time.
//!
//! The input is known as pieces: from each communication point on it is a line
//! (a held value, or a value with a slope). Every delayed input u(t - t_i) is evaluated
//! on those pieces, so no delay is ever rounded to a step and any step size, fixed or
//! variable, gives the exact convolution. Only the pieces that a delay can still reach
//! are kept: memory is bounded by the shaper duration over the smallest step.

use super::history::{InputHistory, SearchHints};
use super::impulses::ImpulseSequence;

/// A shaper applied to one signal.
#[derive(Debug, Clone, PartialEq)]
pub struct DelayLine {
    shaper: ImpulseSequence,
    history: InputHistory,
    /// Where each impulse's last search in the history ended.
    hints: SearchHints,
}

impl DelayLine {
    /// A filter for `shaper` whose input has rested at `rest` before the first piece.
    pub fn new(shaper: ImpulseSequence, rest: f64) -> Self {
        Self {
            hints: SearchHints::new(shaper.len()),
            shaper,
            history: InputHistory::new(rest),
        }
    }

    /// The impulse sequence applied.
    pub fn shaper(&self) -> &ImpulseSequence {
        &self.shaper
    }

    /// The input's past, for saving the filter's state.
    pub fn history(&self) -> &InputHistory {
        &self.history
    }

    /// The input's past, for restoring a saved state.
    pub fn history_mut(&mut self) -> &mut InputHistory {
        &mut self.history
    }

    /// From time `t` on (until the next call) the input is `value + slope (s - t)`.
    /// Pieces that no delay can reach from `t` on are dropped.
    pub fn record(&mut self, t: f64, value: f64, slope: f64) {
        self.history.record(t, value, slope, self.shaper.duration());
    }

    /// y(t) = sum_i A_i u(t - t_i), where `current` is the input at `t` itself. Each
    /// impulse's search starts where its last one ended, so a step costs O(1) per impulse.
    pub fn output(&self, t: f64, current: f64) -> f64 {
        self.shaper
            .iter()
            .enumerate()
            .map(|(i, (a, delay))| {
                let u = if delay == 0.0 {
                    current
                } else {
                    self.hints.value_at(i, &self.history, t - delay)
                };
                a * u
            })
            .sum()
    }

    /// y'(t) = sum_i A_i u'(t - t_i), where `current` is the input's slope at `t` itself:
    /// the time derivative of [`output`](Self::output) between the input's pieces' and
    /// the delayed pieces' starts.
    pub fn output_rate(&self, t: f64, current: f64) -> f64 {
        self.shaper
            .iter()
            .map(|(a, delay)| {
                a * if delay == 0.0 {
                    current
                } else {
                    self.history.slope_at(t - delay)
                }
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zv() -> ImpulseSequence {
        // A ZV-like shaper with an irrational spacing, so that no step divides it.
        ImpulseSequence {
            amplitudes: vec![0.5, 0.5],
            times: vec![0.0, std::f64::consts::SQRT_2],
        }
    }

    /// A piecewise-constant input sampled at the communication points: the exact
    /// convolution is known in closed form.
    fn step_at(t0: f64) -> impl Fn(f64) -> f64 {
        move |t| if t >= t0 { 1.0 } else { 0.0 }
    }

    fn run(steps: &[f64], u: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
        let mut line = DelayLine::new(zv(), 0.0);
        let mut t = 0.0;
        let mut out = vec![(t, line.output(t, u(t)))];
        for &h in steps {
            line.record(t, u(t), 0.0);
            t += h;
            // The master has not set a new input yet: the held value applies at t.
            out.push((t, line.output(t, line.history.latest())));
        }
        out
    }

    #[test]
    fn identity_shaper_passes_the_input_through() {
        let line = DelayLine::new(ImpulseSequence::identity(), 0.0);
        assert_eq!(line.output(3.0, 2.5), 2.5);
    }

    #[test]
    fn step_response_is_exact_for_a_step_that_does_not_divide_the_delay() {
        // Input: 1 from t = 0.3 on, set at the communication points 0.1 k.
        // Held input u_h(s) = 1 for s >= 0.3. Expected y(t) = 0.5 u_h(t-) + 0.5 u_h(t - sqrt 2),
        // where u_h(t-) is the held value of the last step.
        let steps = vec![0.1; 40];
        for (t, y) in run(&steps, step_at(0.3 - 1e-12)) {
            let held_now = if t > 0.3 + 1e-9 { 1.0 } else { 0.0 };
            let delayed = if t - std::f64::consts::SQRT_2 >= 0.3 - 1e-9 {
                1.0
            } else {
                0.0
            };
            let expected = 0.5 * held_now + 0.5 * delayed;
            assert!(
                (y - expected).abs() < 1e-15,
                "t = {t}: y = {y}, expected {expected}"
            );
        }
    }

    #[test]
    fn sloped_pieces_give_the_exact_convolution_of_a_ramp() {
        // u(t) = t given as pieces with slope 1 at irregular points: y(t) = t - 0.5 sqrt 2
        // once t >= sqrt 2, exactly (linear pieces reproduce a line).
        let mut line = DelayLine::new(zv(), 0.0);
        let mut t = 0.0;
        for h in [0.13, 0.4, 0.07, 0.9, 0.33, 0.5, 0.21] {
            line.record(t, t, 1.0);
            t += h;
            if t >= std::f64::consts::SQRT_2 {
                let expected = t - 0.5 * std::f64::consts::SQRT_2;
                assert!((line.output(t, t) - expected).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn before_the_first_input_the_signal_is_at_rest() {
        // Resting at u = 2 (a crane standing at a non-zero command): y = 2 at once.
        let mut line = DelayLine::new(zv(), 2.0);
        assert_eq!(line.output(0.0, 2.0), 2.0);
        line.record(0.0, 2.0, 0.0);
        assert_eq!(line.output(0.5, 2.0), 2.0);
        // Resting at 0 and stepped to 1 at t = 0: only the first impulse has arrived.
        let stepped = DelayLine::new(zv(), 0.0);
        assert_eq!(stepped.output(0.0, 1.0), 0.5);
    }

    #[test]
    fn memory_stays_bounded_over_a_long_run() {
        // Step 0.01 s, shaper duration sqrt 2 s: at most ceil(sqrt 2 / 0.01) + 2 pieces.
        let mut line = DelayLine::new(zv(), 0.0);
        let mut t = 0.0;
        for k in 0..100_000 {
            line.record(t, (k % 7) as f64, 0.0);
            t += 0.01;
        }
        assert!(
            line.history.len() <= 144,
            "{} pieces kept",
            line.history.len()
        );
        // And the output still uses the right piece: u(t - sqrt2) at t = 1000.
        let s = t - std::f64::consts::SQRT_2;
        let k = (s / 0.01).floor() as usize;
        let expected = 0.5 * 5.0 + 0.5 * (k % 7) as f64;
        assert!((line.output(t, 5.0) - expected).abs() < 1e-12);
    }
}

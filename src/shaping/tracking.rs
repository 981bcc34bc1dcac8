//! A shaper whose delays follow a mode of changing frequency (a crane that hoists).
//!
//! Impulse k of a design for the frequency `f_d` sits at `t_k`, that is at the phase
//! `p_k = f_d t_k` cycles of the mode. The tracking shaper delays it by `tau_k(t)` such
//! that the mode's phase over the delay is the same, whatever the frequency did meanwhile:
//!
//! ```text
//! integral from t - tau_k(t) to t of f(s) ds = p_k
//! ```
//!
//! so every impulse stays matched to the pendulum's phase. Two forms of the output:
//! - plain, `y(t) = sum_k A_k u(t - tau_k)`: a settled input gives the same settled output
//!   (use it on positions and velocities);
//! - Jacobian-weighted, `y(t) = sum_k A_k (1 - tau_k'(t)) u(t - tau_k)`: the integral of
//!   the output equals the integral of the input (use it on accelerations: the velocity
//!   change is kept, and it equals the plain form applied to the velocity).
//!
//! Differentiating the phase condition gives `1 - tau_k' = f(t) / f(t - tau_k)`.

use std::fmt;

use super::history::{InputHistory, SearchHints};
use super::impulses::ImpulseSequence;
use super::phase_clock::{Lagged, PhaseClock};
use crate::validation::{check, RangeError};

/// How the delayed inputs are weighted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// `y = sum A_k u(t - tau_k)`: preserves the final value of a settled signal.
    Plain,
    /// `y = sum A_k (1 - tau_k') u(t - tau_k)`: preserves the integral of the signal.
    Jacobian,
}

/// A refused tracking parameter or frequency.
#[derive(Debug, Clone, PartialEq)]
pub enum TrackingError {
    /// `f_n_min` out of range.
    Range(RangeError),
    /// The tracked frequency `f_n_in` is not finite or below `f_n_min`.
    Frequency {
        /// The frequency given \[Hz\].
        value: f64,
        /// The lowest frequency allowed, `f_n_min` \[Hz\].
        min: f64,
    },
}

impl fmt::Display for TrackingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrackingError::Range(e) => e.fmt(f),
            TrackingError::Frequency { value, min } => write!(
                f,
                "f_n_in = {value} Hz is not allowed: the allowed range is [f_n_min, inf) = \
                 [{min}, inf); the shaper keeps input history for its delays down to f_n_min \
                 (set f_n_min lower to track lower frequencies)"
            ),
        }
    }
}

impl From<RangeError> for TrackingError {
    fn from(e: RangeError) -> Self {
        TrackingError::Range(e)
    }
}

const F_N_MIN_ALLOWED: &str =
    "(0, inf), and large enough that the longest delay, the shaper's phase span over f_n_min, is finite";

/// A shaper with delays that follow the integrated phase of a changing frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingShaper {
    amplitudes: Vec<f64>,
    /// `p_k = f_d t_k` \[cycles\], ascending from 0.
    phases: Vec<f64>,
    form: Form,
    min_frequency: f64,
    clock: PhaseClock,
    /// Where each impulse's last search ended, per signal (up to [`HINTED_SIGNALS`]).
    hints: SearchHints,
}

/// Signals per shaper whose searches keep a hint (the two axes of a crane); more are
/// searched by bisection.
const HINTED_SIGNALS: usize = 2;

impl TrackingShaper {
    /// Track `shaper`, designed for `design_frequency` (Hz), from time `start` on, where the
    /// frequency has been `frequency` so far; frequencies below `min_frequency` are refused.
    pub fn new(
        shaper: &ImpulseSequence,
        design_frequency: f64,
        form: Form,
        min_frequency: f64,
        start: f64,
        frequency: f64,
    ) -> Result<Self, TrackingError> {
        let phases: Vec<f64> = shaper.times.iter().map(|t| t * design_frequency).collect();
        let span = phases.last().copied().unwrap_or(0.0);
        check("f_n_min", min_frequency, F_N_MIN_ALLOWED, |f| {
            f > 0.0 && (span / f).is_finite()
        })?;
        check_frequency(frequency, min_frequency)?;
        Ok(Self {
            amplitudes: shaper.amplitudes.clone(),
            hints: SearchHints::new(phases.len() * HINTED_SIGNALS),
            phases,
            form,
            min_frequency,
            clock: PhaseClock::new(start, frequency),
        })
    }

    /// The longest delay there can be: the shaper's phase span at the lowest frequency \[s\].
    pub fn horizon(&self) -> f64 {
        self.phases.last().copied().unwrap_or(0.0) / self.min_frequency
    }

    /// The phase clock (for saving the state).
    pub fn clock(&self) -> &PhaseClock {
        &self.clock
    }

    /// Replace the phase clock (for restoring a saved state).
    pub fn set_clock(&mut self, clock: PhaseClock) {
        self.clock = clock;
    }

    /// Move on by `h` seconds while the frequency goes linearly to `frequency`, which it
    /// reaches at the end of the step. A frequency below the minimum (or not finite) is
    /// refused and nothing changes.
    pub fn advance(&mut self, h: f64, frequency: f64) -> Result<(), TrackingError> {
        check_frequency(frequency, self.min_frequency)?;
        let horizon = self.horizon();
        self.clock.advance(h, frequency, horizon);
        Ok(())
    }

    /// The shaped signal now, from the input's `history` and its `current` value.
    pub fn output(&self, history: &InputHistory, current: f64) -> f64 {
        self.outputs([history], [current])[0]
    }

    /// [`output`](Self::output) for several signals shaped alike (the axes of a crane):
    /// each impulse's delay and weight are found once for all of them.
    pub fn outputs<const N: usize>(
        &self,
        histories: [&InputHistory; N],
        current: [f64; N],
    ) -> [f64; N] {
        let undelayed = self.undelayed_amplitude();
        let mut y = current.map(|u| undelayed * u);
        let frequency_now = self.clock.frequency();
        for (k, a, lagged) in self.delayed() {
            let weight = match self.form {
                Form::Plain => 1.0,
                Form::Jacobian => frequency_now / lagged.frequency,
            };
            for (j, (y, history)) in y.iter_mut().zip(histories).enumerate() {
                *y += a * weight * self.hints.value_at(stream(k, j), history, lagged.time);
            }
        }
        y
    }

    /// The rate of change of [`outputs`](Self::outputs) now, in the plain form, with the
    /// inputs' current `slopes`: `sum_k A_k u'(t - tau_k) (1 - tau_k')`, where
    /// `1 - tau_k' = f(t) / f(t - tau_k)` needs only the frequencies so far. `None` in the
    /// Jacobian form: its weights `f(t) / f(t - tau_k)` change at the rate of the
    /// frequency over the coming step, which the shaper learns only when the step is taken.
    pub fn output_rates<const N: usize>(
        &self,
        histories: [&InputHistory; N],
        slopes: [f64; N],
    ) -> Option<[f64; N]> {
        if self.form == Form::Jacobian {
            return None;
        }
        let undelayed = self.undelayed_amplitude();
        let mut rates = slopes.map(|slope| undelayed * slope);
        let frequency_now = self.clock.frequency();
        for (_, a, lagged) in self.delayed() {
            let compression = frequency_now / lagged.frequency;
            for (rate, history) in rates.iter_mut().zip(histories) {
                *rate += a * compression * history.slope_at(lagged.time);
            }
        }
        Some(rates)
    }

    /// How fast the changing delays lose the second integral of each signal, now: in the
    /// Jacobian form on an acceleration, the travel the carts will end short by grows at
    /// `-sum_k A_k U(t - tau_k) tau_k'`, with `U` the integral of the input (the velocity)
    /// and `tau_k' = 1 - f(t) / f(t - tau_k)`. (The shaped velocity is
    /// `sum_k A_k U(t - tau_k)`; integrating it over t instead of over `t - tau_k` gives
    /// the travel, and the two differ by exactly this rate's integral.) Zero in the plain
    /// form, which keeps no integral.
    pub fn shortfall_rates<const N: usize>(&self, histories: [&InputHistory; N]) -> [f64; N] {
        let mut rates = [0.0; N];
        if self.form == Form::Plain {
            return rates;
        }
        let frequency_now = self.clock.frequency();
        for (k, a, lagged) in self.delayed() {
            let tau_rate = 1.0 - frequency_now / lagged.frequency;
            for (j, (rate, history)) in rates.iter_mut().zip(histories).enumerate() {
                *rate -= a * tau_rate * self.hints.integral_at(stream(k, j), history, lagged.time);
            }
        }
        rates
    }

    /// The amplitude of the impulses without delay (phase 0: the first).
    fn undelayed_amplitude(&self) -> f64 {
        self.amplitudes
            .iter()
            .zip(&self.phases)
            .filter(|(_, &p)| p == 0.0)
            .map(|(&a, _)| a)
            .sum()
    }

    /// The delayed impulses now: their index, amplitude, and the instant their delay
    /// reaches back to (with the frequency there).
    fn delayed(&self) -> impl Iterator<Item = (usize, f64, Lagged)> + '_ {
        self.amplitudes
            .iter()
            .zip(&self.phases)
            .enumerate()
            .filter(|(_, (_, &phase))| phase != 0.0)
            .map(|(k, (&a, &phase))| (k, a, self.clock.lagged(phase)))
    }
}

/// The search-hint stream of impulse `k` on signal `j` (none beyond [`HINTED_SIGNALS`]).
fn stream(k: usize, j: usize) -> usize {
    if j < HINTED_SIGNALS {
        k * HINTED_SIGNALS + j
    } else {
        usize::MAX
    }
}

fn check_frequency(value: f64, min: f64) -> Result<(), TrackingError> {
    if value.is_finite() && value >= min {
        Ok(())
    } else {
        Err(TrackingError::Frequency { value, min })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;
    use crate::shaping::design::{design, ShaperKind};
    use crate::shaping::DelayLine;

    const F_N: f64 = 0.3153;
    const F_MIN: f64 = 0.05;

    fn zvd() -> ImpulseSequence {
        design(ShaperKind::Zvd, F_N, 0.0, 0.05).unwrap()
    }

    fn tracking(form: Form, frequency: f64) -> TrackingShaper {
        TrackingShaper::new(&zvd(), F_N, form, F_MIN, 0.0, frequency).unwrap()
    }

    /// The frequency of a rope shortened from 2.5 m to 1.9 m between t = 5 s and 8 s.
    fn hoisting_frequency(t: f64) -> f64 {
        let l = 2.5 - 0.2 * (t - 5.0).clamp(0.0, 3.0);
        (9.81 / l).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// An acceleration pulse of 0.1 m/s^2 from 4 s to 7 s, given with slopes (ramps of
    /// 0.5 s at both ends) so that it is continuous.
    fn pulse(t: f64) -> (f64, f64) {
        let rise = ((t - 4.0) / 0.5).clamp(0.0, 1.0);
        let fall = ((7.5 - t) / 0.5).clamp(0.0, 1.0);
        let slope = if (4.0..4.5).contains(&t) {
            0.2
        } else if (7.0..7.5).contains(&t) {
            -0.2
        } else {
            0.0
        };
        (0.1 * rise.min(fall), slope)
    }

    /// Run `shaper` on `pulse` with `frequency(t)` in steps of `h` until `t_end`; the
    /// outputs at every communication point.
    fn run(
        mut shaper: TrackingShaper,
        frequency: impl Fn(f64) -> f64,
        h: f64,
        t_end: f64,
    ) -> Vec<(f64, f64)> {
        let mut history = InputHistory::new(0.0);
        let mut out = Vec::new();
        let steps = (t_end / h).round() as usize;
        for k in 0..steps {
            let t = k as f64 * h;
            let (u, slope) = pulse(t);
            out.push((t, shaper.output(&history, u)));
            history.record(t, u, slope, shaper.horizon());
            shaper.advance(h, frequency(t + h)).unwrap();
        }
        out
    }

    #[test]
    fn the_plain_output_rate_is_the_slope_of_the_output_while_the_frequency_changes() {
        // At every 0.05 s of a run through the pulse while the rope shortens (5 .. 8 s),
        // a step of 1e-6 s from that point: (y(t + dt) - y(t)) / dt against the rate,
        // which needs only the frequencies so far (its error is O(dt), the input's and
        // the frequency's curvature times dt: below 1e-6 here). The Jacobian form has none.
        let h = 0.05;
        let mut shaper = tracking(Form::Plain, hoisting_frequency(0.0));
        let mut history = InputHistory::new(0.0);
        let mut checked = 0;
        for k in 0..240 {
            let t = k as f64 * h;
            let (u, slope) = pulse(t);
            let rate = shaper.output_rates([&history], [slope]).unwrap()[0];
            history.record(t, u, slope, shaper.horizon());
            let (mut ahead, mut history_ahead) = (shaper.clone(), history.clone());
            let dt = 1e-6;
            let y = shaper.output(&history, u);
            ahead.advance(dt, hoisting_frequency(t + dt)).unwrap();
            let (u_ahead, slope_ahead) = pulse(t + dt);
            history_ahead.record(t + dt, u_ahead, slope_ahead, shaper.horizon());
            let difference = (ahead.output(&history_ahead, u_ahead) - y) / dt;
            assert!(
                (difference - rate).abs() < 1e-6,
                "t = {t}: {difference} against {rate}"
            );
            checked += usize::from(rate.abs() > 1e-3);
            shaper.advance(h, hoisting_frequency(t + h)).unwrap();
        }
        assert!(checked >= 40, "the rate was exercised: {checked}");
        let jacobian = tracking(Form::Jacobian, F_N);
        assert!(jacobian
            .output_rates([&InputHistory::new(0.0)], [0.0])
            .is_none());
    }

    #[test]
    fn the_shortfall_is_the_travel_lost_to_the_changing_delays() {
        // The pulse (0.1 m/s^2 from 4 s to 7.5 s: 0.3 m/s after it) shaped by ZVD in the
        // Jacobian form while the frequency rises from 0.3 Hz to 0.36 Hz over 12 .. 15 s,
        // when every delayed impulse already sees the settled velocity. The delays
        // p_k / f shrink by p_k (1/0.3 - 1/0.36) with p = (0, 1/2, 1) cycles and A = (1/4,
        // 1/2, 1/4): the travel lost is 0.3 * 0.5 * (1/0.3 - 1/0.36) = 0.08333 m. The
        // integrated shortfall rate agrees with that closed form and with the difference
        // of the input's and the output's double integrals (trapezoid rule at 1 ms on
        // continuous signals), to 1e-6 m, less the lag of a move still under way:
        // v sum_k A_k tau_k = 0.3 * 0.5 / 0.36 (the lag a move that stops makes up).
        let frequency = |t: f64| 0.3 + 0.06 * ((t - 12.0) / 3.0).clamp(0.0, 1.0);
        let mut shaper = tracking(Form::Jacobian, 0.3);
        let mut history = InputHistory::new(0.0);
        let h = 1e-3;
        let (mut lost, mut v, mut x, mut v_y, mut x_y) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let (mut u_prev, mut y_prev) = (0.0, 0.0);
        for k in 0..30_000 {
            let t = f64::from(k) * h;
            let (u, slope) = pulse(t);
            let y = shaper.output(&history, u);
            if k > 0 {
                let (dv, dv_y) = (0.5 * h * (u + u_prev), 0.5 * h * (y + y_prev));
                x += h * (v + 0.5 * dv);
                x_y += h * (v_y + 0.5 * dv_y);
                v += dv;
                v_y += dv_y;
            }
            (u_prev, y_prev) = (u, y);
            history.record(t, u, slope, shaper.horizon());
            shaper.advance(h, frequency(t + h)).unwrap();
            lost += shaper.shortfall_rates([&history])[0] * h;
        }
        let closed_form = 0.3 * 0.5 * (1.0 / 0.3 - 1.0 / 0.36);
        assert!((lost - closed_form).abs() < 1e-6, "{lost} vs {closed_form}");
        let lag = 0.3 * 0.5 / 0.36;
        assert!(
            ((x - x_y) - lag - lost).abs() < 1e-6,
            "{} vs {lost}",
            x - x_y - lag
        );
        assert!((v - v_y).abs() < 1e-9, "the velocity is kept");
        // The plain form reports none.
        assert_eq!(
            tracking(Form::Plain, 0.3).shortfall_rates([&history]),
            [0.0]
        );
    }

    #[test]
    fn a_constant_frequency_gives_the_fixed_shaper() {
        // f(t) = f_n throughout: tau_k = t_k, both forms equal the fixed ZVD delay line.
        for form in [Form::Plain, Form::Jacobian] {
            let mut shaper = tracking(form, F_N);
            let mut fixed = DelayLine::new(zvd(), 0.0);
            let mut history = InputHistory::new(0.0);
            for k in 0..2000 {
                let t = f64::from(k) * 0.01;
                let (u, slope) = pulse(t);
                let expected = fixed.output(t, u);
                let y = shaper.output(&history, u);
                assert!((y - expected).abs() < 1e-12, "t = {t}: {y} vs {expected}");
                fixed.record(t, u, slope);
                history.record(t, u, slope, shaper.horizon());
                shaper.advance(0.01, F_N).unwrap();
            }
        }
    }

    #[test]
    fn the_jacobian_form_preserves_the_integral_and_the_plain_form_the_settled_value() {
        // The pulse's integral is 0.1 * 3 = 0.3 m/s (ramps included). With the frequency
        // rising 9 % during the pulse (rope 2.5 m -> 2.1 m), the Jacobian form's output
        // integrates to 0.3 up to the trapezoid rule's error at h = 1 ms on a continuous
        // output; the plain form's integral is off by a few per cent of it.
        let integral = |out: &[(f64, f64)]| {
            out.windows(2)
                .map(|w| 0.5 * (w[1].0 - w[0].0) * (w[0].1 + w[1].1))
                .sum::<f64>()
        };
        let jacobian = run(
            tracking(Form::Jacobian, hoisting_frequency(0.0)),
            hoisting_frequency,
            1e-3,
            20.0,
        );
        let plain = run(
            tracking(Form::Plain, hoisting_frequency(0.0)),
            hoisting_frequency,
            1e-3,
            20.0,
        );
        let (i_jacobian, i_plain) = (integral(&jacobian), integral(&plain));
        assert!((i_jacobian - 0.3).abs() < 1e-6, "{i_jacobian}");
        assert!((i_plain - 0.3).abs() > 1e-3, "{i_plain}");
        // Both settle back to zero after the pulse and the last delay.
        for out in [&jacobian, &plain] {
            assert!(out.last().unwrap().1.abs() < 1e-15);
        }
    }

    #[test]
    fn the_jacobian_form_on_an_acceleration_is_the_plain_form_on_the_velocity() {
        // d/dt sum A_k v(s_k) = sum A_k a(s_k) s_k' and s_k' = 1 - tau_k': the Jacobian-shaped
        // pulse equals the time derivative of the plain-shaped velocity v = integral of the
        // pulse. v is given exactly on each 1 ms step by its value and slope (a line through
        // a quadratic, so a 2.5e-8 local error at the ramps); the central difference of the
        // plain output over two steps is then compared with the Jacobian output.
        let h = 1e-3;
        let velocity = |t: f64| {
            // The integral of `pulse`, piecewise: ramps of 0.2 m/s^3, plateau 0.1 m/s^2.
            let ramp = |x: f64| 0.1 * x.clamp(0.0, 0.5).powi(2) + 0.1 * (x - 0.5).max(0.0);
            ramp(t - 4.0) - ramp(t - 7.0)
        };
        let mut jacobian = tracking(Form::Jacobian, hoisting_frequency(0.0));
        let mut plain = tracking(Form::Plain, hoisting_frequency(0.0));
        let (mut a_history, mut v_history) = (InputHistory::new(0.0), InputHistory::new(0.0));
        let mut shaped_v = Vec::new();
        let mut shaped_a = Vec::new();
        for k in 0..14_000 {
            let t = f64::from(k) * h;
            let (a, a_slope) = pulse(t);
            let v = velocity(t);
            shaped_a.push(jacobian.output(&a_history, a));
            shaped_v.push(plain.output(&v_history, v));
            a_history.record(t, a, a_slope, jacobian.horizon());
            v_history.record(t, v, a, plain.horizon());
            jacobian.advance(h, hoisting_frequency(t + h)).unwrap();
            plain.advance(h, hoisting_frequency(t + h)).unwrap();
        }
        let worst = (1..shaped_v.len() - 1)
            .map(|k| ((shaped_v[k + 1] - shaped_v[k - 1]) / (2.0 * h) - shaped_a[k]).abs())
            .fold(0.0, f64::max);
        // The pulse is 0.1 m/s^2; its corners (slope jumps of 0.2 m/s^3) give central
        // differences off by up to 0.2 h / 4 = 5e-5 there.
        assert!(worst < 1e-4, "worst difference {worst}");
    }

    #[test]
    fn the_delays_hold_the_phase_of_each_impulse() {
        // With the frequency changing, impulse k's input time s_k satisfies
        // integral_{s_k}^{t} f = p_k, checked by quadrature of the piecewise-linear f.
        let mut shaper = tracking(Form::Plain, hoisting_frequency(0.0));
        let h = 0.01;
        let mut f_at = vec![(0.0, hoisting_frequency(0.0))];
        for k in 1..=800 {
            let t = f64::from(k) * h;
            shaper.advance(h, hoisting_frequency(t)).unwrap();
            f_at.push((t, hoisting_frequency(t)));
        }
        let phase_between = |a: f64, b: f64| {
            // f is linear between the samples: integrate exactly with fine trapezoids.
            let n = 200_000;
            (0..n)
                .map(|i| {
                    let s = a + (b - a) * (f64::from(i) + 0.5) / f64::from(n);
                    let k = ((s / h).floor() as usize).min(f_at.len() - 2);
                    let (t0, f0) = f_at[k];
                    let (t1, f1) = f_at[k + 1];
                    f0 + (f1 - f0) * (s - t0) / (t1 - t0)
                })
                .sum::<f64>()
                * (b - a)
                / f64::from(n)
        };
        let now = shaper.clock().now();
        for &phase in &shaper.phases[1..] {
            let s = shaper.clock().lagged(phase).time;
            assert!(
                (phase_between(s, now) - phase).abs() < 1e-8,
                "phase {phase}"
            );
            // And the delay differs from the fixed design's (the rope is shorter now).
            assert!(now - s < phase / F_N - 0.05);
        }
    }

    #[test]
    fn the_output_is_continuous_when_the_frequency_changes() {
        // A constant input of 1 and a frequency that jumps 20 % at t = 3 s: the plain
        // output stays exactly 1, and the Jacobian-weighted output moves by at most
        // h * max|f'| / f per step, not by a jump (the frequency is reached over one step).
        let jump = |t: f64| if t < 3.0 { F_N } else { 1.2 * F_N };
        for form in [Form::Plain, Form::Jacobian] {
            let mut shaper = tracking(form, F_N);
            let mut history = InputHistory::new(1.0);
            let mut previous = 1.0;
            for k in 0..1000 {
                let t = f64::from(k) * 0.01;
                let y = shaper.output(&history, 1.0);
                if form == Form::Plain {
                    assert!((y - 1.0).abs() < 1e-15);
                }
                // The largest change: all weights but the first move with f_now/f_then,
                // by at most 20 % over the one step where f ramps.
                assert!((y - previous).abs() <= 0.2 + 1e-12, "t = {t}");
                previous = y;
                history.record(t, 1.0, 0.0, shaper.horizon());
                shaper.advance(0.01, jump(t + 0.01)).unwrap();
            }
        }
    }

    #[test]
    fn frequencies_below_the_minimum_are_refused_and_nothing_changes() {
        let mut shaper = tracking(Form::Plain, F_N);
        let before = shaper.clone();
        for f in [0.04, 0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = shaper.advance(0.01, f).unwrap_err();
            assert!(err.to_string().contains("f_n_in"), "{err}");
            assert!(err.to_string().contains("[0.05, inf)"), "{err}");
            assert_eq!(shaper, before);
        }
        let err = TrackingShaper::new(&zvd(), F_N, Form::Plain, F_MIN, 0.0, 0.01).unwrap_err();
        assert!(matches!(err, TrackingError::Frequency { value, .. } if value == 0.01));
        for f_min in [0.0, -0.1, f64::NAN, 1e-310] {
            let err = TrackingShaper::new(&zvd(), F_N, Form::Plain, f_min, 0.0, F_N).unwrap_err();
            assert!(err.to_string().contains("f_n_min"), "{err}");
        }
    }

    #[test]
    fn memory_is_bounded_for_the_lowest_frequency() {
        // ZVD spans one period, p_N = 1 cycle: at f_n_min = 0.05 Hz the horizon is 20 s,
        // at steps of 0.01 s at most 2002 pieces and segments whatever the frequency does.
        let mut shaper = tracking(Form::Jacobian, F_N);
        assert!((shaper.horizon() - 1.0 / F_MIN).abs() < 1e-12);
        let mut history = InputHistory::new(0.0);
        for k in 0..50_000 {
            let t = f64::from(k) * 0.01;
            history.record(t, f64::from(k % 5), 0.0, shaper.horizon());
            let f = F_MIN + 0.5 * (1.0 + math::sin(0.1 * t));
            shaper.advance(0.01, f).unwrap();
        }
        assert!(history.len() <= 2002, "{}", history.len());
        assert!(shaper.clock().len() <= 2002, "{}", shaper.clock().len());
    }
}

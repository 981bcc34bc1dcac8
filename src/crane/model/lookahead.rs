//! Steps past the communication point while the inputs stay the same.
//!
//! With every input held (no slopes) and the rope at rest, the right-hand side is the
//! same on both sides of a communication point. Once a step has seen the inputs it saw
//! on the step before, the crane's adaptive solver (Dormand-Prince 5(4) for both, at their
//! tolerances: it has the dense output) no longer cuts its last step short to land on the
//! communication point: it takes the step it would have taken, reads the state at the
//! point from the step's dense output, and keeps the step. The next communication points
//! that fall inside it cost no evaluation; past it the run goes on from its end, first
//! same as last. In a swing with constant inputs this takes the crane's own step (20 to
//! 30 ms for the PD drive, about 50 ms for the kinematic one, at the default tolerances
//! and a swing of 0.01 to 0.05 rad) instead of the communication step,
//! at the accuracy the tolerances ask for. As soon as an input changes, the step ahead is
//! dropped and the crane lands on every communication point again, as before.

use super::{two_mode_of, Crane, RIGGING_STATE_LEN};
use crate::crane::drive::{DriveInputs, InputValues};
use crate::crane::error::CraneError;
use crate::crane::rigging::TwoModeState;
use crate::crane::rope::Rope;
use crate::crane::state::State;
use crate::ode::{DenseStep, DormandPrince, OdeError};

/// The longest step ahead, in communication steps.
const MAX_STEPS_AHEAD: f64 = 100.0;
/// Values of the held inputs in the state vector: a flag (1 for held inputs) and the
/// seven input values.
pub(super) const HELD_VALUES: usize = 8;

/// The integrator's step ahead of the crane's time, for the plant being integrated.
// One lives in each crane and is replaced every few steps: boxing the larger variant would
// allocate where the size costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum StepAhead {
    Pendulum(DenseStep<8>),
    TwoMode(DenseStep<12>),
}

impl StepAhead {
    /// Whether `t` lies in the step.
    fn covers(&self, t: f64) -> bool {
        match self {
            Self::Pendulum(d) => d.covers(t),
            Self::TwoMode(d) => d.covers(t),
        }
    }

    /// Whether the step holds `saved`: its time inside the step, its state the step's
    /// dense output there bit for bit (as [`Crane::advance`] leaves them).
    fn holds(&self, saved: &Saved) -> bool {
        match self {
            Self::Pendulum(d) => d.covers(saved.time) && d.at(saved.time) == saved.state,
            Self::TwoMode(d) => {
                d.covers(saved.time) && d.at(saved.time) == two_mode_of(&saved.state, &saved.swing)
            }
        }
    }
}

/// The time, state and swing of a saved state vector.
pub(super) struct Saved {
    /// The crane's time \[s\].
    pub time: f64,
    /// The rope's state `[x, y, theta_x, theta_y, rates]`.
    pub state: State,
    /// The rigging's `[phi_x, phi_y, phi_x', phi_y']`.
    pub swing: [f64; RIGGING_STATE_LEN],
}

/// The input values of `inputs` where the right-hand side stays the same over time: held
/// (every slope 0) and the rope at rest (`l_dot = 0`).
pub(super) fn steady(inputs: &DriveInputs) -> Option<InputValues> {
    let unmoving = inputs.slope == InputValues::default() && inputs.value.l_dot == 0.0;
    unmoving.then_some(inputs.value)
}

impl Crane {
    /// Advance over `h` by stepping past the end, where the inputs qualify: steady, the
    /// same as on the step before, and the integrator adaptive. `Ok(false)` where
    /// they do not; on error nothing changes.
    pub(super) fn advance_ahead(&mut self, h: f64, inputs: &DriveInputs) -> Result<bool, OdeError> {
        let (Some(dp), Some(held)) = (self.integrator.stepping_past(), steady(inputs)) else {
            return Ok(false);
        };
        if self.held != Some(held) {
            return Ok(false);
        }
        let t_end = self.time + h;
        // A point inside the step ahead is read from it; past it, the run goes on.
        if !self.ahead.as_ref().is_some_and(|a| a.covers(t_end)) {
            let (ahead, evaluations) = self.step_past(dp, &held, t_end, MAX_STEPS_AHEAD * h)?;
            self.ahead = Some(ahead);
            self.rhs_evaluations += evaluations;
        }
        match &self.ahead {
            Some(StepAhead::Pendulum(d)) => {
                self.state = d.at(t_end);
                let s = &self.state;
                self.swing = [s[2], s[3], s[6], s[7]];
                self.step = d.next_step();
            }
            Some(StepAhead::TwoMode(d)) => {
                let (state, next_step) = (d.at(t_end), d.next_step());
                self.set_two_mode_state(&state);
                self.step = next_step;
            }
            None => {}
        }
        self.time = t_end;
        Ok(true)
    }

    /// The step that covers `t_end` under the `held` inputs, continuing the step ahead
    /// where there is one, else from the current state, and the evaluations it took.
    fn step_past(
        &self,
        dp: DormandPrince,
        held: &InputValues,
        t_end: f64,
        h_max: f64,
    ) -> Result<(StepAhead, u64), OdeError> {
        let rope = Rope::fixed(self.rope);
        let step = Some(self.step).filter(|s| *s > 0.0);
        Ok(match self.rigging {
            None => {
                let rhs = |_: f64, s: &State| self.derivative(&rope, s, held);
                let (dense, n) = match &self.ahead {
                    Some(StepAhead::Pendulum(d)) => dp.continue_past(rhs, d, t_end, h_max)?,
                    _ => dp.integrate_past(rhs, self.time, &self.state, t_end, step, h_max)?,
                };
                (StepAhead::Pendulum(dense), n)
            }
            Some(rigging) => {
                let rhs =
                    |_: f64, s: &TwoModeState| self.two_mode_derivative(&rigging, &rope, s, held);
                let start = self.two_mode_state();
                let (dense, n) = match &self.ahead {
                    Some(StepAhead::TwoMode(d)) => dp.continue_past(rhs, d, t_end, h_max)?,
                    _ => dp.integrate_past(rhs, self.time, &start, t_end, step, h_max)?,
                };
                (StepAhead::TwoMode(dense), n)
            }
        })
    }

    /// Drop the held inputs and the step ahead: the state was set from outside.
    pub(super) fn forget_lookahead(&mut self) {
        self.held = None;
        self.ahead = None;
    }

    /// Append the held inputs (flag and values) and the step ahead, if any, to a state
    /// vector.
    pub(super) fn save_lookahead(&self, out: &mut Vec<f64>) {
        let held = self.held.unwrap_or_default();
        out.extend_from_slice(&[
            f64::from(u8::from(self.held.is_some())),
            held.x_ref,
            held.y_ref,
            held.f_x,
            held.f_y,
            held.a_x,
            held.a_y,
            held.l_dot,
        ]);
        match &self.ahead {
            Some(StepAhead::Pendulum(d)) => d.to_values(out),
            Some(StepAhead::TwoMode(d)) => d.to_values(out),
            None => {}
        }
    }

    /// The length of the step ahead's values in a state vector of this crane.
    pub(super) fn step_ahead_len(&self) -> usize {
        match self.rigging {
            None => DenseStep::<8>::VALUES,
            Some(_) => DenseStep::<12>::VALUES,
        }
    }

    /// The held inputs and the step ahead of [`save_lookahead`](Self::save_lookahead)'s
    /// `values`, which start at position `offset` of the state vector whose time and state
    /// are `saved`; the position of a value that cannot be part of them is the error.
    /// Held inputs must be steady (`l_dot = 0`), and a step ahead must hold `saved`.
    pub(super) fn read_lookahead(
        &self,
        values: &[f64],
        offset: usize,
        saved: &Saved,
    ) -> Result<(Option<InputValues>, Option<StepAhead>), CraneError> {
        let refused = |i: usize| CraneError::StateValue {
            index: offset + i,
            value: values[i],
        };
        let [flag, x_ref, y_ref, f_x, f_y, a_x, a_y, l_dot] = values[..HELD_VALUES] else {
            unreachable!("the length was checked")
        };
        let held = if flag == 0.0 {
            None
        } else if flag == 1.0 {
            Some(InputValues {
                x_ref,
                y_ref,
                f_x,
                f_y,
                a_x,
                a_y,
                l_dot,
            })
        } else {
            return Err(refused(0));
        };
        if held.is_some() && l_dot != 0.0 {
            return Err(refused(HELD_VALUES - 1));
        }
        let rest = &values[HELD_VALUES..];
        if rest.is_empty() {
            return Ok((held, None));
        }
        // A step ahead goes with held inputs only.
        if held.is_none() {
            return Err(refused(0));
        }
        let ahead = match self.rigging {
            None => DenseStep::from_values(rest).map(StepAhead::Pendulum),
            Some(_) => DenseStep::from_values(rest).map(StepAhead::TwoMode),
        };
        match ahead {
            Some(a) if a.holds(saved) => Ok((held, Some(a))),
            // A step that is not the saved state's: its start time is refused.
            Some(_) => Err(refused(HELD_VALUES)),
            // Every value is finite (checked with the whole vector): the step's length or
            // its proposed successor is not positive.
            None => Err(refused(HELD_VALUES + if rest[1] > 0.0 { 2 } else { 1 })),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::model::{RIGGING_STATE_LEN, STATE_VECTOR_LEN};
    use crate::crane::rigging::Rigging;
    use crate::crane::{CraneParams, DriveMode, Solver};

    const H: f64 = 0.01;

    fn swinging(mode: DriveMode, solver: Solver, rigging: Option<Rigging>) -> Crane {
        let p = CraneParams {
            theta_x_0: 0.05,
            theta_y_0: -0.03,
            ..CraneParams::default()
        };
        let c = Crane::new(p, mode, solver, 0.0).unwrap();
        match rigging {
            Some(r) => c.with_rigging(r).unwrap(),
            None => c,
        }
    }

    /// Inputs that hold the carts where they are (`x_ref = y_ref = 0`) while the payload
    /// swings; with `toggle`, `f_x` (which position and kinematic mode do not read)
    /// changes every step, so the inputs are never the same twice: the same motion,
    /// landing on every communication point.
    fn inputs(k: usize, toggle: bool) -> DriveInputs {
        DriveInputs::held(InputValues {
            f_x: if toggle { k as f64 } else { 0.0 },
            ..InputValues::default()
        })
    }

    #[test]
    fn held_inputs_step_past_the_points_within_the_tolerance_and_with_fewer_evaluations() {
        let (rtol, atol) = (1e-8, 1e-10);
        let solvers = [
            Solver::DormandPrince { rtol, atol },
            Solver::Dop853 { rtol, atol },
        ];
        let riggings = [None, Some(Rigging::new(700.0, 1.0).unwrap())];
        for (solver, rigging) in solvers.into_iter().flat_map(|s| riggings.map(|r| (s, r))) {
            let mut ahead = swinging(DriveMode::Position, solver, rigging);
            let mut landing = ahead.clone();
            let mut reference = swinging(
                DriveMode::Position,
                Solver::DormandPrince {
                    rtol: 1e-12,
                    atol: 1e-14,
                },
                rigging,
            );
            let (mut worst_ahead, mut worst_landing) = (0.0f64, 0.0f64);
            for k in 0..3000 {
                ahead.advance(H, &inputs(k, false)).unwrap();
                landing.advance(H, &inputs(k, true)).unwrap();
                reference.advance(H, &inputs(k, true)).unwrap();
                let r = reference.state();
                let error =
                    |c: &Crane| (c.state()[2] - r[2]).abs().max((c.state()[0] - r[0]).abs());
                worst_ahead = worst_ahead.max(error(&ahead));
                worst_landing = worst_landing.max(error(&landing));
            }
            assert!(ahead.ahead.is_some() && landing.ahead.is_none());
            // Over 30 s the steps ahead (Dormand-Prince 5(4) for both solvers) stay within
            // rtol = 1e-8 (rad, m) of a run at 1e-12: measured 1.1e-10 for the pendulum,
            // 5.1e-9 with the rigging (landing every 10 ms, with smaller steps: 3e-12 and
            // 6e-10 for 5(4), 2e-14 and 5e-13 for 8(5,3)).
            assert!(
                worst_ahead < 1e-8,
                "{solver:?} {rigging:?}: {worst_ahead:e} ({worst_landing:e} landing)"
            );
            // Landing costs one step per 10 ms, 7 evaluations with 5(4) (a fresh first
            // stage and six), 12 with 8(5,3); stepping ahead takes the crane's own steps:
            // at this swing 2.3 (5(4)) and 3.9 (8(5,3)) times fewer evaluations for the
            // pendulum, 1.6 and 2.8 with the rigging's faster mode.
            let ratio = landing.rhs_evaluations() as f64 / ahead.rhs_evaluations() as f64;
            assert!(ratio > 1.5, "{solver:?} {rigging:?}: ratio {ratio}");
        }
    }

    #[test]
    fn a_changed_input_drops_the_step_ahead_and_lands_as_from_the_state() {
        let mut c = swinging(DriveMode::Position, Solver::default(), None);
        for k in 0..50 {
            c.advance(H, &inputs(k, false)).unwrap();
        }
        assert!(c.ahead.is_some());
        // The same state without the held inputs and the step ahead.
        let mut fresh = c.clone();
        let mut v = c.state_vector();
        v.truncate(c.state_vector_len());
        v[STATE_VECTOR_LEN + RIGGING_STATE_LEN..].fill(0.0);
        fresh.restore(&v).unwrap();
        let changed = DriveInputs::held(InputValues {
            x_ref: 2.0,
            ..InputValues::default()
        });
        c.advance(H, &changed).unwrap();
        fresh.advance(H, &changed).unwrap();
        assert!(c.ahead.is_none());
        assert_eq!(c.state_vector(), fresh.state_vector());
    }

    #[test]
    fn a_saved_step_ahead_continues_bit_for_bit() {
        for rigging in [None, Some(Rigging::new(700.0, 1.0).unwrap())] {
            let mut c = swinging(DriveMode::Kinematic, Solver::default(), rigging);
            for k in 0..20 {
                c.advance(H, &inputs(k, false)).unwrap();
            }
            let saved = c.state_vector();
            assert_eq!(saved.len(), c.state_vector_len() + c.step_ahead_len());
            // Into a copy that has since landed on other inputs (no step ahead), and into
            // a crane just built.
            let mut copy = c.clone();
            copy.advance(0.37, &inputs(1, true)).unwrap();
            assert!(copy.ahead.is_none());
            copy.restore(&saved).unwrap();
            let mut fresh = swinging(DriveMode::Kinematic, Solver::default(), rigging);
            fresh.restore(&saved).unwrap();
            for k in 0..100 {
                c.advance(H, &inputs(k, false)).unwrap();
                copy.advance(H, &inputs(k, false)).unwrap();
                fresh.advance(H, &inputs(k, false)).unwrap();
            }
            assert!(c.ahead.is_some());
            assert_eq!(copy.state_vector(), c.state_vector());
            assert_eq!(fresh.state_vector(), c.state_vector());
        }
    }

    #[test]
    fn rk4_hoisting_and_slopes_always_land() {
        let hoisting = DriveInputs::held(InputValues {
            l_dot: 0.1,
            ..InputValues::default()
        });
        let mut ramp = DriveInputs::held(InputValues::default());
        ramp.slope.x_ref = 0.1;
        let cases = [
            (Solver::Rk4 { h_int: 1e-3 }, inputs(0, false)),
            (Solver::default(), hoisting),
            (Solver::default(), ramp),
        ];
        for (solver, drive) in cases {
            let mut c = swinging(DriveMode::Position, solver, None);
            for _ in 0..10 {
                c.advance(H, &drive).unwrap();
            }
            assert!(c.ahead.is_none(), "{solver:?} {drive:?}");
            assert_eq!(c.state_vector().len(), c.state_vector_len());
        }
    }
}

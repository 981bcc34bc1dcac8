//! The crane as Model Exchange sees it: one continuous state vector, its derivative from
//! the same right-hand side the crane's own integrators use, and the rope limits as
//! event indicators.

use super::Crane;
use crate::crane::drive::DriveInputs;
use crate::crane::rope::Rope;

/// Length of [`ContinuousState`].
pub const CONTINUOUS_STATES: usize = 13;

/// `[x, y, theta_x, theta_y, x', y', theta_x', theta_y', l_rope, phi_x, phi_y, phi_x',
/// phi_y']`: the carts, the rope angles and their rates, the rope length, and the
/// rigging's angles and rates. Without rigging the last four follow the rope's (their
/// derivatives are the rope's, so from equal starts a solver keeps them equal).
pub type ContinuousState = [f64; CONTINUOUS_STATES];

impl Crane {
    /// The continuous state at the current time.
    pub fn continuous_state(&self) -> ContinuousState {
        let (s, w) = (&self.state, self.rigging_swing());
        [
            s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], self.rope, w[0], w[1], w[2], w[3],
        ]
    }

    /// Take the continuous state `x`.
    pub fn set_continuous_state(&mut self, x: &ContinuousState) {
        self.state.copy_from_slice(&x[..8]);
        self.rope = x[8];
        self.swing.copy_from_slice(&x[9..]);
    }

    /// Move the crane to time `t` (the state is the importer's).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// `d/dt` of the [`continuous_state`](Self::continuous_state) under `inputs` (their
    /// values; the slope of `l_dot` is the rope's acceleration): the right-hand side that
    /// [`advance`](Self::advance) integrates, at the current instant. NaN where the
    /// equations are singular.
    pub fn continuous_derivative(&self, inputs: &DriveInputs) -> ContinuousState {
        let rope = Rope::during_step(self.rope, inputs, 0.0);
        let u = &inputs.value;
        match &self.rigging {
            None => {
                let d = self.derivative(&rope, &self.state, u);
                [
                    d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], rope.rate, d[2], d[3], d[6],
                    d[7],
                ]
            }
            Some(rigging) => {
                let d = self.two_mode_derivative(rigging, &rope, &self.two_mode_state(), u);
                [
                    d[0], d[1], d[2], d[3], d[6], d[7], d[8], d[9], rope.rate, d[4], d[5], d[10],
                    d[11],
                ]
            }
        }
    }

    /// The event indicators `[l_rope - l_min, l_max - l_rope]`: each positive while the
    /// rope is within its limits.
    pub fn rope_limit_margins(&self) -> [f64; 2] {
        [self.rope - self.params.l_min, self.params.l_max - self.rope]
    }
}

#[cfg(test)]
mod tests {
    use crate::crane::drive::{DriveInputs, DriveMode, InputValues};
    use crate::crane::rigging::Rigging;
    use crate::crane::{Crane, CraneParams, Solver};

    fn crane(rigging: Option<Rigging>) -> Crane {
        let p = CraneParams {
            theta_x_0: 0.1,
            theta_y_0: -0.05,
            ..CraneParams::default()
        };
        let c = Crane::new(p, DriveMode::Position, Solver::default(), 0.0).unwrap();
        match rigging {
            Some(r) => c.with_rigging(r).unwrap(),
            None => c,
        }
    }

    fn inputs() -> DriveInputs {
        DriveInputs {
            value: InputValues {
                x_ref: 1.0,
                y_ref: 0.5,
                l_dot: 0.2,
                ..InputValues::default()
            },
            slope: InputValues {
                l_dot: -0.05,
                ..InputValues::default()
            },
        }
    }

    /// The rate of the state the crane's own integrator produces, by Richardson's
    /// difference of a step of `h` and one of `2h` (`(4 (x(h) - x0) - (x(2h) - x0)) / 2h`,
    /// exact to O(h^2)), against the derivative Model Exchange reports.
    fn difference_agrees_with_the_derivative(rigging: Option<Rigging>) {
        // The PD drive's jerk (~2e3 m/s^3) leaves j h^2 / 3 ~ 1e-7 at this step.
        let h = 1e-5;
        let reached = |step: f64| {
            let mut c = crane(rigging);
            c.advance(step, &inputs()).unwrap();
            c.continuous_state()
        };
        let c = crane(rigging);
        let (start, rate) = (c.continuous_state(), c.continuous_derivative(&inputs()));
        let (one, two) = (reached(h), reached(2.0 * h));
        for k in 0..start.len() {
            let difference = (4.0 * (one[k] - start[k]) - (two[k] - start[k])) / (2.0 * h);
            assert!(
                (difference - rate[k]).abs() <= 1e-6 * (1.0 + rate[k].abs()),
                "state {k}: difference {difference}, derivative {}",
                rate[k]
            );
        }
    }

    #[test]
    fn the_derivative_is_the_right_hand_side_the_crane_integrates() {
        difference_agrees_with_the_derivative(None);
        difference_agrees_with_the_derivative(Some(Rigging::new(700.0, 1.5).unwrap()));
    }

    #[test]
    fn the_state_round_trips_and_without_rigging_starts_as_the_rope_angles() {
        let mut c = crane(None);
        let mut x = c.continuous_state();
        assert_eq!(x[9..], [0.1, -0.05, 0.0, 0.0]);
        x[0] = 3.0;
        x[8] = 4.0;
        x[9] = 0.5;
        c.set_continuous_state(&x);
        assert_eq!(c.continuous_state(), x);
        let mut rigged = crane(Some(Rigging::new(700.0, 1.5).unwrap()));
        let mut x = rigged.continuous_state();
        x[11] = 0.3;
        rigged.set_continuous_state(&x);
        assert_eq!(rigged.continuous_state(), x);
    }

    #[test]
    fn the_margins_are_the_distances_to_the_rope_limits() {
        let c = crane(None);
        let p = c.params();
        assert_eq!(c.rope_limit_margins(), [p.l - p.l_min, p.l_max - p.l]);
    }
}

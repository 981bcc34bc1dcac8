//! The crane as Model Exchange sees it: one continuous state vector that the importer's
//! solver sets, and the rope limits as event indicators. The state and its derivative are
//! read back from the outputs ([`Crane::outputs`]: the states, and the accelerations from
//! the right-hand side the crane's own integrators use).

use super::Crane;

/// Length of [`ContinuousState`].
pub const CONTINUOUS_STATES: usize = 13;

/// `[x, y, theta_x, theta_y, x', y', theta_x', theta_y', l_rope, phi_x, phi_y, phi_x',
/// phi_y']`: the carts, the rope angles and their rates, the rope length, and the
/// rigging's angles and rates. Without rigging the last four follow the rope's (their
/// derivatives are the rope's, so from equal starts a solver keeps them equal).
pub type ContinuousState = [f64; CONTINUOUS_STATES];

impl Crane {
    /// Take the continuous state `x`.
    pub fn set_continuous_state(&mut self, x: &ContinuousState) {
        self.forget_lookahead();
        self.state.copy_from_slice(&x[..8]);
        self.rope = x[8];
        self.swing.copy_from_slice(&x[9..]);
    }

    /// Move the crane to time `t` (the state is the importer's).
    pub fn set_time(&mut self, t: f64) {
        self.forget_lookahead();
        self.time = t;
    }

    /// The event indicators `[l_rope - l_min, l_max - l_rope]`: each positive while the
    /// rope is within its limits.
    pub fn rope_limit_margins(&self) -> [f64; 2] {
        [self.rope - self.params.l_min, self.params.l_max - self.rope]
    }
}

#[cfg(test)]
mod tests {
    use crate::crane::drive::{DriveMode, InputValues};
    use crate::crane::rigging::Rigging;
    use crate::crane::{Crane, CraneParams, DriveInputs, Solver};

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

    #[test]
    fn the_state_is_taken_whole_and_without_rigging_the_swing_starts_as_the_rope_angles() {
        let mut c = crane(None);
        assert_eq!(c.rigging_swing(), [0.1, -0.05, 0.0, 0.0]);
        let x: [f64; 13] = std::array::from_fn(|k| 0.01 * k as f64 + 0.5);
        c.set_continuous_state(&x);
        assert_eq!(c.state()[..], x[..8]);
        assert_eq!(c.rope_length(), x[8]);
        assert_eq!(c.rigging_swing()[..], x[9..]);
        let mut rigged = crane(Some(Rigging::new(700.0, 1.5).unwrap()));
        rigged.set_continuous_state(&x);
        assert_eq!(rigged.rigging_swing()[..], x[9..]);
        let outputs = rigged.outputs(&DriveInputs::held(InputValues::default()));
        assert_eq!([outputs.phi_x, outputs.phi_y], [x[9], x[10]]);
    }

    #[test]
    fn the_margins_are_the_distances_to_the_rope_limits() {
        let c = crane(None);
        let p = c.params();
        assert_eq!(c.rope_limit_margins(), [p.l - p.l_min, p.l_max - p.l]);
    }
}

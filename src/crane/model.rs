//! The crane as a simulation object: parameters, drive mode, integrator and state.

use super::drive::{accelerations, DriveInputs, DriveMode, InputValues};
use super::dynamics::EquationsOfMotion;
use super::error::CraneError;
use super::kinematics::momentum;
use super::outputs::Outputs;
use super::params::CraneParams;
use super::rope::Rope;
use super::solver::{Integrator, Solver};
use super::state::State;
use crate::validation::{finite, RangeError};

/// Length of [`Crane::state_vector`]: time, the 8 state values, the carried step size,
/// the rope length.
pub const STATE_VECTOR_LEN: usize = 11;

/// The two-axis overhead crane, advanced one communication step at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct Crane {
    params: CraneParams,
    mode: DriveMode,
    solver: Solver,
    integrator: Integrator,
    state: State,
    /// The rope length \[m\] at `time`; within a step it follows [`Rope::during_step`].
    rope: f64,
    time: f64,
    /// The adaptive integrator's next step size; 0 when there is none yet.
    step: f64,
    rhs_evaluations: u64,
}

impl Crane {
    /// A crane at rest in its initial condition (`x_0`, `y_0`, `theta_x_0`, `theta_y_0`,
    /// zero rates, rope length `l`) at time `start_time`, or the first parameter out of
    /// range.
    pub fn new(
        params: CraneParams,
        mode: DriveMode,
        solver: Solver,
        start_time: f64,
    ) -> Result<Self, RangeError> {
        params.validate()?;
        let integrator = Integrator::new(&solver)?;
        finite("startTime", start_time)?;
        let p = &params;
        Ok(Self {
            state: [p.x_0, p.y_0, p.theta_x_0, p.theta_y_0, 0.0, 0.0, 0.0, 0.0],
            rope: p.l,
            params,
            mode,
            solver,
            integrator,
            time: start_time,
            step: 0.0,
            rhs_evaluations: 0,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &CraneParams {
        &self.params
    }

    /// The drive mode.
    pub fn mode(&self) -> DriveMode {
        self.mode
    }

    /// The integrator settings.
    pub fn solver(&self) -> &Solver {
        &self.solver
    }

    /// The current time \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The state `[x, y, theta_x, theta_y, x', y', theta_x', theta_y']`.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The current rope length `l_rope` \[m\].
    pub fn rope_length(&self) -> f64 {
        self.rope
    }

    /// Right-hand-side evaluations so far (a statistic; not part of the saved state).
    pub fn rhs_evaluations(&self) -> u64 {
        self.rhs_evaluations
    }

    /// Integrate from the current time over `h` with `inputs` (values at the current time
    /// and slopes), the rope paid out at `l_dot`. A step that would take the rope out of
    /// `[l_min, l_max]` at any instant is refused before it starts. On error nothing
    /// changes, so the last good state is kept.
    pub fn advance(&mut self, h: f64, inputs: &DriveInputs) -> Result<(), CraneError> {
        inputs.validate()?;
        let (t0, l0) = (self.time, self.rope);
        self.check_rope_limits(h, inputs)?;
        let rhs = |t: f64, s: &State| {
            let dt = t - t0;
            self.derivative(&Rope::during_step(l0, inputs, dt), s, &inputs.at(dt))
        };
        let step = Some(self.step).filter(|s| *s > 0.0);
        let outcome = self.integrator.integrate(rhs, t0, &self.state, h, step)?;
        self.state = outcome.state;
        self.rope = Rope::during_step(l0, inputs, h).length;
        self.time = t0 + h;
        self.step = outcome.next_step.unwrap_or(0.0);
        self.rhs_evaluations += outcome.rhs_evaluations;
        Ok(())
    }

    /// The outputs at the current time, with the inputs' current values and slopes (the
    /// slope of `l_dot` is the rope's acceleration).
    pub fn outputs(&self, inputs: &DriveInputs) -> Outputs {
        let rope = Rope::during_step(self.rope, inputs, 0.0);
        Outputs::evaluate(&self.params, self.mode, &rope, &self.state, &inputs.value)
    }

    /// The conserved (with zero drive force, also while hoisting) cart momenta
    /// `[M_x x' + m x_p', M_y y' + m y_p']` \[kg m/s\] at the rope speed of `inputs`; see
    /// [`kinematics::momentum`](super::kinematics::momentum).
    pub fn momentum(&self, inputs: &DriveInputs) -> [f64; 2] {
        momentum(
            &self.params,
            &Rope::during_step(self.rope, inputs, 0.0),
            &self.state,
        )
    }

    /// The full dynamic state as `[time, x, y, theta_x, theta_y, x', y', theta_x',
    /// theta_y', step, l_rope]` (`step`: the adaptive integrator's carried step size, 0 for
    /// none); [`restore`](Self::restore) takes it back and continues bit for bit.
    pub fn state_vector(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(STATE_VECTOR_LEN);
        v.push(self.time);
        v.extend_from_slice(&self.state);
        v.push(self.step);
        v.push(self.rope);
        v
    }

    /// Continue from a [`state_vector`](Self::state_vector): every value finite, the step
    /// size >= 0, the rope length in `[l_min, l_max]`. On error nothing changes.
    pub fn restore(&mut self, values: &[f64]) -> Result<(), CraneError> {
        if values.len() != STATE_VECTOR_LEN {
            return Err(CraneError::StateLength {
                expected: STATE_VECTOR_LEN,
                found: values.len(),
            });
        }
        const STEP: usize = STATE_VECTOR_LEN - 2;
        const ROPE: usize = STATE_VECTOR_LEN - 1;
        let p = &self.params;
        let refused = |i: usize, v: f64| match i {
            STEP => v < 0.0,
            ROPE => v < p.l_min || v > p.l_max,
            _ => false,
        };
        if let Some((index, &value)) = values
            .iter()
            .enumerate()
            .find(|&(i, v)| !v.is_finite() || refused(i, *v))
        {
            return Err(CraneError::StateValue { index, value });
        }
        self.time = values[0];
        self.state.copy_from_slice(&values[1..STEP]);
        self.step = values[STEP];
        self.rope = values[ROPE];
        Ok(())
    }

    /// Refuse a step of `h` under `inputs` during which the rope would leave
    /// `[l_min, l_max]`, naming the extreme length and when it would be reached.
    fn check_rope_limits(&self, h: f64, inputs: &DriveInputs) -> Result<(), CraneError> {
        let (l_min, l_max) = (self.params.l_min, self.params.l_max);
        let [shortest, longest] = Rope::extremes(self.rope, inputs, h);
        let outside = [(shortest, shortest.0 < l_min), (longest, longest.0 > l_max)];
        match outside.into_iter().find(|(_, out)| *out) {
            Some(((length, dt), _)) => Err(CraneError::RopeLimit {
                length,
                time: self.time + dt,
                l_min,
                l_max,
            }),
            None => Ok(()),
        }
    }

    /// `d/dt [q, q']` at state `s` with `rope` under inputs `u` (NaN where the equations
    /// are singular, which the integrator reports as a non-finite state).
    fn derivative(&self, rope: &Rope, s: &State, u: &InputValues) -> State {
        let eom = EquationsOfMotion::at(&self.params, rope, s);
        let q_dd =
            accelerations(&self.params, self.mode, &eom, s, u).map_or([f64::NAN; 4], |a| a.q_dd);
        [s[4], s[5], s[6], s[7], q_dd[0], q_dd[1], q_dd[2], q_dd[3]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::kinematics::energy;

    /// A tiny deterministic PRNG (xorshift64): uniform numbers in [-1, 1).
    struct XorShift(u64);

    impl XorShift {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            2.0 * ((self.0 >> 11) as f64 / (1u64 << 53) as f64) - 1.0
        }
    }

    /// The largest relative energy-balance residual over `n` random states in `mode`:
    /// `dE/dt` (a fourth-order central difference of [`energy`] along the state derivative
    /// and the prescribed rope, step 1e-4 s) against the power `F_x x' + F_y y' - T_rope l'`
    /// from the outputs, relative to `|F_x x'| + |F_y y'| + |T_rope l'|`.
    fn energy_balance_residual(mode: DriveMode, n: usize) -> f64 {
        let mut rng = XorShift(0x2545_F491_4F6C_DD1D);
        let mut crane = Crane::new(CraneParams::default(), mode, Solver::default(), 0.0).unwrap();
        let mut worst = 0.0f64;
        for _ in 0..n {
            let mut r = || rng.next();
            let inputs = DriveInputs {
                value: InputValues {
                    x_ref: 0.5 * r(),
                    y_ref: 0.5 * r(),
                    f_x: 2e4 * r(),
                    f_y: 1e4 * r(),
                    a_x: 0.3 * r(),
                    a_y: 0.3 * r(),
                    l_dot: 0.8 * r(),
                },
                slope: InputValues {
                    l_dot: r(),
                    ..Default::default()
                },
            };
            // Angles up to 1.1 rad, rates up to 1.5 rad/s and 1 m/s, rope 1 to 10 m.
            let s: State = [
                r(),
                r(),
                1.1 * r(),
                1.1 * r(),
                r(),
                r(),
                1.5 * r(),
                1.5 * r(),
            ];
            let l = 5.5 + 4.5 * r();
            let mut v = vec![0.0];
            v.extend_from_slice(&s);
            v.extend_from_slice(&[0.0, l]);
            crane.restore(&v).unwrap();
            let rope = |dt: f64| Rope::during_step(l, &inputs, dt);
            let s_dot = crane.derivative(&rope(0.0), &s, &inputs.value);
            let e = |dt: f64| {
                let moved: State = std::array::from_fn(|i| s[i] + s_dot[i] * dt);
                energy(crane.params(), &rope(dt), &moved)
            };
            let d = 1e-4;
            let de_dt = (8.0 * (e(d) - e(-d)) - (e(2.0 * d) - e(-2.0 * d))) / (12.0 * d);
            let o = crane.outputs(&inputs);
            let terms = [
                o.force_x * s[4],
                o.force_y * s[5],
                -o.rope_tension * inputs.value.l_dot,
            ];
            let power: f64 = terms.iter().sum();
            let scale: f64 = terms.iter().map(|t| t.abs()).sum();
            worst = worst.max((de_dt - power).abs() / scale);
        }
        worst
    }

    #[test]
    fn energy_changes_by_the_drive_power_less_the_winch_power_at_every_state() {
        // dE/dt = F_x x' + F_y y' - T_rope l' holds exactly for the Lagrangian with l(t)
        // prescribed (the rope pulls the payload with -T u and the trolley with +T u; their
        // power is -T u . (r_p' - (x', y', 0)) = -T l'). 200 random states per mode, with
        // large angles and rates, l' up to 0.8 m/s and l'' up to 1 m/s^2. The difference
        // quotient is good to ~1e-11 relative (rounding of E ~ 1e5 J over 1e-4 s); a missing
        // or wrong hoisting term, or a wrong tension, leaves O(1) residuals. Measured
        // residuals (force, position, kinematic): ~1e-10 or less.
        for mode in [DriveMode::Force, DriveMode::Position, DriveMode::Kinematic] {
            let worst = energy_balance_residual(mode, 200);
            println!("{mode:?}: largest relative energy-balance residual {worst:.2e}");
            assert!(worst < 1e-8, "{mode:?}: residual {worst:e}");
        }
    }
}

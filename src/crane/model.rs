//! The crane as a simulation object: parameters, drive mode, integrator and state.

use super::drive::{accelerations, DriveInputs, DriveMode, InputValues};
use super::dynamics::EquationsOfMotion;
use super::error::CraneError;
use super::kinematics::momentum;
use super::outputs::Outputs;
use super::params::CraneParams;
use super::rigging::{self, Rigging, TwoModeEquations, TwoModeState};
use super::rope::Rope;
use super::solver::{Integrator, Solver};
use super::state::State;
use crate::ode::OdeError;
use crate::validation::{finite, RangeError};

mod exchange;
mod lookahead;
pub use exchange::{ContinuousState, CONTINUOUS_STATES};
use lookahead::{Saved, StepAhead, HELD_VALUES};

/// Length of the rope's part of [`Crane::state_vector`]: time, the 8 state values, the
/// carried step size, the rope length; the swing's [`RIGGING_STATE_LEN`] follow.
pub const STATE_VECTOR_LEN: usize = 11;
/// The rigging's part of the state: `[phi_x, phi_y, phi_x', phi_y']`.
pub const RIGGING_STATE_LEN: usize = 4;
/// The largest `omega h` RK4 may take on the fastest mode (its stability limit on the
/// imaginary axis is 2.83).
const RK4_OSCILLATION_LIMIT: f64 = 2.5;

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
    /// The hook and rigging below the hoist rope, if any (the two-mode plant), and the
    /// rigging's angles and rates `[phi_x, phi_y, phi_x', phi_y']`. Without rigging the
    /// swing is the rope's: a copy after every step, or the importer's states in Model
    /// Exchange (whose derivatives are the rope's).
    rigging: Option<Rigging>,
    swing: [f64; RIGGING_STATE_LEN],
    /// The inputs of the last step where they were steady (see [`lookahead`]), and the
    /// integrator's step past the current time taken with them.
    held: Option<InputValues>,
    ahead: Option<StepAhead>,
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
            rigging: None,
            swing: [p.theta_x_0, p.theta_y_0, 0.0, 0.0],
            held: None,
            ahead: None,
        })
    }

    /// The same crane with a hook of `rigging.m_hook` at the end of the hoist rope and the
    /// payload on `rigging.l_rigging` of rigging below it (the two-mode plant of
    /// [`rigging`](super::rigging)); the rigging starts in line with the rope, at rest.
    ///
    /// With RK4, `h_int` must resolve the second mode at its fastest (the shortest rope,
    /// `l_min`): `2 pi f_mode2 h_int <= 2.5`, inside RK4's stability limit of 2.83 for an
    /// undamped oscillation; otherwise `h_int` is refused with the limit.
    pub fn with_rigging(self, rigging: Rigging) -> Result<Self, RangeError> {
        if let Solver::Rk4 { h_int } = self.solver {
            let p = &self.params;
            let fastest =
                rigging::mode_frequencies(rigging.m_hook, p.m, p.l_min, rigging.l_rigging, p.g)[1];
            let limit = RK4_OSCILLATION_LIMIT / (2.0 * std::f64::consts::PI * fastest);
            if h_int > limit {
                return Err(RangeError {
                    name: "h_int",
                    value: h_int,
                    allowed: format!(
                        "(0, {limit:.3e}] for RK4 with this hook and rigging: f_mode2 reaches \
                         {fastest:.4} Hz at l_min = {} m, and RK4 needs 2 pi f_mode2 h_int <= \
                         {RK4_OSCILLATION_LIMIT}; or an adaptive solver (Dop853, DormandPrince)",
                        p.l_min
                    )
                    .into(),
                });
            }
        }
        Ok(Self {
            rigging: Some(rigging),
            ..self
        })
    }

    /// The hook and rigging, if any.
    pub fn rigging(&self) -> Option<&Rigging> {
        self.rigging.as_ref()
    }

    /// The rigging's angles and rates `[phi_x, phi_y, phi_x', phi_y']` (the rope's, where
    /// there is no rigging: the payload hangs on the rope).
    pub fn rigging_swing(&self) -> [f64; RIGGING_STATE_LEN] {
        self.swing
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
    ///
    /// While the inputs stay the same from step to step, an adaptive solver steps past the
    /// end with Dormand-Prince 5(4) and reads the state there from its dense output
    /// ([`lookahead`]); otherwise, and with RK4, every step lands on the end.
    pub fn advance(&mut self, h: f64, inputs: &DriveInputs) -> Result<(), CraneError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(OdeError::InvalidInterval { t: self.time, h }.into());
        }
        inputs.validate()?;
        self.check_rope_limits(h, inputs)?;
        // A step ahead that fails (past the end, where it was not asked for) leaves the
        // crane as it was: the step is taken again, landing on the end.
        if !self.advance_ahead(h, inputs).unwrap_or(false) {
            self.advance_landing(h, inputs)?;
            self.ahead = None;
        }
        self.held = lookahead::steady(inputs);
        Ok(())
    }

    /// [`advance`](Self::advance), landing on the end.
    fn advance_landing(&mut self, h: f64, inputs: &DriveInputs) -> Result<(), CraneError> {
        let (t0, l0) = (self.time, self.rope);
        let rhs = |t: f64, s: &State| {
            let dt = t - t0;
            self.derivative(&Rope::during_step(l0, inputs, dt), s, &inputs.at(dt))
        };
        let step = Some(self.step).filter(|s| *s > 0.0);
        let (next_step, evaluations) = match self.rigging {
            None => {
                let outcome = self.integrator.integrate(rhs, t0, &self.state, h, step)?;
                self.state = outcome.state;
                let s = &self.state;
                self.swing = [s[2], s[3], s[6], s[7]];
                (outcome.next_step, outcome.rhs_evaluations)
            }
            Some(rigging) => {
                let rhs = |t: f64, s: &TwoModeState| {
                    let dt = t - t0;
                    let rope = Rope::during_step(l0, inputs, dt);
                    self.two_mode_derivative(&rigging, &rope, s, &inputs.at(dt))
                };
                let start = self.two_mode_state();
                let outcome = self.integrator.integrate(rhs, t0, &start, h, step)?;
                self.set_two_mode_state(&outcome.state);
                (outcome.next_step, outcome.rhs_evaluations)
            }
        };
        self.rope = Rope::during_step(l0, inputs, h).length;
        self.time = t0 + h;
        self.step = next_step.unwrap_or(0.0);
        self.rhs_evaluations += evaluations;
        Ok(())
    }

    /// The two-mode state `[x, y, theta, phi, rates]` from the rope's state and the swing.
    fn two_mode_state(&self) -> TwoModeState {
        two_mode_of(&self.state, &self.swing)
    }

    /// Split a two-mode state into the rope's state and the swing.
    fn set_two_mode_state(&mut self, s: &TwoModeState) {
        self.state = [s[0], s[1], s[2], s[3], s[6], s[7], s[8], s[9]];
        self.swing = [s[4], s[5], s[10], s[11]];
    }

    /// `d/dt [q, q']` of the two-mode plant (NaN where its equations are singular).
    fn two_mode_derivative(
        &self,
        rigging: &Rigging,
        rope: &Rope,
        s: &TwoModeState,
        u: &InputValues,
    ) -> TwoModeState {
        let eom = TwoModeEquations::at(&self.params, rigging, rope, s);
        let q_dd = rigging::accelerations(&self.params, self.mode, &eom, s, u)
            .map_or([f64::NAN; 6], |(q_dd, _)| q_dd);
        let mut rates = [0.0; 12];
        rates[..6].copy_from_slice(&s[6..]);
        rates[6..].copy_from_slice(&q_dd);
        rates
    }

    /// The outputs at the current time, with the inputs' current values and slopes (the
    /// slope of `l_dot` is the rope's acceleration).
    pub fn outputs(&self, inputs: &DriveInputs) -> Outputs {
        let rope = Rope::during_step(self.rope, inputs, 0.0);
        match &self.rigging {
            None => Outputs {
                phi_x: self.swing[0],
                phi_y: self.swing[1],
                omega_phi: [self.swing[2], self.swing[3]],
                ..Outputs::evaluate(&self.params, self.mode, &rope, &self.state, &inputs.value)
            },
            Some(rigging) => Outputs::two_mode(
                &self.params,
                rigging,
                self.mode,
                &rope,
                &self.two_mode_state(),
                &inputs.value,
            ),
        }
    }

    /// The conserved (with zero drive force, also while hoisting) cart momenta
    /// `[M_x x' + m x_p', M_y y' + m y_p']` \[kg m/s\] at the rope speed of `inputs`; see
    /// [`kinematics::momentum`](super::kinematics::momentum).
    pub fn momentum(&self, inputs: &DriveInputs) -> [f64; 2] {
        let rope = Rope::during_step(self.rope, inputs, 0.0);
        match &self.rigging {
            None => momentum(&self.params, &rope, &self.state),
            Some(rigging) => {
                rigging::momentum(&self.params, rigging, &rope, &self.two_mode_state())
            }
        }
    }

    /// The full dynamic state as `[time, x, y, theta_x, theta_y, x', y', theta_x',
    /// theta_y', step, l_rope]` (`step`: the adaptive integrator's carried step size, 0 for
    /// none) followed by the swing `[phi_x, phi_y, phi_x', phi_y']`, the held inputs (a
    /// flag, 1 where the last step's inputs were steady, and the seven input values) and,
    /// where the integrator has stepped past the current time, that step
    /// ([`DenseStep::to_values`](crate::ode::DenseStep::to_values));
    /// [`restore`](Self::restore) takes it back and continues bit for bit.
    pub fn state_vector(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(self.state_vector_len() + self.step_ahead_len());
        v.push(self.time);
        v.extend_from_slice(&self.state);
        v.push(self.step);
        v.push(self.rope);
        v.extend_from_slice(&self.swing);
        self.save_lookahead(&mut v);
        v
    }

    /// The length of [`state_vector`](Self::state_vector) without a step ahead.
    pub fn state_vector_len(&self) -> usize {
        STATE_VECTOR_LEN + RIGGING_STATE_LEN + HELD_VALUES
    }

    /// Continue from a [`state_vector`](Self::state_vector): every value finite, the step
    /// size >= 0, the rope length in `[l_min, l_max]`, the held-inputs flag 0 or 1 and a
    /// step ahead only with held inputs. On error nothing changes.
    pub fn restore(&mut self, values: &[f64]) -> Result<(), CraneError> {
        let base = self.state_vector_len();
        if values.len() != base && values.len() != base + self.step_ahead_len() {
            return Err(CraneError::StateLength {
                expected: base,
                ahead: self.step_ahead_len(),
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
        const HELD: usize = STATE_VECTOR_LEN + RIGGING_STATE_LEN;
        let saved = Saved {
            time: values[0],
            state: std::array::from_fn(|i| values[1 + i]),
            swing: std::array::from_fn(|i| values[STATE_VECTOR_LEN + i]),
        };
        let (held, ahead) = self.read_lookahead(&values[HELD..], HELD, &saved)?;
        self.held = held;
        self.ahead = ahead;
        self.time = values[0];
        self.state.copy_from_slice(&values[1..STEP]);
        self.step = values[STEP];
        self.rope = values[ROPE];
        self.swing.copy_from_slice(&values[STATE_VECTOR_LEN..HELD]);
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

/// The two-mode state `[x, y, theta, phi, rates]` of the rope's state `s` and the swing `w`.
fn two_mode_of(s: &State, w: &[f64; RIGGING_STATE_LEN]) -> TwoModeState {
    [
        s[0], s[1], s[2], s[3], w[0], w[1], s[4], s[5], s[6], s[7], w[2], w[3],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::kinematics::energy;
    use crate::crane::rigging;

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

    /// Random inputs: references within 0.5 m, forces within 2e4 and 1e4 N, accelerations
    /// within 0.3 m/s^2, a rope speed within 0.8 m/s with a slope within 1 m/s^2.
    fn random_inputs(rng: &mut XorShift) -> DriveInputs {
        let mut r = || rng.next();
        DriveInputs {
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
        }
    }

    /// `|dE/dt - (F_x x' + F_y y' - T_rope l')|` relative to the sum of the terms' sizes at
    /// state `s` with rates `s_dot`, the rope starting at `l` under `inputs`: `dE/dt` a
    /// fourth-order central difference (step 1e-4 s) of `energy` along the rates and the
    /// prescribed rope, the forces and the tension from `o`, the carts' `velocities`.
    fn balance_residual<const N: usize>(
        (s, s_dot): (&[f64; N], &[f64; N]),
        energy: impl Fn(&Rope, &[f64; N]) -> f64,
        (l, inputs): (f64, &DriveInputs),
        o: &Outputs,
        velocities: [f64; 2],
    ) -> f64 {
        let e = |dt: f64| {
            let moved: [f64; N] = std::array::from_fn(|i| s[i] + s_dot[i] * dt);
            energy(&Rope::during_step(l, inputs, dt), &moved)
        };
        let d = 1e-4;
        let de_dt = (8.0 * (e(d) - e(-d)) - (e(2.0 * d) - e(-2.0 * d))) / (12.0 * d);
        let terms = [
            o.force_x * velocities[0],
            o.force_y * velocities[1],
            -o.rope_tension * inputs.value.l_dot,
        ];
        let power: f64 = terms.iter().sum();
        let scale: f64 = terms.iter().map(|t| t.abs()).sum();
        (de_dt - power).abs() / scale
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
            let inputs = random_inputs(&mut rng);
            let mut r = || rng.next();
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
            v.extend_from_slice(&[0.0, l, s[2], s[3], s[6], s[7]]);
            v.resize(crane.state_vector_len(), 0.0); // no held inputs
            crane.restore(&v).unwrap();
            let s_dot = crane.derivative(&Rope::during_step(l, &inputs, 0.0), &s, &inputs.value);
            worst = worst.max(balance_residual(
                (&s, &s_dot),
                |rope, moved| energy(crane.params(), rope, moved),
                (l, &inputs),
                &crane.outputs(&inputs),
                [s[4], s[5]],
            ));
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

    /// The largest relative energy-balance residual of the two-mode plant (hook 700 kg,
    /// rigging 1 m) over `n` random states in `mode`, as [`energy_balance_residual`].
    fn two_mode_energy_balance_residual(mode: DriveMode, n: usize) -> f64 {
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
        let rigging = Rigging::new(700.0, 1.0).unwrap();
        let mut crane = Crane::new(CraneParams::default(), mode, Solver::default(), 0.0)
            .unwrap()
            .with_rigging(rigging)
            .unwrap();
        let mut worst = 0.0f64;
        for _ in 0..n {
            let inputs = random_inputs(&mut rng);
            let mut r = || rng.next();
            // Angles up to 0.8 rad, rates up to 1.5 rad/s and 1 m/s, rope 1 to 10 m.
            let s: TwoModeState = std::array::from_fn(|i| match i {
                2..=5 => 0.8 * r(),
                8..=11 => 1.5 * r(),
                _ => r(),
            });
            let l = 5.5 + 4.5 * r();
            let mut v = vec![0.0];
            v.extend_from_slice(&[s[0], s[1], s[2], s[3], s[6], s[7], s[8], s[9]]);
            v.extend_from_slice(&[0.0, l, s[4], s[5], s[10], s[11]]);
            v.resize(crane.state_vector_len(), 0.0); // no held inputs
            crane.restore(&v).unwrap();
            let rope = Rope::during_step(l, &inputs, 0.0);
            let s_dot = crane.two_mode_derivative(&rigging, &rope, &s, &inputs.value);
            worst = worst.max(balance_residual(
                (&s, &s_dot),
                |rope, moved| rigging::energy(crane.params(), &rigging, rope, moved),
                (l, &inputs),
                &crane.outputs(&inputs),
                [s[6], s[7]],
            ));
        }
        worst
    }

    #[test]
    fn with_rigging_energy_changes_by_the_drive_power_less_the_winch_power() {
        // The same balance for the hook and payload: dE/dt = F_x x' + F_y y' - T_rope l',
        // with the tension of the hoist rope from the hook's and the payload's
        // accelerations. A wrong hoisting term, bias or tension leaves O(1) residuals.
        for mode in [DriveMode::Force, DriveMode::Position, DriveMode::Kinematic] {
            let worst = two_mode_energy_balance_residual(mode, 200);
            println!("{mode:?}: largest relative energy-balance residual {worst:.2e}");
            assert!(worst < 1e-8, "{mode:?}: residual {worst:e}");
        }
    }

    #[test]
    fn with_rigging_the_state_vector_carries_the_swing_and_restores_bit_for_bit() {
        let rigging = Rigging::new(700.0, 1.0).unwrap();
        let p = CraneParams {
            theta_x_0: 0.1,
            ..Default::default()
        };
        let mut crane = Crane::new(p, DriveMode::Position, Solver::default(), 0.0)
            .unwrap()
            .with_rigging(rigging)
            .unwrap();
        let inputs = DriveInputs::held(InputValues {
            x_ref: 1.0,
            ..Default::default()
        });
        crane.advance(0.5, &inputs).unwrap();
        let saved = crane.state_vector();
        assert_eq!(
            saved.len(),
            STATE_VECTOR_LEN + RIGGING_STATE_LEN + HELD_VALUES
        );
        let mut copy = crane.clone();
        crane.advance(0.5, &inputs).unwrap();
        copy.advance(0.1, &inputs).unwrap();
        copy.restore(&saved).unwrap();
        copy.advance(0.5, &inputs).unwrap();
        assert_eq!(copy.state_vector(), crane.state_vector());
        assert!(copy.restore(&saved[..STATE_VECTOR_LEN]).is_err());
        // The rigging started in line with the rope (phi = theta_x_0) and swings apart.
        assert_ne!(crane.rigging_swing()[0], crane.state()[2]);
    }

    #[test]
    fn with_rigging_the_outputs_report_both_modes_and_the_payload_below_the_hook() {
        let rigging = Rigging::new(700.0, 1.0).unwrap();
        let crane = Crane::new(
            CraneParams::default(),
            DriveMode::Kinematic,
            Solver::default(),
            0.0,
        )
        .unwrap()
        .with_rigging(rigging)
        .unwrap();
        let o = crane.outputs(&DriveInputs::default());
        assert_eq!(
            o.mode_frequencies,
            rigging::mode_frequencies(700.0, 7000.0, 2.5, 1.0, 9.81)
        );
        // At rest: the payload 3.5 m below the trolley, the rope holding hook and payload.
        assert!((o.z_p + 3.5).abs() < 1e-15);
        assert!((o.rope_tension - 7700.0 * 9.81).abs() < 1e-9);
        let single = Crane::new(
            CraneParams::default(),
            DriveMode::Kinematic,
            Solver::default(),
            0.0,
        )
        .unwrap()
        .outputs(&DriveInputs::default());
        assert_eq!(single.mode_frequencies, [single.pendulum_frequency, 0.0]);
        assert_eq!(
            (single.phi_x, single.phi_y),
            (single.theta_x, single.theta_y)
        );
    }

    #[test]
    fn with_rigging_both_solvers_keep_the_free_swing_energy() {
        // Force mode without force, 10 s of two-mode swing from theta_x_0 = 0.2 rad: E (of
        // the carts, hook and payload) constant to 1e-7 of the swing's energy with RK4
        // (h_int 1 ms, error ~ h^4) and Dormand-Prince 5(4) and 8(5,3) (rtol 1e-8).
        let rigging = Rigging::new(700.0, 1.0).unwrap();
        let p = CraneParams {
            theta_x_0: 0.2,
            ..Default::default()
        };
        let swing = (700.0 + p.m) * p.g * (p.l + 1.0) * (1.0 - crate::math::cos(0.2));
        let dormand_prince = Solver::DormandPrince {
            rtol: 1e-8,
            atol: 1e-10,
        };
        for solver in [
            Solver::Rk4 { h_int: 1e-3 },
            dormand_prince,
            Solver::default(),
        ] {
            let mut crane = Crane::new(p, DriveMode::Force, solver, 0.0)
                .unwrap()
                .with_rigging(rigging)
                .unwrap();
            let inputs = DriveInputs::default();
            let e0 = crane.outputs(&inputs).energy;
            for _ in 0..1000 {
                crane.advance(0.01, &inputs).unwrap();
            }
            let drift = (crane.outputs(&inputs).energy - e0).abs();
            assert!(drift < 1e-7 * swing, "{solver:?}: {drift} J of {swing} J");
        }
    }
}

//! What the crane reports at one instant.

use super::drive::{accelerations, DriveMode, InputValues};
use super::dynamics::{rope_tension, EquationsOfMotion};
use super::kinematics::{energy_at, RopeAngles};
use super::params::CraneParams;
use super::rigging::{
    self, hook_and_payload, mode_frequencies, Rigging, TwoModeEquations, TwoModeState,
};
use super::rope::Rope;
use super::state::State;
use std::f64::consts::TAU;

/// The crane's outputs at one instant (SI units, angles in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// Girder position \[m\].
    pub x: f64,
    /// Trolley position \[m\].
    pub y: f64,
    /// Girder velocity \[m/s\].
    pub v_x: f64,
    /// Trolley velocity \[m/s\].
    pub v_y: f64,
    /// Rope angle in the x-z plane \[rad\].
    pub theta_x: f64,
    /// Rope angle out of the x-z plane \[rad\].
    pub theta_y: f64,
    /// Rate of `theta_x` \[rad/s\].
    pub omega_x: f64,
    /// Rate of `theta_y` \[rad/s\].
    pub omega_y: f64,
    /// Payload position, x \[m\].
    pub x_p: f64,
    /// Payload position, y \[m\].
    pub y_p: f64,
    /// Payload position, z \[m\] (negative: below the suspension point).
    pub z_p: f64,
    /// Drive force on the girder `F_x` \[N\]: after saturation in position and force mode,
    /// the force that realises the commanded acceleration in kinematic mode.
    pub force_x: f64,
    /// Drive force on the trolley `F_y` \[N\], as `force_x`.
    pub force_y: f64,
    /// Total mechanical energy `E = T + V` \[J\], zero potential at the suspension height.
    pub energy: f64,
    /// Current rope length `l_rope` \[m\].
    pub rope_length: f64,
    /// Small-swing natural frequency `f_pendulum = sqrt(g / l_rope) / (2 pi)` \[Hz\] of the
    /// pendulum at the current rope length, the carts held.
    pub pendulum_frequency: f64,
    /// Rope tension `T_rope` \[N\]: `m g` for a payload hanging at rest (`(m_hook + m) g`
    /// with rigging).
    pub rope_tension: f64,
    /// The rigging's angle in the x-z plane `phi_x` \[rad\] (`theta_x` without rigging).
    pub phi_x: f64,
    /// The rigging's angle out of the x-z plane `phi_y` \[rad\] (`theta_y` without rigging).
    pub phi_y: f64,
    /// The rigging's rates `[phi_x', phi_y']` \[rad/s\] (the rope's without rigging).
    pub omega_phi: [f64; 2],
    /// The accelerations `[x'', y'', theta_x'', theta_y'', phi_x'', phi_y'']` (SI; the
    /// last two the rope's without rigging): the state derivatives of Model Exchange.
    /// NaN where the equations are singular.
    pub accelerations: [f64; 6],
    /// The small-swing frequencies of the two modes at the current rope length, the carts
    /// held \[Hz\]: with rigging the double pendulum's, lower first; without, the
    /// pendulum's `f_pendulum` and 0.
    pub mode_frequencies: [f64; 2],
}

impl Outputs {
    /// The outputs of crane `p` with `rope` at state `s` in `mode` under inputs `u`. The
    /// forces and the tension are NaN only where the equations are singular
    /// (`|theta_y| = pi/2`).
    pub fn evaluate(
        p: &CraneParams,
        mode: DriveMode,
        rope: &Rope,
        s: &State,
        u: &InputValues,
    ) -> Self {
        let angles = RopeAngles::of(s);
        let [x_p, y_p, z_p] = angles.payload_position(rope.length, s);
        let eom = EquationsOfMotion::with_angles(p, rope, s, &angles);
        let (force, tension, q_dd) = accelerations(p, mode, &eom, s, u)
            .map_or(([f64::NAN; 2], f64::NAN, [f64::NAN; 4]), |a| {
                (a.force, rope_tension(p, rope, s, &angles, &a.q_dd), a.q_dd)
            });
        let pendulum_frequency = (p.g / rope.length).sqrt() / TAU;
        Self {
            x: s[0],
            y: s[1],
            v_x: s[4],
            v_y: s[5],
            theta_x: s[2],
            theta_y: s[3],
            omega_x: s[6],
            omega_y: s[7],
            x_p,
            y_p,
            z_p,
            force_x: force[0],
            force_y: force[1],
            energy: energy_at(p, rope, s, &angles),
            rope_length: rope.length,
            pendulum_frequency,
            rope_tension: tension,
            phi_x: s[2],
            phi_y: s[3],
            omega_phi: [s[6], s[7]],
            accelerations: [q_dd[0], q_dd[1], q_dd[2], q_dd[3], q_dd[2], q_dd[3]],
            mode_frequencies: [pendulum_frequency, 0.0],
        }
    }

    /// The outputs of the two-mode plant: crane `p` with `rigging` and the hoist `rope` at
    /// state `s` in `mode` under inputs `u` (the payload's position is below the rigging).
    pub fn two_mode(
        p: &CraneParams,
        rigging: &Rigging,
        mode: DriveMode,
        rope: &Rope,
        s: &TwoModeState,
        u: &InputValues,
    ) -> Self {
        let (_, [x_p, y_p, z_p], _, _) = hook_and_payload(rigging, rope, s);
        let eom = TwoModeEquations::at(p, rigging, rope, s);
        let (force, tension, q_dd) = rigging::accelerations(p, mode, &eom, s, u)
            .map_or(([f64::NAN; 2], f64::NAN, [f64::NAN; 6]), |(q_dd, force)| {
                (force, eom.rope_tension(&q_dd), q_dd)
            });
        Self {
            x: s[0],
            y: s[1],
            v_x: s[6],
            v_y: s[7],
            theta_x: s[2],
            theta_y: s[3],
            omega_x: s[8],
            omega_y: s[9],
            x_p,
            y_p,
            z_p,
            force_x: force[0],
            force_y: force[1],
            energy: rigging::energy(p, rigging, rope, s),
            rope_length: rope.length,
            pendulum_frequency: (p.g / rope.length).sqrt() / TAU,
            rope_tension: tension,
            phi_x: s[4],
            phi_y: s[5],
            omega_phi: [s[10], s[11]],
            accelerations: q_dd,
            mode_frequencies: mode_frequencies(
                rigging.m_hook,
                p.m,
                rope.length,
                rigging.l_rigging,
                p.g,
            ),
        }
    }
}

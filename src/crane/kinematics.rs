//! Where the payload is and how fast it moves; the energy and momenta built from that.
//!
//! These use the definitions of DESIGN.md section 2 directly (not the mass matrix), so
//! conservation tests check the equations of motion against an independent computation.

use super::params::CraneParams;
use super::rope::Rope;
use super::state::{coordinates, velocities, State};
use crate::math;

/// The sines and cosines of the two rope angles at one state: computed once and shared by
/// everything evaluated at that state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RopeAngles {
    /// `sin(theta_x)`.
    pub sx: f64,
    /// `cos(theta_x)`.
    pub cx: f64,
    /// `sin(theta_y)`.
    pub sy: f64,
    /// `cos(theta_y)`.
    pub cy: f64,
}

impl RopeAngles {
    /// The angles of coordinates (or a state) `q`: `theta_x = q[2]`, `theta_y = q[3]`.
    pub fn of(q: &[f64]) -> Self {
        Self::new(q[2], q[3])
    }

    /// The sines and cosines of the angle pair `(a_x, a_y)`.
    pub fn new(a_x: f64, a_y: f64) -> Self {
        let (sx, cx) = math::sin_cos(a_x);
        let (sy, cy) = math::sin_cos(a_y);
        Self { sx, cx, sy, cy }
    }

    /// The unit vector along the rope from the trolley to the payload,
    /// `(sin(th_x) cos(th_y), sin(th_y), -cos(th_x) cos(th_y))`.
    pub fn direction(&self) -> [f64; 3] {
        [self.sx * self.cy, self.sy, -self.cx * self.cy]
    }

    /// [`payload_position`] with these angles.
    pub fn payload_position(&self, l: f64, q: &[f64]) -> [f64; 3] {
        let u = self.direction();
        [q[0] + l * u[0], q[1] + l * u[1], l * u[2]]
    }

    /// [`hoisting_payload_velocity`] with these angles (`v` the generalized velocities).
    pub fn payload_velocity(&self, rope: &Rope, v: &[f64]) -> [f64; 3] {
        let Self { sx, cx, sy, cy } = *self;
        let (l, wx, wy) = (rope.length, v[2], v[3]);
        let held = [
            v[0] + l * (cx * cy * wx - sx * sy * wy),
            v[1] + l * cy * wy,
            l * (sx * cy * wx + cx * sy * wy),
        ];
        let u = self.direction();
        [0, 1, 2].map(|i| held[i] + rope.rate * u[i])
    }
}

/// Payload position `[x_p, y_p, z_p]` for coordinates `q = [x, y, theta_x, theta_y]` and
/// rope length `l`: `x + l sin(th_x) cos(th_y)`, `y + l sin(th_y)`, `-l cos(th_x) cos(th_y)`.
pub fn payload_position(l: f64, q: &[f64; 4]) -> [f64; 3] {
    RopeAngles::of(q).payload_position(l, q)
}

/// The unit vector along the rope from the trolley to the payload,
/// `(sin(th_x) cos(th_y), sin(th_y), -cos(th_x) cos(th_y))`.
pub fn rope_direction(q: &[f64; 4]) -> [f64; 3] {
    RopeAngles::of(q).direction()
}

/// Payload velocity `[x_p', y_p', z_p']` for coordinates `q` and their rates `v`, with the
/// rope length `l` held.
pub fn payload_velocity(l: f64, q: &[f64; 4], v: &[f64; 4]) -> [f64; 3] {
    RopeAngles::of(q).payload_velocity(&Rope::fixed(l), v)
}

/// Payload velocity while hoisting: [`payload_velocity`] at the current length plus the
/// rope speed along the rope, `l' u` ([`rope_direction`]).
pub fn hoisting_payload_velocity(rope: &Rope, q: &[f64; 4], v: &[f64; 4]) -> [f64; 3] {
    RopeAngles::of(q).payload_velocity(rope, v)
}

/// Total mechanical energy `T + V` \[J\]: `T = 1/2 M_x x'^2 + 1/2 M_y y'^2 + 1/2 m |r_p'|^2`,
/// `V = m g z_p` (zero potential at the suspension height), with the rope's current length
/// and speed.
pub fn energy(p: &CraneParams, rope: &Rope, s: &State) -> f64 {
    energy_at(p, rope, s, &RopeAngles::of(s))
}

/// [`energy`] with the state's rope angles already known.
pub fn energy_at(p: &CraneParams, rope: &Rope, s: &State, angles: &RopeAngles) -> f64 {
    let v = velocities(s);
    let vp = angles.payload_velocity(rope, &v);
    let z_p = angles.payload_position(rope.length, s)[2];
    let payload_speed2: f64 = vp.iter().map(|c| c * c).sum();
    0.5 * (p.m_x * v[0] * v[0] + p.m_y * v[1] * v[1] + p.m * payload_speed2) + p.m * p.g * z_p
}

/// Generalized momenta of the two cart coordinates \[kg m/s\]:
/// `[M_x x' + m x_p', M_y y' + m y_p']`. Both x and y are cyclic in the Lagrangian, so
/// with zero drive force each is conserved (the payload's y-motion counts only with the
/// trolley mass M_y, its x-motion only with M_x). Hoisting keeps x and y cyclic.
pub fn momentum(p: &CraneParams, rope: &Rope, s: &State) -> [f64; 2] {
    let (q, v) = (coordinates(s), velocities(s));
    let vp = hoisting_payload_velocity(rope, &q, &v);
    [p.m_x * v[0] + p.m * vp[0], p.m_y * v[1] + p.m * vp[1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn payload_hangs_below_the_trolley_at_rest() {
        // At zero angles the payload is l straight below (x, y).
        assert_eq!(
            payload_position(2.5, &[1.0, 2.0, 0.0, 0.0]),
            [1.0, 2.0, -2.5]
        );
    }

    #[test]
    fn payload_velocity_is_the_derivative_of_its_position() {
        // Central difference of the position along q + t v agrees to O(dt^2) ~ 1e-10.
        let (q, v) = ([0.3, -0.2, 0.5, -0.4], [0.7, -1.1, 0.9, 1.3]);
        let dt = 1e-5;
        let at = |t: f64| {
            let qt: Vec<f64> = q.iter().zip(&v).map(|(a, b)| a + b * t).collect();
            payload_position(2.5, &[qt[0], qt[1], qt[2], qt[3]])
        };
        let (plus, minus) = (at(dt), at(-dt));
        let vp = payload_velocity(2.5, &q, &v);
        for i in 0..3 {
            assert!(((plus[i] - minus[i]) / (2.0 * dt) - vp[i]).abs() < 1e-8);
        }
    }

    #[test]
    fn energy_at_rest_is_the_hanging_potential() {
        // E = -m g l = -7000 * 9.81 * 2.5 = -171675 J.
        let p = CraneParams::default();
        assert!((energy(&p, &Rope::fixed(p.l), &[0.0; 8]) + 171_675.0).abs() < 1e-9);
    }

    #[test]
    fn hoisting_adds_the_rope_speed_along_the_rope() {
        // The payload velocity is the derivative of l(t) u(q(t)) + (x, y, 0): a central
        // difference with l = 2.5 + 0.3 t agrees to O(dt^2) ~ 1e-10.
        let (q, v) = ([0.3, -0.2, 0.5, -0.4], [0.7, -1.1, 0.9, 1.3]);
        let dt = 1e-5;
        let at = |t: f64| {
            let qt = [0, 1, 2, 3].map(|i| q[i] + v[i] * t);
            payload_position(2.5 + 0.3 * t, &qt)
        };
        let (plus, minus) = (at(dt), at(-dt));
        let rope = Rope {
            length: 2.5,
            rate: 0.3,
            acceleration: 0.0,
        };
        let vp = hoisting_payload_velocity(&rope, &q, &v);
        for i in 0..3 {
            assert!(((plus[i] - minus[i]) / (2.0 * dt) - vp[i]).abs() < 1e-8);
        }
        let u = rope_direction(&q);
        assert!((u.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-15);
    }
}

//! The nonlinear equations of motion of DESIGN.md section 2 as the linear system
//! `M(q, l) q'' = Q(q, q', l) + Q_h(q, q', l, l', l'') + [f_x, f_y, 0, 0]` in
//! `q = [x, y, theta_x, theta_y]`, with the rope length `l(t)` a prescribed function of time.
//!
//! The two pendulum rows of DESIGN.md are scaled by `m l cos(theta_y)` and `m l` so that
//! `M` is the symmetric kinetic-energy matrix of the rope held at its current length
//! (`T_0 = 1/2 q'^T M q'`), positive definite for every `l > 0` wherever `cos(theta_y) != 0`;
//! the rope-angle coordinates are singular at `|theta_y| = pi/2`, far outside crane sway.
//!
//! **Hoisting.** With the unit rope vector `u(q) = (sx cy, sy, -cx cy)` the payload is at
//! `(x, y, 0) + l u`, so its velocity is `(x', y', 0) + l (du/dq) q' + l' u`. As `u . du/dq = 0`,
//! `T = T_0 + m l' (sx cy x' + sy y') + 1/2 m l'^2`, and `V = -m g l cx cy` as before. Lagrange's
//! equations with `l(t)` known add to the left-hand side `l' (dM/dl) q'` (from `d/dt` of
//! `M(l(t)) q'`) and the terms of `m l' a(q) . q'` with `a = (sx cy, sy, 0, 0)`:
//! `m l'' a + m l' (da/dq) q' - m l' (da/dq)^T q'`. Together, the generalized forces of hoisting
//! `Q_h` are minus
//!
//! ```text
//! x:       m l'' sx cy + 2 m l' (cx cy th_x' - sx sy th_y')
//! y:       m l'' sy    + 2 m l' cy th_y'
//! theta_x: 2 m l l' cy^2 th_x'
//! theta_y: 2 m l l' th_y'
//! ```
//!
//! (in the scaled form of DESIGN.md, the pendulum rows gain `2 l' cy th_x'` and `2 l' th_y'`;
//! `l' = l'' = 0` gives back DESIGN.md's equations exactly). The winch does the work:
//! `dE/dt = f_x x' + f_y y' - T_rope l'` (see [`rope_tension`]).

use super::kinematics::RopeAngles;
use super::params::CraneParams;
use super::rope::Rope;
use super::state::State;

/// The generalized accelerations and the drive forces that go with them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accelerations {
    /// `[x'', y'', theta_x'', theta_y'']`.
    pub q_dd: [f64; 4],
    /// The drive forces `[f_x, f_y]` \[N\] acting on the carts.
    pub force: [f64; 2],
}

/// The equations of motion at one state, in the block form that solves them by hand.
///
/// `M = [[A, B], [B^T, D]]` with the carts' block `A = diag(M_x + m, M_y + m)`, the
/// pendulum block `D = diag(m l^2 cy^2, m l^2)` and the coupling
/// `B = m l [[cx cy, -sx sy], [0, cy]]`. As `D` is diagonal, the pendulum rows give
/// `theta'' = D^-1 (Q_p - B^T a)` for any cart accelerations `a`, and substituting that
/// into the cart rows leaves the 2x2 Schur complement
/// `S = A - B D^-1 B^T = [[M_x + m - m (cx^2 + sx^2 sy^2), m sx sy cy], [., M_y + m - m cy^2]]`
/// (symmetric, positive definite with `M`). Nothing is inverted but `l cy` and `l`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquationsOfMotion {
    /// `sin`, `cos` of `theta_x` and of `theta_y`.
    sx: f64,
    cx: f64,
    sy: f64,
    cy: f64,
    /// Payload mass and rope length.
    m: f64,
    l: f64,
    /// The carts' masses with the payload, `M_x + m` and `M_y + m`.
    cart_x: f64,
    cart_y: f64,
    /// `Q + Q_h` of the cart rows (without the drive forces).
    bias_x: f64,
    bias_y: f64,
    /// The pendulum rows of `Q + Q_h` divided by `m l cy` and `m l` (DESIGN.md's scaling).
    pendulum_x: f64,
    pendulum_y: f64,
}

impl EquationsOfMotion {
    /// Assemble the equations for the crane `p` with `rope` at state `s`.
    pub fn at(p: &CraneParams, rope: &Rope, s: &State) -> Self {
        Self::with_angles(p, rope, s, &RopeAngles::of(s))
    }

    /// [`at`](Self::at) with the state's rope angles already known.
    pub fn with_angles(p: &CraneParams, rope: &Rope, s: &State, angles: &RopeAngles) -> Self {
        let (m, l, g) = (p.m, rope.length, p.g);
        let RopeAngles { sx, cx, sy, cy } = *angles;
        let (wx, wy) = (s[6], s[7]);
        let (l_d, l_dd) = (rope.rate, rope.acceleration);
        Self {
            sx,
            cx,
            sy,
            cy,
            m,
            l,
            cart_x: p.m_x + m,
            cart_y: p.m_y + m,
            bias_x: m
                * (l * (sx * cy * (wx * wx + wy * wy) + 2.0 * cx * sy * wx * wy)
                    - l_dd * sx * cy
                    - 2.0 * l_d * (cx * cy * wx - sx * sy * wy)),
            bias_y: m * (l * sy * wy * wy - l_dd * sy - 2.0 * l_d * cy * wy),
            pendulum_x: 2.0 * l * sy * wx * wy - g * sx - 2.0 * l_d * cy * wx,
            pendulum_y: -(l * sy * cy * wx * wx + g * cx * sy) - 2.0 * l_d * wy,
        }
    }

    /// The angle accelerations `D^-1 (Q_p - B^T a)` when the carts accelerate at `a`.
    /// (The reciprocals are taken first so that the divisions run side by side rather
    /// than after the cart accelerations.)
    fn angle_accelerations(&self, a: [f64; 2], reciprocals: [f64; 2]) -> [f64; 2] {
        let (sx, cx, sy, cy) = (self.sx, self.cx, self.sy, self.cy);
        let [per_l_cy, per_l] = reciprocals;
        [
            (self.pendulum_x - cx * a[0]) * per_l_cy,
            (self.pendulum_y + sx * sy * a[0] - cy * a[1]) * per_l,
        ]
    }

    /// `1 / (l cy)` and `1 / l`.
    fn reciprocals(&self) -> [f64; 2] {
        [1.0 / (self.l * self.cy), 1.0 / self.l]
    }

    /// Whether `M` is positive definite: the pendulum block needs `l cy != 0`.
    fn regular(&self) -> bool {
        self.l * self.cy != 0.0
    }

    /// Accelerations under drive forces `f = [f_x, f_y]` (the 2x2 Schur complement solved
    /// for the carts, then the pendulum rows); `None` where `M` is not positive definite.
    pub fn with_forces(&self, f: [f64; 2]) -> Option<Accelerations> {
        let (sx, cx, sy, cy, m) = (self.sx, self.cx, self.sy, self.cy, self.m);
        let s_xx = self.cart_x - m * (cx * cx + sx * sx * sy * sy);
        let s_xy = m * sx * sy * cy;
        let s_yy = self.cart_y - m * cy * cy;
        let det = s_xx * s_yy - s_xy * s_xy;
        if !(self.regular() && det > 0.0 && s_xx > 0.0) {
            return None;
        }
        let (per_det, reciprocals) = (1.0 / det, self.reciprocals());
        // The cart rows less B D^-1 times the pendulum rows.
        let g_x = self.bias_x + f[0] - m * (cx * self.pendulum_x - sx * sy * self.pendulum_y);
        let g_y = self.bias_y + f[1] - m * cy * self.pendulum_y;
        let a = [
            (s_yy * g_x - s_xy * g_y) * per_det,
            (s_xx * g_y - s_xy * g_x) * per_det,
        ];
        let [th_x, th_y] = self.angle_accelerations(a, reciprocals);
        Some(Accelerations {
            q_dd: [a[0], a[1], th_x, th_y],
            force: f,
        })
    }

    /// Accelerations when the carts follow `a = [x'', y'']` exactly: the pendulum rows are
    /// solved for the angle accelerations, and the cart rows give the forces that realise
    /// `a`. `None` where the pendulum block of `M` is not positive definite.
    pub fn with_cart_accelerations(&self, a: [f64; 2]) -> Option<Accelerations> {
        if !self.regular() {
            return None;
        }
        let [th_x, th_y] = self.angle_accelerations(a, self.reciprocals());
        let (sx, cx, sy, cy) = (self.sx, self.cx, self.sy, self.cy);
        let ml = self.m * self.l;
        let force = [
            self.cart_x * a[0] + ml * (cx * cy * th_x - sx * sy * th_y) - self.bias_x,
            self.cart_y * a[1] + ml * cy * th_y - self.bias_y,
        ];
        Some(Accelerations {
            q_dd: [a[0], a[1], th_x, th_y],
            force,
        })
    }
}

/// Rope tension \[N\] of crane `p` with `rope` at state `s` under accelerations `q_dd`,
/// from the payload's equation of motion along the rope: `m r_p'' = -T u + m (0, 0, -g)`
/// gives `T = m (g cx cy - u . r_p'')`, and with `r_p = (x, y, 0) + l u`, `u . u' = 0` and
/// `u . u'' = -|u'|^2`: `T = m (g cx cy - sx cy x'' - sy y'' - l'' + l (cy^2 th_x'^2 + th_y'^2))`.
/// At rest it is `m (g - l'')`: paying the rope out with acceleration `l''` unloads it.
/// `angles` are the state's rope angles.
pub fn rope_tension(
    p: &CraneParams,
    rope: &Rope,
    s: &State,
    angles: &RopeAngles,
    q_dd: &[f64; 4],
) -> f64 {
    let RopeAngles { sx, cx, sy, cy } = *angles;
    let (wx, wy) = (s[6], s[7]);
    let along_rope = sx * cy * q_dd[0] + sy * q_dd[1] + rope.acceleration;
    let centripetal = rope.length * (cy * cy * wx * wx + wy * wy);
    p.m * (p.g * cx * cy - along_rope + centripetal)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::kinematics::{hoisting_payload_velocity, rope_direction};
    use crate::crane::DriveInputs;
    use crate::math;

    /// A generic state with large angles and rates.
    const S: State = [0.3, -0.2, 0.6, -0.4, 0.5, -0.3, 0.8, -1.2];

    /// The residuals of the four equations exactly as DESIGN.md prints them.
    fn design_residuals(p: &CraneParams, s: &State, q_dd: &[f64; 4], f: [f64; 2]) -> [f64; 4] {
        let (m, l, g) = (p.m, p.l, p.g);
        let (sx, cx) = math::sin_cos(s[2]);
        let (sy, cy) = math::sin_cos(s[3]);
        let (wx, wy) = (s[6], s[7]);
        let [xdd, ydd, txdd, tydd] = *q_dd;
        [
            (p.m_x + m) * xdd + m * l * (cx * cy * txdd - sx * sy * tydd)
                - m * l * (sx * cy * (wx * wx + wy * wy) + 2.0 * cx * sy * wx * wy)
                - f[0],
            (p.m_y + m) * ydd + m * l * cy * tydd - m * l * sy * wy * wy - f[1],
            cx * xdd + l * cy * txdd - 2.0 * l * sy * wx * wy + g * sx,
            -sx * sy * xdd + cy * ydd + l * tydd + l * sy * cy * wx * wx + g * cx * sy,
        ]
    }

    #[test]
    fn forced_accelerations_satisfy_the_design_equations() {
        // Residuals vanish to rounding (forces ~1e4 N, so ~1e-10 absolute in rows 1-2).
        let p = CraneParams::default();
        let f = [1.2e4, -3.4e3];
        let acc = EquationsOfMotion::at(&p, &Rope::fixed(p.l), &S)
            .with_forces(f)
            .unwrap();
        for r in design_residuals(&p, &S, &acc.q_dd, f) {
            assert!(r.abs() < 1e-9, "residual {r:e}");
        }
    }

    #[test]
    fn kinematic_accelerations_satisfy_the_design_equations() {
        // The carts follow a exactly and the returned forces close rows 1-2.
        let p = CraneParams::default();
        let a = [0.105, -0.05];
        let acc = EquationsOfMotion::at(&p, &Rope::fixed(p.l), &S)
            .with_cart_accelerations(a)
            .unwrap();
        assert_eq!(&acc.q_dd[..2], &a);
        for r in design_residuals(&p, &S, &acc.q_dd, acc.force) {
            assert!(r.abs() < 1e-9, "residual {r:e}");
        }
    }

    #[test]
    fn the_two_solves_are_inverse_to_each_other() {
        // Feeding the forces of the kinematic solve back gives the same accelerations.
        let p = CraneParams::default();
        let eom = EquationsOfMotion::at(&p, &Rope::fixed(p.l), &S);
        let kin = eom.with_cart_accelerations([0.2, 0.1]).unwrap();
        let forced = eom.with_forces(kin.force).unwrap();
        for (a, b) in kin.q_dd.iter().zip(&forced.q_dd) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    /// Residuals of Newton's laws, independent of the Lagrangian: the payload
    /// `m r_p'' = -T u + m (0, 0, -g)` (relative to `m g`) and the carts, pulled by the rope
    /// towards the payload, `M_x x'' = f_x + T u_x`, `M_y y'' = f_y + T u_y` (relative to
    /// `m g`). `r_p''` is a central difference of the payload velocity along the motion
    /// (O(dt^2) ~ 1e-10 relative).
    fn newton_residuals(p: &CraneParams, hoist: &DriveInputs, acc: &Accelerations) -> [f64; 5] {
        let l0 = 3.1;
        let rope = |dt: f64| Rope::during_step(l0, hoist, dt);
        let dt = 1e-5;
        let velocity = |dt: f64| {
            let q = [0, 1, 2, 3].map(|i| S[i] + S[4 + i] * dt);
            let v = [0, 1, 2, 3].map(|i| S[4 + i] + acc.q_dd[i] * dt);
            hoisting_payload_velocity(&rope(dt), &q, &v)
        };
        let (plus, minus) = (velocity(dt), velocity(-dt));
        let r_dd = [0, 1, 2].map(|i| (plus[i] - minus[i]) / (2.0 * dt));
        let tension = rope_tension(p, &rope(0.0), &S, &RopeAngles::of(&S), &acc.q_dd);
        let u = rope_direction(&[S[0], S[1], S[2], S[3]]);
        let gravity = [0.0, 0.0, -p.g];
        let scale = p.m * p.g;
        let payload = [0, 1, 2].map(|i| (p.m * (r_dd[i] - gravity[i]) + tension * u[i]) / scale);
        [
            payload[0],
            payload[1],
            payload[2],
            (p.m_x * acc.q_dd[0] - acc.force[0] - tension * u[0]) / scale,
            (p.m_y * acc.q_dd[1] - acc.force[1] - tension * u[1]) / scale,
        ]
    }

    #[test]
    fn hoisting_accelerations_and_tension_obey_newtons_laws() {
        // Rope at 3.1 m paid out at 0.4 m/s, accelerating at -0.7 m/s^2, large angles and
        // rates: both solves must satisfy the five Newton equations with the tension of
        // rope_tension (a wrong hoisting term or tension leaves a residual of order
        // m l' theta' / (m g) ~ 0.1). Measured residuals below 1e-9.
        let p = CraneParams::default();
        let mut hoist = DriveInputs::default();
        hoist.value.l_dot = 0.4;
        hoist.slope.l_dot = -0.7;
        let eom = EquationsOfMotion::at(&p, &Rope::during_step(3.1, &hoist, 0.0), &S);
        let solves = [
            eom.with_forces([1.2e4, -3.4e3]).unwrap(),
            eom.with_cart_accelerations([0.105, -0.05]).unwrap(),
        ];
        for acc in solves {
            for r in newton_residuals(&p, &hoist, &acc) {
                assert!(r.abs() < 1e-8, "residual {r:e}");
            }
        }
    }

    #[test]
    fn the_tension_of_a_payload_at_rest_is_its_weight_less_the_paying_out() {
        // Rope vertical, nothing moving: T = m g = 68670 N; paying out at l'' = 0.5 m/s^2
        // (payload accelerating downwards) T = m (g - l'') = 7000 * 9.31 = 65170 N.
        let p = CraneParams::default();
        for (l_dd, expected) in [(0.0, 68_670.0), (0.5, 65_170.0)] {
            let rope = Rope {
                length: 4.0,
                rate: 0.3,
                acceleration: l_dd,
            };
            let acc = EquationsOfMotion::at(&p, &rope, &[0.0; 8])
                .with_forces([0.0, 0.0])
                .unwrap();
            let tension = rope_tension(&p, &rope, &[0.0; 8], &RopeAngles::of(&[0.0; 8]), &acc.q_dd);
            assert!((tension - expected).abs() < 1e-9, "T = {tension}");
        }
    }
}

//! The crane with a hook block and rigging (issue 15, the two-mode plant): the hook is a
//! point mass `m_hook` on the hoist rope of length `l(t)`, the payload a point mass `m` on
//! rigging of fixed length `l_rigging` below it, each pendulum with the two angles of the
//! single pendulum (`u(a) = (sin a_x cos a_y, sin a_y, -cos a_x cos a_y)`, DESIGN.md
//! section 2): a double spherical pendulum under the girder and trolley, two swing modes.
//!
//! **Derivation.** With `c = (x, y, 0)` the trolley, the hook is at `r_h = c + l u(theta)`
//! and the payload at `r_p = r_h + l_r u(phi)`. For coordinates
//! `q = [x, y, theta_x, theta_y, phi_x, phi_y]` each position has the Jacobian
//! `J_h = [E | l J(theta) | 0]`, `J_p = [E | l J(theta) | l_r J(phi)]` (`E` the horizontal
//! unit vectors, `J(a) = du/da`), and its acceleration is `J q'' + b` with the
//! velocity-product (and hoisting) terms
//! `b_h = l w(theta, theta') + 2 l' J(theta) theta' + l'' u(theta)` and
//! `b_p = b_h + l_r w(phi, phi')`, `w(a, a') = sum_jk d2u/da_j da_k a'_j a'_k`.
//! Lagrange's equations of the kinetic energy
//! `1/2 (M_x x'^2 + M_y y'^2) + 1/2 m_h |r_h'|^2 + 1/2 m |r_p'|^2` and the potential
//! `g (m_h z_h + m z_p)` with `l(t)` prescribed are then, in d'Alembert's form,
//!
//! ```text
//! M q'' = m_h J_h^T (g_vec - b_h) + m J_p^T (g_vec - b_p) + [f_x, f_y, 0, 0, 0, 0],
//! M = diag(M_x, M_y, 0, 0, 0, 0) + m_h J_h^T J_h + m J_p^T J_p,
//! ```
//!
//! with `g_vec = (0, 0, -g)`. For one mass on one rope this is exactly the single
//! pendulum of `dynamics` (whose rows are this form written out and solved by hand), which a
//! test checks; `M` has the same block form `[[A, B], [B^T, D]]` (carts, pendulums), with a
//! full 4x4 pendulum block `D` here, solved by Cholesky.
//!
//! **Modes.** Linearized about the vertical with the carts held, each plane is the planar
//! double pendulum: `det(K - w^2 M) = 0` with `M = [[(m_h + m) l^2, m l l_r], [m l l_r, m l_r^2]]`
//! and `K = diag((m_h + m) g l, m g l_r)` gives
//! `w^2 = g ((m_h + m)(l + l_r) -/+ sqrt((m_h + m)^2 (l + l_r)^2 - 4 m_h (m_h + m) l l_r)) / (2 m_h l l_r)`
//! ([`mode_frequencies`]).

use super::drive::{drive_forces, DriveMode, InputValues};
use super::kinematics::RopeAngles;
use super::params::CraneParams;
use super::rope::Rope;
use crate::validation::{check, RangeError};
use std::f64::consts::PI;

/// The state of the two-mode plant: `[x, y, theta_x, theta_y, phi_x, phi_y]` and their rates.
pub type TwoModeState = [f64; 12];

/// The hook block and the rigging below it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rigging {
    /// `m_hook` \[kg\]: the hook block, a point mass at the end of the hoist rope.
    pub m_hook: f64,
    /// `l_rigging` \[m\]: from the hook to the payload.
    pub l_rigging: f64,
}

impl Rigging {
    /// A hook of `m_hook` (> 0) with rigging of `l_rigging` (> 0), or the value out of range.
    pub fn new(m_hook: f64, l_rigging: f64) -> Result<Self, RangeError> {
        check(
            "m_hook",
            m_hook,
            "(0, inf) with rigging (l_rigging > 0)",
            |m| m > 0.0,
        )?;
        check(
            "l_rigging",
            l_rigging,
            "(0, inf) for a hook and rigging",
            |l| l > 0.0,
        )?;
        Ok(Self { m_hook, l_rigging })
    }
}

/// The small-swing frequencies \[Hz\] of the double pendulum with the carts held, lower
/// first: hook `m_hook` on a rope of `l`, payload `m` on rigging of `l_rigging`, gravity `g`.
pub fn mode_frequencies(m_hook: f64, m: f64, l: f64, l_rigging: f64, g: f64) -> [f64; 2] {
    let total = m_hook + m;
    let sum = total * (l + l_rigging);
    let root = (sum * sum - 4.0 * m_hook * total * l * l_rigging).sqrt();
    let denominator = 2.0 * m_hook * l * l_rigging;
    [sum - root, sum + root].map(|k| (g * k / denominator).sqrt() / (2.0 * PI))
}

/// The rope direction `u`, its Jacobian `J = du/da` (columns) and the velocity-product term
/// `w(a, a')` of a pendulum with angles `a` and rates `rates`.
fn link(angles: &RopeAngles, rates: [f64; 2]) -> ([f64; 3], [[f64; 3]; 2], [f64; 3]) {
    let RopeAngles { sx, cx, sy, cy } = *angles;
    let [wx, wy] = rates;
    let u = angles.direction();
    let jacobian = [[cx * cy, 0.0, sx * cy], [-sx * sy, cy, cx * sy]];
    // d2u/dax2 = -(sx cy, 0, -cx cy), d2u/dax day = (-cx sy, 0, -sx sy), d2u/day2 = -u.
    let xx = [-sx * cy, 0.0, cx * cy];
    let xy = [-cx * sy, 0.0, -sx * sy];
    let yy = [-u[0], -u[1], -u[2]];
    let w = [0, 1, 2].map(|i| xx[i] * wx * wx + 2.0 * xy[i] * wx * wy + yy[i] * wy * wy);
    (u, jacobian, w)
}

/// Where the hook and the payload are and how fast they move, from the definitions (not
/// from the mass matrix): `(r_h, r_p, v_h, v_p)`.
pub fn hook_and_payload(
    rigging: &Rigging,
    rope: &Rope,
    s: &TwoModeState,
) -> ([f64; 3], [f64; 3], [f64; 3], [f64; 3]) {
    let (theta, phi) = (RopeAngles::of(&s[0..4]), RopeAngles::new(s[4], s[5]));
    let (u, j, _) = link(&theta, [s[8], s[9]]);
    let (v, k, _) = link(&phi, [s[10], s[11]]);
    let (l, lr) = (rope.length, rigging.l_rigging);
    let r_h = [s[0] + l * u[0], s[1] + l * u[1], l * u[2]];
    let r_p = [0, 1, 2].map(|i| r_h[i] + lr * v[i]);
    let trolley = [s[6], s[7], 0.0];
    let v_h =
        [0, 1, 2].map(|i| trolley[i] + l * (j[0][i] * s[8] + j[1][i] * s[9]) + rope.rate * u[i]);
    let v_p = [0, 1, 2].map(|i| v_h[i] + lr * (k[0][i] * s[10] + k[1][i] * s[11]));
    (r_h, r_p, v_h, v_p)
}

/// Mechanical energy \[J\] of the carts, the hook and the payload (potential zero at the
/// trolley's height).
pub fn energy(p: &CraneParams, rigging: &Rigging, rope: &Rope, s: &TwoModeState) -> f64 {
    let (r_h, r_p, v_h, v_p) = hook_and_payload(rigging, rope, s);
    let square = |v: [f64; 3]| v.iter().map(|c| c * c).sum::<f64>();
    0.5 * (p.m_x * s[6] * s[6] + p.m_y * s[7] * s[7])
        + 0.5 * rigging.m_hook * square(v_h)
        + 0.5 * p.m * square(v_p)
        + p.g * (rigging.m_hook * r_h[2] + p.m * r_p[2])
}

/// Generalized momenta of the two cart coordinates \[kg m/s\]:
/// `[M_x x' + m_h x_h' + m x_p', M_y y' + m_h y_h' + m y_p']`. x and y are cyclic in the
/// Lagrangian (also while hoisting), so with zero drive force each is conserved.
pub fn momentum(p: &CraneParams, rigging: &Rigging, rope: &Rope, s: &TwoModeState) -> [f64; 2] {
    let (_, _, v_h, v_p) = hook_and_payload(rigging, rope, s);
    [0, 1].map(|i| [p.m_x, p.m_y][i] * s[6 + i] + rigging.m_hook * v_h[i] + p.m * v_p[i])
}

/// The equations of motion of the two-mode plant at one state, `M q'' = Q + [f, 0]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoModeEquations {
    mass: [[f64; 6]; 6],
    forces: [f64; 6],
    /// The hook's and the payload's Jacobians (rows x, y, z) and velocity-product terms.
    hook: ([[f64; 6]; 3], [f64; 3]),
    payload: ([[f64; 6]; 3], [f64; 3]),
    /// The hoist rope's direction, the masses on it and gravity.
    rope_direction: [f64; 3],
    m_hook: f64,
    m: f64,
    g: f64,
}

impl TwoModeEquations {
    /// Assemble the equations of crane `p` with `rigging` and the hoist `rope` at state `s`.
    pub fn at(p: &CraneParams, rigging: &Rigging, rope: &Rope, s: &TwoModeState) -> Self {
        let (theta, phi) = (RopeAngles::of(&s[0..4]), RopeAngles::new(s[4], s[5]));
        let (u, j, w_theta) = link(&theta, [s[8], s[9]]);
        let (_, k, w_phi) = link(&phi, [s[10], s[11]]);
        let (l, lr) = (rope.length, rigging.l_rigging);
        // Jacobian rows (x, y, z) over the six coordinates, of the hook and of the payload.
        let mut hook = [[0.0; 6]; 3];
        for (i, row) in hook.iter_mut().enumerate() {
            row[..2].copy_from_slice(&[f64::from(i == 0), f64::from(i == 1)]);
            row[2] = l * j[0][i];
            row[3] = l * j[1][i];
        }
        let mut payload = hook;
        for (i, row) in payload.iter_mut().enumerate() {
            row[4] = lr * k[0][i];
            row[5] = lr * k[1][i];
        }
        let b_hook: [f64; 3] = [0, 1, 2].map(|i| {
            l * w_theta[i]
                + 2.0 * rope.rate * (j[0][i] * s[8] + j[1][i] * s[9])
                + rope.acceleration * u[i]
        });
        let b_payload = [0, 1, 2].map(|i| b_hook[i] + lr * w_phi[i]);
        let mut mass = [[0.0; 6]; 6];
        mass[0][0] = p.m_x;
        mass[1][1] = p.m_y;
        let mut forces = [0.0; 6];
        for (jacobian, m, bias) in [(&hook, rigging.m_hook, b_hook), (&payload, p.m, b_payload)] {
            let pull = [-bias[0], -bias[1], -p.g - bias[2]];
            for a in 0..6 {
                for b in 0..6 {
                    mass[a][b] += m * (0..3).map(|i| jacobian[i][a] * jacobian[i][b]).sum::<f64>();
                }
                forces[a] += m * (0..3).map(|i| jacobian[i][a] * pull[i]).sum::<f64>();
            }
        }
        Self {
            mass,
            forces,
            hook: (hook, b_hook),
            payload: (payload, b_payload),
            rope_direction: u,
            m_hook: rigging.m_hook,
            m: p.m,
            g: p.g,
        }
    }

    /// The hoist rope's tension \[N\] under accelerations `q_dd`: the rope holds the hook
    /// and the payload (the rigging's pull is internal), so
    /// `T = u . ((m_h + m) g_vec - m_h r_h'' - m r_p'')`; `(m_h + m) g` at rest.
    pub fn rope_tension(&self, q_dd: &[f64; 6]) -> f64 {
        let acceleration = |(jacobian, bias): &([[f64; 6]; 3], [f64; 3]), i: usize| {
            (0..6).map(|c| jacobian[i][c] * q_dd[c]).sum::<f64>() + bias[i]
        };
        (0..3)
            .map(|i| {
                let weight = if i == 2 {
                    -(self.m_hook + self.m) * self.g
                } else {
                    0.0
                };
                self.rope_direction[i]
                    * (weight
                        - self.m_hook * acceleration(&self.hook, i)
                        - self.m * acceleration(&self.payload, i))
            })
            .sum()
    }

    /// `[x'', y'', theta_x'', theta_y'', phi_x'', phi_y'']` under drive forces `f`; `None`
    /// where `M` is not positive definite.
    pub fn with_forces(&self, f: [f64; 2]) -> Option<[f64; 6]> {
        let mut rhs = self.forces;
        rhs[0] += f[0];
        rhs[1] += f[1];
        cholesky_solve(self.mass, rhs)
    }

    /// The accelerations when the carts follow `a = [x'', y'']` exactly, and the drive
    /// forces that realise them; `None` where the pendulum block is not positive definite.
    pub fn with_cart_accelerations(&self, a: [f64; 2]) -> Option<([f64; 6], [f64; 2])> {
        let mut block = [[0.0; 4]; 4];
        let mut rhs = [0.0; 4];
        for r in 0..4 {
            block[r].copy_from_slice(&self.mass[r + 2][2..]);
            rhs[r] = self.forces[r + 2] - self.mass[r + 2][0] * a[0] - self.mass[r + 2][1] * a[1];
        }
        let angles = cholesky_solve(block, rhs)?;
        let q_dd = [a[0], a[1], angles[0], angles[1], angles[2], angles[3]];
        let force =
            [0, 1].map(|r| (0..6).map(|c| self.mass[r][c] * q_dd[c]).sum::<f64>() - self.forces[r]);
        Some((q_dd, force))
    }
}

/// The accelerations `q''` and the drive forces of crane `p` with `rigging` and the hoist
/// `rope` at state `s` in `mode` under inputs `u`, with the equations `eom` at that state;
/// `None` where they are singular.
pub fn accelerations(
    p: &CraneParams,
    mode: DriveMode,
    eom: &TwoModeEquations,
    s: &TwoModeState,
    u: &InputValues,
) -> Option<([f64; 6], [f64; 2])> {
    match drive_forces(p, mode, [s[0], s[1]], [s[6], s[7]], u) {
        Some(f) => Some((eom.with_forces(f)?, f)),
        None => eom.with_cart_accelerations([u.a_x, u.a_y]),
    }
}

/// `m^-1 b` for a symmetric positive definite `m` (Cholesky); `None` otherwise.
fn cholesky_solve<const N: usize>(m: [[f64; N]; N], b: [f64; N]) -> Option<[f64; N]> {
    let mut lower = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..=i {
            let sum: f64 = (0..j).map(|k| lower[i][k] * lower[j][k]).sum();
            if i == j {
                let d = m[i][i] - sum;
                if d.is_nan() || d <= 0.0 {
                    return None;
                }
                lower[i][i] = d.sqrt();
            } else {
                lower[i][j] = (m[i][j] - sum) / lower[j][j];
            }
        }
    }
    let mut y = [0.0; N];
    for i in 0..N {
        let sum: f64 = (0..i).map(|k| lower[i][k] * y[k]).sum();
        y[i] = (b[i] - sum) / lower[i][i];
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let sum: f64 = (i + 1..N).map(|k| lower[k][i] * x[k]).sum();
        x[i] = (y[i] - sum) / lower[i][i];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::dynamics::EquationsOfMotion;
    use crate::crane::State;
    use crate::ode::DormandPrince;

    /// The paper's crane with a hook of 10 % of the payload on 1 m of rigging.
    fn plant() -> (CraneParams, Rigging) {
        (CraneParams::default(), Rigging::new(700.0, 1.0).unwrap())
    }

    /// A generic state with large angles and rates.
    const S: TwoModeState = [
        0.3, -0.2, 0.5, -0.3, 0.7, 0.2, 0.4, -0.6, 0.8, -1.1, -0.5, 0.9,
    ];

    /// The single pendulum's accelerations for payload `m` at the hook's angles and rates.
    fn single(p: &CraneParams, m: f64, s: &TwoModeState, f: [f64; 2]) -> [f64; 4] {
        let p = CraneParams { m, ..*p };
        let single: State = [s[0], s[1], s[2], s[3], s[6], s[7], s[8], s[9]];
        let eom = EquationsOfMotion::at(&p, &Rope::fixed(p.l), &single);
        eom.with_forces(f).unwrap().q_dd
    }

    fn assert_close(a: &[f64], b: &[f64], tol: f64) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= tol * y.abs().max(1.0), "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn as_the_rigging_vanishes_hook_and_payload_swing_as_one_pendulum() {
        // The payload at the hook (phi = theta, same rates) on rigging of 1e-7 m: the carts
        // and the hoist rope move as the single pendulum of mass m_hook + m, to O(l_r).
        let (p, _) = plant();
        let rigging = Rigging::new(700.0, 1e-7).unwrap();
        let mut s = S;
        s[4] = s[2];
        s[5] = s[3];
        s[10] = s[8];
        s[11] = s[9];
        let f = [1.2e4, -3.4e3];
        let q_dd = TwoModeEquations::at(&p, &rigging, &Rope::fixed(p.l), &s)
            .with_forces(f)
            .unwrap();
        assert_close(&q_dd[..4], &single(&p, 7700.0, &s, f), 1e-5);
    }

    #[test]
    fn a_heavy_hook_swings_as_the_single_pendulum_of_its_mass() {
        // A payload 1e-9 of the hook changes nothing but its own swing.
        let (p, _) = plant();
        let p = CraneParams { m: 1e-3, ..p };
        let rigging = Rigging::new(1e6, 1.0).unwrap();
        let f = [1.2e4, -3.4e3];
        let q_dd = TwoModeEquations::at(&p, &rigging, &Rope::fixed(p.l), &S)
            .with_forces(f)
            .unwrap();
        assert_close(&q_dd[..4], &single(&p, 1e6, &S, f), 1e-8);
    }

    #[test]
    fn the_kinematic_solution_and_its_forces_satisfy_the_forced_equations() {
        let (p, rigging) = plant();
        let eom = TwoModeEquations::at(&p, &rigging, &Rope::fixed(p.l), &S);
        let (q_dd, force) = eom.with_cart_accelerations([0.105, -0.05]).unwrap();
        assert_close(&eom.with_forces(force).unwrap(), &q_dd, 1e-10);
    }

    /// The rates of the free plant (no drive force, fixed rope).
    fn free<'a>(
        p: &'a CraneParams,
        rigging: &'a Rigging,
    ) -> impl FnMut(f64, &TwoModeState) -> TwoModeState + 'a {
        move |_, s| {
            let q_dd = TwoModeEquations::at(p, rigging, &Rope::fixed(p.l), s)
                .with_forces([0.0; 2])
                .unwrap();
            let mut rates = [0.0; 12];
            rates[..6].copy_from_slice(&s[6..]);
            rates[6..].copy_from_slice(&q_dd);
            rates
        }
    }

    #[test]
    fn free_swing_conserves_energy_and_horizontal_momentum() {
        // 20 s of large two-mode swing with no drive force: E (from the positions and
        // velocities, not the mass matrix) and the horizontal momentum stay constant.
        let (p, rigging) = plant();
        let rope = Rope::fixed(p.l);
        let momentum = |s: &TwoModeState| momentum(&p, &rigging, &rope, s);
        let start = S;
        let solver = DormandPrince::new(1e-11, 1e-12).unwrap();
        let end = solver
            .integrate(free(&p, &rigging), 0.0, &start, 20.0, None)
            .unwrap()
            .state;
        let (e0, e1) = (
            energy(&p, &rigging, &rope, &start),
            energy(&p, &rigging, &rope, &end),
        );
        assert!((e1 - e0).abs() <= 1e-8 * e0.abs(), "{e0} -> {e1}");
        assert_close(&momentum(&end), &momentum(&start), 1e-8);
    }

    #[test]
    fn the_linearized_modes_are_the_double_pendulums() {
        // Numerical linearization of the equations about the vertical with the carts held:
        // K = -dQ/dq over the x-plane angles (theta_x, phi_x), M the pendulum block; the
        // roots of det(K - w^2 M) against the closed form of mode_frequencies.
        let (p, rigging) = plant();
        let rope = Rope::fixed(p.l);
        let at = |s: &TwoModeState| TwoModeEquations::at(&p, &rigging, &rope, s);
        let rest = at(&[0.0; 12]);
        let h = 1e-7;
        let stiffness = |coordinate: usize| {
            let mut s = [0.0; 12];
            s[coordinate] = h;
            let moved = at(&s);
            [2, 4].map(|row| -(moved.forces[row] - rest.forces[row]) / h)
        };
        let (k_theta, k_phi) = (stiffness(2), stiffness(4));
        let m = [
            [rest.mass[2][2], rest.mass[2][4]],
            [rest.mass[4][2], rest.mass[4][4]],
        ];
        let k = [[k_theta[0], k_phi[0]], [k_theta[1], k_phi[1]]];
        // det(K - w2 M) = a w2^2 + b w2 + c.
        let a = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let b = -(k[0][0] * m[1][1] + k[1][1] * m[0][0] - k[0][1] * m[1][0] - k[1][0] * m[0][1]);
        let c = k[0][0] * k[1][1] - k[0][1] * k[1][0];
        let root = (b * b - 4.0 * a * c).sqrt();
        let numeric = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
            .map(|w2: f64| w2.sqrt() / (2.0 * PI));
        let closed = mode_frequencies(700.0, p.m, p.l, 1.0, p.g);
        assert_close(&numeric, &closed, 1e-6);
        // 0.269 and 1.938 Hz for the 2.5 m rope, 1 m of rigging and a 10 % hook: the first
        // mode near the 3.5 m pendulum's 0.2665 Hz, the second a fast swing of the light hook.
        assert!(
            (closed[0] - 0.2690).abs() < 1e-4 && (closed[1] - 1.9376).abs() < 1e-4,
            "{closed:?}"
        );
        let pendulum = |l: f64| (p.g / l).sqrt() / (2.0 * PI);
        assert!(closed[0] < pendulum(p.l + 1.0) * 1.01 && closed[0] > pendulum(p.l + 1.0));
    }

    #[test]
    fn bad_hooks_and_rigging_are_refused_by_name() {
        assert_eq!(Rigging::new(0.0, 1.0).unwrap_err().name, "m_hook");
        assert_eq!(Rigging::new(-5.0, 1.0).unwrap_err().name, "m_hook");
        assert_eq!(Rigging::new(700.0, 0.0).unwrap_err().name, "l_rigging");
        assert_eq!(Rigging::new(700.0, f64::NAN).unwrap_err().name, "l_rigging");
    }
}

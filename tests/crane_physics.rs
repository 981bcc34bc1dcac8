//! Physics checks of the crane model and its integrators (DESIGN.md section 2): conservation
//! laws, pendulum periods, residual swing against the linear model's closed form, agreement
//! with the small-angle model, RK4's order, independence of the communication step, parameter
//! validation and failure handling.
// Inputs and reference values here may use the platform's libm (clippy.toml).
#![allow(clippy::disallowed_methods)]

use antisway::crane::kinematics::{payload_position, payload_velocity};
use antisway::crane::{
    Crane, CraneError, CraneParams, DriveInputs, DriveMode, InputValues, Solver, State,
};
use antisway::ode::{DormandPrince, OdeError};
use std::f64::consts::{PI, TAU};

/// Dormand-Prince with `rtol = atol = tol`.
fn dp(tol: f64) -> Solver {
    Solver::DormandPrince {
        rtol: tol,
        atol: tol,
    }
}

/// A crane with default data, the given initial angles, mode and solver.
fn crane(theta_x_0: f64, theta_y_0: f64, mode: DriveMode, solver: Solver) -> Crane {
    let params = CraneParams {
        theta_x_0,
        theta_y_0,
        ..Default::default()
    };
    Crane::new(params, mode, solver, 0.0).unwrap()
}

/// Replace the rates of `c`'s state with `rates` (a saved state vector edited and restored).
fn set_rates(c: &mut Crane, rates: [f64; 4]) {
    let mut v = c.state_vector();
    v[5..9].copy_from_slice(&rates);
    c.restore(&v).unwrap();
}

/// The state after advancing `c` to `t_end` in steps of `h` with inputs held at zero.
fn free_run(c: &mut Crane, h: f64, t_end: f64) -> State {
    while c.time() < t_end - 1e-9 {
        let step = h.min(t_end - c.time());
        c.advance(step, &DriveInputs::default()).unwrap();
    }
    *c.state()
}

/// Largest absolute component difference of two states.
fn max_diff(a: &State, b: &State) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Conservation of `E`, `p_x`, `p_y` with zero drive force from large angles and rates:
/// the largest drift of E relative to the swing energy `E0 - E_rest` (`E_rest = -m g l`)
/// and of the momenta relative to the payload momentum scale `m l sqrt(g/l)`, sampled
/// every 0.1 s over 30 s.
fn conservation_drift(solver: Solver) -> (f64, f64) {
    let mut c = crane(0.6, -0.4, DriveMode::Force, solver);
    set_rates(&mut c, [0.3, -0.2, 0.5, 0.4]);
    let p = *c.params();
    let none = DriveInputs::default();
    let (e0, m0) = (c.outputs(&none).energy, c.momentum(&none));
    let swing = e0 + p.m * p.g * p.l;
    let momentum_scale = p.m * p.l * p.omega_n();
    let (mut de, mut dp) = (0.0f64, 0.0f64);
    for _ in 0..300 {
        c.advance(0.1, &DriveInputs::default()).unwrap();
        de = de.max(((c.outputs(&none).energy - e0) / swing).abs());
        let m = c.momentum(&none);
        dp = dp.max((m[0] - m0[0]).abs().max((m[1] - m0[1]).abs()) / momentum_scale);
    }
    (de, dp)
}

#[test]
fn energy_and_momenta_are_conserved_with_dormand_prince() {
    // With f = 0 the Lagrangian has no explicit time and x, y are cyclic, so E = T + V,
    // p_x = M_x x' + m x_p' and p_y = M_y y' + m y_p' are exact invariants. The girder and
    // the trolley are separate bodies: the payload's y-motion pairs with M_y only, its
    // x-motion with M_x only, and there is no total momentum M_x x' + M_y y' of any meaning.
    // DP at rtol = 1e-10 (atol = 1e-12) keeps each local error near 1e-10 of the state; the
    // energy error then grows linearly, ~4e-11 per second over ~3700 steps, so 30 s must stay
    // below 1e-8 (measured: E 1.2e-9, p 1.5e-11).
    let solver = Solver::DormandPrince {
        rtol: 1e-10,
        atol: 1e-12,
    };
    let (de, dp) = conservation_drift(solver);
    println!("DP 1e-10: energy drift {de:.2e}, momentum drift {dp:.2e}");
    assert!(de < 1e-8, "energy drift {de:e}");
    assert!(dp < 1e-8, "momentum drift {dp:e}");
}

#[test]
fn energy_and_momenta_are_conserved_with_rk4() {
    // RK4's local error is ~ (omega h)^5 / 120 per step relative to the motion; the fastest
    // mode here (trolley-pendulum, sqrt(g/l (1 + m/M_y)) = 4.2 rad/s) gives
    // (4.2e-3)^5 / 120 ~ 1e-14 per step, at most ~3e-10 after 30000 steps. The energy error
    // does not drift but oscillates, bounded, and scales as h_int^4. Measured: energy 3.6e-12,
    // momentum 2.7e-12 at 1 ms (energy 6.2e-11 at 2 ms, 1.5e-9 at 4 ms), so the bound 1e-10
    // holds with a factor 28 and fails once h_int grows beyond ~2.5 ms.
    let (de, dp) = conservation_drift(Solver::Rk4 { h_int: 1e-3 });
    println!("RK4 1 ms: energy drift {de:.2e}, momentum drift {dp:.2e}");
    assert!(de < 1e-10, "energy drift {de:e}");
    assert!(dp < 1e-10, "momentum drift {dp:e}");
}

/// Angular momentum of girder, trolley and payload about the vertical through the origin.
fn vertical_angular_momentum(p: &CraneParams, s: &State) -> f64 {
    let (q, v) = ([s[0], s[1], s[2], s[3]], [s[4], s[5], s[6], s[7]]);
    let (r, w) = (payload_position(p.l, &q), payload_velocity(p.l, &q, &v));
    // A cart at (x, y) moving along one axis only: M_x (x * 0 - y x') + M_y (x y' - y * 0).
    -p.m_x * s[1] * s[4] + p.m_y * s[0] * s[5] + p.m * (r[0] * w[1] - r[1] * w[0])
}

#[test]
fn vertical_angular_momentum_is_conserved_only_for_equal_cart_masses() {
    // With M_x = M_y the cart energy 1/2 M (x'^2 + y'^2), the payload and gravity are all
    // invariant under rotation about the vertical, so L_z is conserved: this exercises every
    // coupling term of the spherical-pendulum equations at once. With the paper's unequal
    // masses it is not (measured drift relative to m l^2 sqrt(g/l): 2.4e-10 vs 0.47).
    let drift = |m_y: f64| {
        let params = CraneParams {
            m_y,
            theta_x_0: 0.6,
            theta_y_0: -0.4,
            x_0: 1.0,
            y_0: -0.5,
            ..Default::default()
        };
        let mut c = Crane::new(params, DriveMode::Force, dp(1e-10), 0.0).unwrap();
        set_rates(&mut c, [0.3, -0.2, 0.5, 0.4]);
        let l0 = vertical_angular_momentum(&params, c.state());
        let scale = params.m * params.l * params.l * params.omega_n();
        let mut worst = 0.0f64;
        for _ in 0..100 {
            c.advance(0.1, &DriveInputs::default()).unwrap();
            worst = worst.max((vertical_angular_momentum(&params, c.state()) - l0).abs() / scale);
        }
        worst
    };
    let (equal, unequal) = (drift(10_000.0), drift(2_000.0));
    println!("L_z drift: M_x = M_y {equal:.2e}, paper masses {unequal:.2e}");
    assert!(equal < 1e-8, "L_z drift {equal:e}");
    assert!(unequal > 1e-3, "L_z drift {unequal:e}");
}

#[test]
fn work_of_a_constant_force_equals_the_energy_gained() {
    // dE/dt = f . (x', y'), so for constant forces E(t) - E(0) = f_x (x - x_0) + f_y (y - y_0)
    // exactly: this checks where the drive forces enter the equations. Measured mismatch
    // 1.6e-9 relative to the work done (25.5 kJ), DP at 1e-10.
    let mut c = crane(0.3, -0.2, DriveMode::Force, dp(1e-10));
    let u = InputValues {
        f_x: 2_000.0,
        f_y: -1_500.0,
        ..Default::default()
    };
    let e0 = c.outputs(&DriveInputs::held(u)).energy;
    for _ in 0..100 {
        c.advance(0.1, &DriveInputs::held(u)).unwrap();
    }
    let o = c.outputs(&DriveInputs::held(u));
    let work = u.f_x * o.x + u.f_y * o.y;
    let mismatch = ((o.energy - e0) - work).abs() / work.abs();
    println!("work-energy mismatch {mismatch:.2e} (work {work:.1} J)");
    assert_eq!((o.force_x, o.force_y), (u.f_x, u.f_y));
    assert!(mismatch < 1e-8, "mismatch {mismatch:e}");
}

/// One sampled point of a signal with its derivative.
#[derive(Clone, Copy)]
struct Sample {
    t: f64,
    value: f64,
    rate: f64,
}

/// The upward zero crossing between two samples, from the cubic Hermite interpolant
/// (fourth-order accurate in the sample spacing), found by bisection.
fn hermite_crossing(a: Sample, b: Sample) -> f64 {
    let h = b.t - a.t;
    let at = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * a.value
            + (s3 - 2.0 * s2 + s) * h * a.rate
            + (-2.0 * s3 + 3.0 * s2) * b.value
            + (s3 - s2) * h * b.rate
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    a.t + h * 0.5 * (lo + hi)
}

/// The mean period of the upward zero crossings of theta_x (axis 0) or theta_y (axis 1)
/// of a crane whose carts are held (kinematic mode, a = 0), over `periods` periods.
fn held_cart_period(theta_0: f64, axis: usize, periods: usize) -> f64 {
    let (tx, ty) = if axis == 0 {
        (theta_0, 0.0)
    } else {
        (0.0, theta_0)
    };
    let mut c = crane(tx, ty, DriveMode::Kinematic, dp(1e-12));
    let sample = |c: &Crane| Sample {
        t: c.time(),
        value: c.state()[2 + axis],
        rate: c.state()[6 + axis],
    };
    let mut crossings = Vec::new();
    let mut prev = sample(&c);
    while crossings.len() <= periods {
        c.advance(0.01, &DriveInputs::default()).unwrap();
        let now = sample(&c);
        if prev.value < 0.0 && now.value >= 0.0 {
            crossings.push(hermite_crossing(prev, now));
        }
        prev = now;
    }
    (crossings[periods] - crossings[0]) / periods as f64
}

#[test]
fn small_angle_period_with_the_cart_held_is_two_pi_sqrt_l_over_g() {
    // At 1 mrad the nonlinear period exceeds 2 pi sqrt(l/g) = 3.1718 s by theta_0^2 / 16 =
    // 6.25e-8 relative, far below the 1e-6 asked for. Measured: 6.25e-8 for both angles,
    // exactly the amplitude correction (Hermite-interpolated crossings at 10 ms steps).
    let p = CraneParams::default();
    let t0 = TAU / p.omega_n();
    for axis in [0, 1] {
        let rel = (held_cart_period(1e-3, axis, 10) - t0).abs() / t0;
        println!("axis {axis}: small-angle period relative error {rel:.2e}");
        assert!(rel < 1e-6, "axis {axis}: {rel:e}");
    }
}

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    for _ in 0..30 {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    PI / (2.0 * a)
}

#[test]
fn large_angle_period_is_the_exact_pendulum_period() {
    // With the cart held and one angle zero, each pendulum row reduces to l th'' + g sin th
    // = 0, whose period is 4 sqrt(l/g) K(sin(theta_0 / 2)): 3.3179 s at 0.6 rad, 4.6% above
    // the small-angle value. Measured error 6.2e-13 relative for both angles.
    let p = CraneParams::default();
    let exact = 4.0 / p.omega_n() * elliptic_k((0.3f64).sin());
    for axis in [0, 1] {
        let rel = (held_cart_period(0.6, axis, 3) - exact).abs() / exact;
        println!("axis {axis}: 0.6 rad period relative error {rel:.2e}");
        assert!(rel < 1e-8, "axis {axis}: {rel:e}");
    }
}

/// A trapezoidal-velocity move's acceleration: +a for t_a, 0 for t_c, -a for t_a.
#[derive(Clone, Copy)]
struct Pulse {
    a: f64,
    t_a: f64,
    t_c: f64,
}

impl Pulse {
    /// The acceleration at time t.
    fn at(&self, t: f64) -> f64 {
        if t < self.t_a {
            self.a
        } else if t < self.t_a + self.t_c {
            0.0
        } else if t < 2.0 * self.t_a + self.t_c {
            -self.a
        } else {
            0.0
        }
    }

    /// Residual swing amplitude of the linear model l th'' + g th = -a(t) after the move:
    /// (a/g) |2 sin(omega t_a / 2)| |2 sin(omega (t_a + t_c) / 2)|.
    fn residual(&self, g: f64, omega: f64) -> f64 {
        self.a / g
            * (2.0 * (omega * self.t_a / 2.0).sin()).abs()
            * (2.0 * (omega * (self.t_a + self.t_c) / 2.0).sin()).abs()
    }
}

#[test]
fn residual_swing_after_a_trapezoidal_move_matches_the_linear_closed_form() {
    // Kinematic mode, both axes moving together with different profiles; the step grid
    // (10 ms) contains every switching time, and each step uses the acceleration at its
    // midpoint. The residual amplitude sqrt(th^2 + (th'/omega)^2) after the move must match
    // the closed form to 0.5%: at a ~ 0.01 m/s^2 the swing is ~3 mrad, so the nonlinear
    // terms change it by ~1e-5 relative. Measured: x 3.7e-6, y 5.1e-6 relative.
    let x = Pulse {
        a: 0.01,
        t_a: 2.0,
        t_c: 3.0,
    };
    let y = Pulse {
        a: 0.008,
        t_a: 1.5,
        t_c: 4.0,
    };
    let mut c = crane(0.0, 0.0, DriveMode::Kinematic, dp(1e-10));
    let p = *c.params();
    let omega = p.omega_n();
    for i in 0..1000 {
        let mid = (i as f64 + 0.5) * 0.01;
        let u = InputValues {
            a_x: x.at(mid),
            a_y: y.at(mid),
            ..Default::default()
        };
        c.advance(0.01, &DriveInputs::held(u)).unwrap();
    }
    let s = c.state();
    for (axis, pulse) in [(0, x), (1, y)] {
        let amplitude = s[2 + axis].hypot(s[6 + axis] / omega);
        let expected = pulse.residual(p.g, omega);
        let rel = (amplitude - expected).abs() / expected;
        println!(
            "axis {axis}: residual {amplitude:.6e} rad, closed form {expected:.6e}, rel {rel:.1e}"
        );
        assert!(rel < 5e-3, "axis {axis}: {rel:e}");
    }
}

/// The paper's linear model of one axis under the PD drive, state [x, th, x', th']:
/// (M + m) x'' + m l th'' = f, x'' + l th'' + g th = 0, f = K_p (r - x) - K_d x'.
fn linear_axis(
    p: &CraneParams,
    mass: f64,
    k_p: f64,
    k_d: f64,
    r: f64,
) -> impl Fn(f64, &[f64; 4]) -> [f64; 4] {
    let (m, l, g) = (p.m, p.l, p.g);
    move |_, s| {
        let f = k_p * (r - s[0]) - k_d * s[2];
        let x_dd = (f + m * g * s[1]) / mass;
        [s[2], s[3], x_dd, -(x_dd + g * s[1]) / l]
    }
}

/// Largest deviation of the nonlinear crane from the linear model (x and theta of both
/// axes, each relative to its largest magnitude) over 10 s after position-reference steps
/// of `r = [r_x, r_y]`.
fn nonlinear_vs_linear(r: [f64; 2]) -> f64 {
    let mut c = crane(0.0, 0.0, DriveMode::Position, dp(1e-12));
    let p = *c.params();
    let u = DriveInputs::held(InputValues {
        x_ref: r[0],
        y_ref: r[1],
        ..Default::default()
    });
    let axes = [
        linear_axis(&p, p.m_x, p.k_p_x, p.k_d_x, r[0]),
        linear_axis(&p, p.m_y, p.k_p_y, p.k_d_y, r[1]),
    ];
    let integrator = DormandPrince::new(1e-12, 1e-15).unwrap();
    let mut lin = [[0.0; 4]; 2];
    let mut steps = [None; 2];
    let (mut dev, mut peak) = ([0.0f64; 4], [0.0f64; 4]);
    for i in 0..200 {
        c.advance(0.05, &u).unwrap();
        for a in 0..2 {
            let out = integrator
                .integrate(&axes[a], i as f64 * 0.05, &lin[a], 0.05, steps[a])
                .unwrap();
            (lin[a], steps[a]) = (out.state, out.next_step);
            let s = c.state();
            for (k, (nl, li)) in [(s[a], lin[a][0]), (s[2 + a], lin[a][1])]
                .into_iter()
                .enumerate()
            {
                dev[2 * a + k] = dev[2 * a + k].max((nl - li).abs());
                peak[2 * a + k] = peak[2 * a + k].max(li.abs());
            }
        }
    }
    dev.iter()
        .zip(&peak)
        .map(|(d, p)| d / p)
        .fold(0.0, f64::max)
}

#[test]
fn small_amplitude_response_matches_the_linear_model() {
    // Reference steps of 1 cm (x) and -0.5 cm (y) swing the rope by ~4 mrad; the nonlinear
    // terms are of relative size theta^2 ~ 1.5e-5 (measured deviation 2.9e-5), and ten
    // times the amplitude gives a hundred times the deviation (measured ratio 100.0): the
    // difference is the nonlinearity, not a modelling mismatch or integration error.
    let small = nonlinear_vs_linear([1e-2, -5e-3]);
    let large = nonlinear_vs_linear([1e-1, -5e-2]);
    println!(
        "nonlinear vs linear: {small:.2e} at 1 cm, {large:.2e} at 10 cm, ratio {:.1}",
        large / small
    );
    assert!(small < 1e-4, "deviation {small:e}");
    assert!(
        (50.0..200.0).contains(&(large / small)),
        "ratio {}",
        large / small
    );
}

#[test]
fn rk4_error_shrinks_as_the_fourth_power_of_h_int() {
    // Free swing from large angles and rates over 5 s, against DP at rtol = atol = 1e-12:
    // halving h_int must divide the error by 2^4 = 16 (within [12, 20]). Measured errors
    // 1.47e-5, 9.2e-7, 5.7e-8 at 20, 10, 5 ms: ratios 15.99, 16.01.
    let start = |solver| {
        let mut c = crane(0.6, -0.4, DriveMode::Force, solver);
        set_rates(&mut c, [0.3, -0.2, 0.5, 0.4]);
        c
    };
    let reference = free_run(&mut start(dp(1e-12)), 0.1, 5.0);
    let errors: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h_int| {
            max_diff(
                &free_run(&mut start(Solver::Rk4 { h_int }), 0.1, 5.0),
                &reference,
            )
        })
        .collect();
    let ratios = [errors[0] / errors[1], errors[1] / errors[2]];
    println!("RK4 errors {errors:?}, ratios {ratios:?}");
    for r in ratios {
        assert!((12.0..20.0).contains(&r), "ratio {r}");
    }
}

/// A tiny deterministic PRNG (xorshift64) for reproducible random step sizes.
struct XorShift(u64);

impl XorShift {
    /// A uniform number in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Follow reference ramps (0.5 m/s in x, -0.25 m/s in y, given as slopes so the input is
/// the same signal for any step size) in position mode for 5 s with communication steps
/// from `steps`; the final state.
fn ramp_run(solver: Solver, mut steps: impl FnMut() -> f64) -> State {
    let mut c = crane(0.0, 0.0, DriveMode::Position, solver);
    let t_end = 5.0;
    while c.time() < t_end - 1e-12 {
        let t = c.time();
        let h = steps().min(t_end - t);
        let u = DriveInputs {
            value: InputValues {
                x_ref: 0.5 * t,
                y_ref: -0.25 * t,
                ..Default::default()
            },
            slope: InputValues {
                x_ref: 0.5,
                y_ref: -0.25,
                ..Default::default()
            },
        };
        c.advance(h, &u).unwrap();
    }
    *c.state()
}

/// The final states for steps of 1 ms, 10 ms, 0.1 s and random steps in [0.5, 50) ms.
fn step_size_runs(solver: Solver) -> [State; 4] {
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    [
        ramp_run(solver, || 1e-3),
        ramp_run(solver, || 1e-2),
        ramp_run(solver, || 0.1),
        ramp_run(solver, || 5e-4 + 0.0495 * rng.next()),
    ]
}

#[test]
fn dormand_prince_results_do_not_depend_on_the_communication_step() {
    // Each run has its own step grid under the same error control (rtol = atol = 1e-9);
    // all must agree to the accumulated tolerance (positions reach 2.5 m, so a local error
    // of ~2.5e-9 per step over a few hundred steps: bound 1e-8; measured 1.3e-10).
    let runs = step_size_runs(dp(1e-9));
    let worst = runs[1..]
        .iter()
        .map(|r| max_diff(r, &runs[0]))
        .fold(0.0, f64::max);
    println!("DP: largest difference between communication step sizes {worst:.2e}");
    assert!(worst < 1e-8, "difference {worst:e}");
}

#[test]
fn rk4_results_do_not_depend_on_the_communication_step() {
    // With h_int = 1 ms, steps of 1 ms, 10 ms and 0.1 s share the sub-step grid and agree to
    // rounding (measured 3.2e-14). Random steps cut a short sub-step at every communication
    // point, a different grid: they differ by RK4's own error, which is bounded by twice
    // the error of the uniform grid against a tight DP reference (measured 1.9e-14 vs an
    // RK4 error of 7.4e-13).
    let runs = step_size_runs(Solver::Rk4 { h_int: 1e-3 });
    let reference = ramp_run(dp(1e-12), || 0.1);
    let uniform = max_diff(&runs[1], &runs[0]).max(max_diff(&runs[2], &runs[0]));
    let random = max_diff(&runs[3], &runs[0]);
    let rk4_error = max_diff(&runs[0], &reference);
    println!("RK4: uniform grids differ by {uniform:.1e}, random by {random:.1e}; RK4 error {rk4_error:.1e}");
    assert!(uniform < 1e-12, "uniform {uniform:e}");
    assert!(
        random < 2.0 * rk4_error + 1e-12,
        "random {random:e}, RK4 error {rk4_error:e}"
    );
}

#[test]
fn a_restored_state_continues_bit_for_bit() {
    // Saving after 10 steps and continuing from the restored vector in a fresh crane gives
    // exactly the state of the uninterrupted run, including the DP step size it carries.
    for solver in [dp(1e-8), Solver::Rk4 { h_int: 3e-3 }] {
        let u = DriveInputs::held(InputValues {
            x_ref: 1.0,
            y_ref: 0.5,
            ..Default::default()
        });
        let mut a = crane(0.1, 0.05, DriveMode::Position, solver);
        for _ in 0..10 {
            a.advance(0.07, &u).unwrap();
        }
        let saved = a.state_vector();
        for _ in 0..10 {
            a.advance(0.07, &u).unwrap();
        }
        let mut b = crane(0.0, 0.0, DriveMode::Position, solver);
        b.restore(&saved).unwrap();
        for _ in 0..10 {
            b.advance(0.07, &u).unwrap();
        }
        assert_eq!(a.state_vector(), b.state_vector(), "{solver:?}");
    }
}

#[test]
fn bad_parameters_are_refused_by_name() {
    type Edit = fn(&mut CraneParams, f64);
    let edits: [(&str, Edit, &[f64]); 14] = [
        ("M_x", |p, v| p.m_x = v, &[0.0, -1.0]),
        ("M_y", |p, v| p.m_y = v, &[0.0, -1.0]),
        ("m", |p, v| p.m = v, &[0.0, -1.0]),
        ("l", |p, v| p.l = v, &[0.0, -2.5]),
        ("g", |p, v| p.g = v, &[0.0, -9.81]),
        ("K_p_x", |p, v| p.k_p_x = v, &[-1.0]),
        ("K_d_x", |p, v| p.k_d_x = v, &[-1.0]),
        ("K_p_y", |p, v| p.k_p_y = v, &[-1.0]),
        ("K_d_y", |p, v| p.k_d_y = v, &[-1.0]),
        (
            "f_max",
            |p, v| p.f_max = Some(v),
            &[0.0, -1.0, f64::NEG_INFINITY],
        ),
        ("x_0", |p, v| p.x_0 = v, &[]),
        ("y_0", |p, v| p.y_0 = v, &[]),
        ("theta_x_0", |p, v| p.theta_x_0 = v, &[PI / 2.0, -2.0]),
        ("theta_y_0", |p, v| p.theta_y_0 = v, &[-PI / 2.0, 2.0]),
    ];
    let non_finite = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    for (name, edit, bad) in edits {
        // f_max = +inf means "no limit" and is allowed.
        let bad = bad.iter().chain(
            non_finite
                .iter()
                .filter(|v| !(name == "f_max" && **v == f64::INFINITY)),
        );
        for &v in bad {
            let mut p = CraneParams::default();
            edit(&mut p, v);
            let err = Crane::new(p, DriveMode::Position, dp(1e-8), 0.0).unwrap_err();
            assert_eq!(err.name, name, "{name} = {v}");
        }
    }
    let solvers = [
        ("h_int", Solver::Rk4 { h_int: 0.0 }),
        ("h_int", Solver::Rk4 { h_int: f64::NAN }),
        (
            "rtol",
            Solver::DormandPrince {
                rtol: -1e-6,
                atol: 1e-6,
            },
        ),
        (
            "rtol",
            Solver::DormandPrince {
                rtol: f64::INFINITY,
                atol: 1e-6,
            },
        ),
        (
            "atol",
            Solver::DormandPrince {
                rtol: 1e-6,
                atol: 0.0,
            },
        ),
        (
            "rtol",
            Solver::Dop853 {
                rtol: 0.0,
                atol: 1e-6,
            },
        ),
        (
            "atol",
            Solver::Dop853 {
                rtol: 1e-6,
                atol: f64::NAN,
            },
        ),
    ];
    for (name, solver) in solvers {
        assert_eq!(solver.validate().unwrap_err().name, name);
        let err = Crane::new(CraneParams::default(), DriveMode::Force, solver, 0.0).unwrap_err();
        assert_eq!(err.name, name);
    }
    let err = Crane::new(CraneParams::default(), DriveMode::Force, dp(1e-8), f64::NAN);
    assert_eq!(err.unwrap_err().name, "startTime");
}

#[test]
fn a_failed_step_leaves_the_crane_unchanged() {
    // A force of 1e300 N overflows the rope rates within the first step: the integrator
    // reports a non-finite state and the crane keeps its last good state and time. (Two
    // steps with the same inputs first: Dormand-Prince then has a step ahead, which no
    // refused step may use or change.)
    let dop853 = Solver::Dop853 {
        rtol: 1e-8,
        atol: 1e-8,
    };
    for solver in [dp(1e-8), dop853, Solver::Rk4 { h_int: 1e-3 }] {
        let mut c = crane(0.2, -0.1, DriveMode::Force, solver);
        c.advance(0.1, &DriveInputs::default()).unwrap();
        c.advance(0.01, &DriveInputs::default()).unwrap();
        let ahead = c.state_vector().len() > c.state_vector_len();
        assert_eq!(ahead, solver != Solver::Rk4 { h_int: 1e-3 }, "{solver:?}");
        let before = c.clone();
        let huge = DriveInputs::held(InputValues {
            f_x: 1e300,
            ..Default::default()
        });
        let err = c.advance(0.1, &huge).unwrap_err();
        assert!(
            matches!(err, CraneError::Integration(OdeError::NonFinite { .. })),
            "{solver:?}: {err}"
        );
        assert_eq!(c.state_vector(), before.state_vector());
        // NaN inputs and bad step sizes are refused before integrating.
        let mut nan = DriveInputs::default();
        nan.slope.x_ref = f64::NAN;
        match c.advance(0.1, &nan) {
            Err(CraneError::Input(e)) => assert_eq!(e.name, "x_ref"),
            other => panic!("{other:?}"),
        }
        for h in [0.0, -0.001, -0.1, f64::NAN, f64::INFINITY] {
            let err = c.advance(h, &DriveInputs::default()).unwrap_err();
            assert!(matches!(
                err,
                CraneError::Integration(OdeError::InvalidInterval { .. })
            ));
        }
        assert_eq!(c.state_vector(), before.state_vector());
        // ... and the crane carries on from there exactly as an untouched copy does.
        let mut copy = before.clone();
        c.advance(0.1, &DriveInputs::default()).unwrap();
        copy.advance(0.1, &DriveInputs::default()).unwrap();
        assert_eq!(c.state_vector(), copy.state_vector());
    }
}

#[test]
fn bad_saved_states_are_refused() {
    // The vector is [time, 8 state values, step, l_rope, the 4 of the swing, the held
    // inputs' flag and 7 values]: 23 values; a negative step, a rope outside [l_min,
    // l_max] = [0.5, 20] m or a flag other than 0 or 1 is refused like a non-finite value.
    let mut c = crane(0.1, 0.0, DriveMode::Force, dp(1e-8));
    let good = c.state_vector();
    assert_eq!(good.len(), 23);
    assert!(matches!(
        c.restore(&good[..10]),
        Err(CraneError::StateLength {
            expected: 23,
            ahead: 59,
            found: 10
        })
    ));
    let bad_values = [
        (3, f64::NAN),
        (0, f64::INFINITY),
        (9, -1e-3),
        (10, 0.4),
        (10, 20.5),
        (10, f64::NAN),
        (13, f64::INFINITY),
        (15, 0.5),
        (17, f64::NAN),
    ];
    for (index, value) in bad_values {
        let mut bad = good.clone();
        bad[index] = value;
        match c.restore(&bad) {
            Err(CraneError::StateValue { index: i, .. }) => assert_eq!(i, index),
            other => panic!("{other:?}"),
        }
    }
    assert_eq!(c.state_vector(), good);

    // Two steps with the same held inputs: the second steps past its end, and the vector
    // carries that step (3 + 7 x 8 values after the 23: t0, h, next step, ...). Refused: a
    // step of length <= 0, a step ahead without held inputs (flag 0), held inputs with
    // the rope moving (l_dot at 22), and a step that does not hold the saved state (moved
    // in time, or the state changed in its last bit: refused at the step's t0, 23).
    let inputs = DriveInputs::held(InputValues::default());
    c.advance(0.01, &inputs).unwrap();
    c.advance(0.01, &inputs).unwrap();
    let ahead = c.state_vector();
    assert_eq!((ahead.len(), ahead[15]), (23 + 59, 1.0));
    let nudged = f64::from_bits(ahead[3].to_bits() + 1);
    let refusals = [
        (15, 0.0, 15),
        (24, 0.0, 24),
        (25, -1.0, 25),
        (30, f64::NAN, 30),
        (22, 0.1, 22),
        (23, ahead[23] - 100.0, 23),
        (3, nudged, 23),
    ];
    for (index, value, refused_at) in refusals {
        let mut bad = ahead.clone();
        bad[index] = value;
        match c.restore(&bad) {
            Err(CraneError::StateValue { index: i, .. }) => assert_eq!(i, refused_at),
            other => panic!("{index}: {other:?}"),
        }
    }
    assert_eq!(c.state_vector(), ahead);
    c.restore(&good).unwrap();
    assert_eq!(c.state_vector(), good);
}

#[test]
fn kinematic_mode_reports_the_force_that_realises_the_acceleration() {
    // Once the sway has died out under a constant acceleration the whole crane accelerates
    // together: F_x -> (M_x + m) a_x. Here the swing persists (no damping), so compare the
    // average over a full swing period instead, where the payload's oscillating reaction
    // averages out: (M_x + m) a = 17000 * 0.05 = 850 N (measured 849.998 N).
    let mut c = crane(0.0, 0.0, DriveMode::Kinematic, dp(1e-10));
    let u = InputValues {
        a_x: 0.05,
        ..Default::default()
    };
    let period = TAU / c.params().omega_n();
    let n = 1000;
    let mut sum = 0.0;
    for _ in 0..n {
        c.advance(period / n as f64, &DriveInputs::held(u)).unwrap();
        sum += c.outputs(&DriveInputs::held(u)).force_x;
    }
    let mean = sum / n as f64;
    println!("kinematic mean force {mean:.3} N");
    assert!((mean - 850.0).abs() < 0.85, "mean force {mean}");
    assert!(
        (c.state()[4] - 0.05 * period).abs() < 1e-12,
        "the cart follows a exactly"
    );
}

/// Inputs that pay the rope out at `l_dot` with slope `l_dd` over a step (everything else
/// at zero).
fn hoist(l_dot: f64, l_dd: f64) -> DriveInputs {
    let mut u = DriveInputs::default();
    u.value.l_dot = l_dot;
    u.slope.l_dot = l_dd;
    u
}

#[test]
fn energy_gained_while_hoisting_is_the_drive_work_less_the_winch_work() {
    // Force mode, constant forces (2 kN, -1.5 kN) from large angles and rates, the rope paid
    // out at l_dot = 0.4 - 0.08 t over 10 s (l'' = -0.08 m/s^2; 2.5 m -> 2.5 + 4 - 4 = 2.5 m,
    // longest 3.5 m at 5 s). dE/dt = F . (x', y') - T_rope l_dot, so
    // E(10) - E(0) = f_x (x - x_0) + f_y (y - y_0) - integral of T_rope l_dot dt, the last by
    // Simpson's rule on the 10 ms communication points (its error, h^4/180 of the fourth
    // derivative, ~1e-9 relative). DP at 1e-10. Measured mismatch 1.5e-9 of the total work
    // (E gained 50499.6 J = drive work 49307.6 J + 1192.0 J from the winch).
    let mut c = crane(0.3, -0.2, DriveMode::Force, dp(1e-10));
    set_rates(&mut c, [0.2, -0.1, 0.4, -0.3]);
    let (h, n) = (0.01, 1000);
    let at = |k: usize| {
        let t = k as f64 * h;
        let mut u = hoist(0.4 - 0.08 * t, -0.08);
        (u.value.f_x, u.value.f_y) = (2_000.0, -1_500.0);
        u
    };
    let o0 = c.outputs(&at(0));
    let winch_power =
        |o: &antisway::crane::Outputs, u: &DriveInputs| o.rope_tension * u.value.l_dot;
    let mut power = vec![winch_power(&o0, &at(0))];
    for k in 0..n {
        c.advance(h, &at(k)).unwrap();
        power.push(winch_power(&c.outputs(&at(k + 1)), &at(k + 1)));
    }
    let simpson: f64 = (0..n / 2)
        .map(|i| h / 3.0 * (power[2 * i] + 4.0 * power[2 * i + 1] + power[2 * i + 2]))
        .sum();
    let o = c.outputs(&at(n));
    let drive_work = 2_000.0 * (o.x - o0.x) - 1_500.0 * (o.y - o0.y);
    let gained = o.energy - o0.energy;
    let scale = drive_work.abs() + simpson.abs();
    let mismatch = (gained - (drive_work - simpson)).abs() / scale;
    println!(
        "hoisting run: E gained {gained:.3} J, drive work {drive_work:.3} J, integral of T_rope l_dot \
         {simpson:.3} J, mismatch {mismatch:.2e}; rope {:.12} m",
        o.rope_length
    );
    assert!((o.rope_length - 2.5).abs() < 1e-12, "l = {}", o.rope_length);
    assert!(simpson.abs() > 1e3, "the winch did work");
    assert!(mismatch < 1e-7, "mismatch {mismatch:e}");
}

#[test]
fn momenta_stay_conserved_while_hoisting() {
    // x and y stay cyclic with l(t) prescribed, so with f = 0 the momenta
    // M_x x' + m x_p', M_y y' + m y_p' (x_p' including l' along the rope) are conserved
    // while the rope pays out at 0.3 m/s for 10 s. Relative to m l omega_n as in
    // conservation_drift; measured ~1e-11.
    let mut c = crane(0.6, -0.4, DriveMode::Force, dp(1e-10));
    set_rates(&mut c, [0.3, -0.2, 0.5, 0.4]);
    let u = hoist(0.3, 0.0);
    let p0 = c.momentum(&u);
    let scale = c.params().m * c.params().l * c.params().omega_n();
    let mut worst = 0.0f64;
    for _ in 0..100 {
        c.advance(0.1, &u).unwrap();
        let p = c.momentum(&u);
        worst = worst.max((p[0] - p0[0]).abs().max((p[1] - p0[1]).abs()) / scale);
    }
    println!("hoisting momentum drift {worst:.2e}");
    assert!(worst < 1e-8, "drift {worst:e}");
    assert!((c.rope_length() - 5.5).abs() < 1e-12);
}

/// The peaks of |theta_x| of a held-cart crane hoisted at `l_dot` from 2.5 m for `t_end`,
/// each as (time, amplitude, rope length), from a parabola through the three samples
/// around the peak (10 ms apart).
fn hoisted_swing_peaks(theta_0: f64, l_dot: f64, t_end: f64) -> Vec<(f64, f64, f64)> {
    let mut c = crane(theta_0, 0.0, DriveMode::Kinematic, dp(1e-11));
    let h = 0.01;
    let mut samples = vec![(c.time(), c.state()[2].abs(), c.rope_length())];
    while c.time() < t_end - 1e-9 {
        c.advance(h, &hoist(l_dot, 0.0)).unwrap();
        samples.push((c.time(), c.state()[2].abs(), c.rope_length()));
    }
    samples
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1)
        .map(|w| {
            let (a, b, c) = (w[0].1, w[1].1, w[2].1);
            let curvature = a - 2.0 * b + c;
            let shift = 0.5 * (a - c) / curvature;
            let peak = b - 0.25 * (a - c) * shift;
            (w[1].0 + shift * h, peak, w[1].2 + l_dot * shift * h)
        })
        .collect()
}

#[test]
fn a_slowly_hoisted_swing_follows_sqrt_g_over_l_and_the_adiabatic_amplitude_law() {
    // Carts held, 0.02 rad swing, the rope paid out from 2.5 m to 10 m at 0.025 m/s (the
    // slowness l' / (l omega) = l' / sqrt(g l) is 0.005 at the start). The pendulum row is
    // l th'' + 2 l' th' + g th = 0: its frequency at each instant is sqrt(g / l(t)), and the
    // adiabatic invariant (swing energy / frequency ~ m g l th^2 / sqrt(g/l)) makes the
    // amplitude scale as l^(-3/4): 4^(-3/4) = 0.354 over the run. (A Coriolis term l' th'
    // instead of 2 l' th' would give l^(-1/4), 0.707.)
    // Half periods between peaks against pi sqrt(l_mid / g): corrections O(eps^2) ~ 1e-5
    // and the peak interpolation error; measured 2.8e-5 relative (bound 2e-4). Amplitude
    // times l^(3/4) against the first full peak's: measured spread 4.3e-6 (bound 1e-4),
    // the amplitude ratio 0.3622 as (9.992 / 2.580)^(-3/4).
    let g = CraneParams::default().g;
    let peaks = hoisted_swing_peaks(0.02, 0.025, 300.0);
    let mut worst_period = 0.0f64;
    for pair in peaks.windows(2) {
        let ((t0, _, l0), (t1, _, l1)) = (pair[0], pair[1]);
        let expected = PI * (0.5 * (l0 + l1) / g).sqrt();
        worst_period = worst_period.max(((t1 - t0) - expected).abs() / expected);
    }
    let invariant = |&(_, a, l): &(f64, f64, f64)| a * l.powf(0.75);
    let reference = invariant(&peaks[1]);
    let worst_amplitude = peaks[1..]
        .iter()
        .map(|p| (invariant(p) / reference - 1.0).abs())
        .fold(0.0, f64::max);
    let (first, last) = (peaks[1], peaks[peaks.len() - 1]);
    println!(
        "{} peaks, l {:.3} -> {:.3} m, amplitude {:.5} -> {:.5} rad (ratio {:.4}, l^-3/4 law \
         {:.4}); half-period error {worst_period:.2e}, invariant spread {worst_amplitude:.2e}",
        peaks.len(),
        first.2,
        last.2,
        first.1,
        last.1,
        last.1 / first.1,
        (last.2 / first.2).powf(-0.75)
    );
    assert!(last.2 > 9.9, "the rope reached {} m", last.2);
    assert!(worst_period < 2e-4, "half-period error {worst_period:e}");
    assert!(
        worst_amplitude < 1e-4,
        "invariant spread {worst_amplitude:e}"
    );
}

#[test]
fn rope_tension_is_the_weight_at_rest_and_less_while_paying_out_faster() {
    // Rope vertical, carts held: T_rope = m g = 68670 N hanging at rest; with the rope paid
    // out at an accelerating speed (l'' = 0.4 m/s^2, the payload accelerating downwards)
    // T_rope = m (g - l'') = 7000 * 9.41 = 65870 N at every instant (lowering under an
    // accelerating hoist rope; hoisting up with acceleration a, l'' = -a, gives m (g + a)).
    let mut c = crane(0.0, 0.0, DriveMode::Kinematic, dp(1e-10));
    let rest = c.outputs(&DriveInputs::default()).rope_tension;
    assert!((rest - 68_670.0).abs() < 1e-9, "T = {rest}");
    for (l_dd, expected) in [(0.4, 65_870.0), (-0.4, 71_470.0)] {
        let mut c = c.clone();
        for k in 0..10 {
            let u = hoist(l_dd * 0.1 * k as f64, l_dd);
            c.advance(0.1, &u).unwrap();
        }
        let now = hoist(l_dd, l_dd);
        let tension = c.outputs(&now).rope_tension;
        println!(
            "l'' = {l_dd}: T_rope = {tension:.6} N, l = {:.6} m",
            c.rope_length()
        );
        assert!((tension - expected).abs() < 1e-6, "T = {tension}");
        assert!((c.rope_length() - (2.5 + 0.5 * l_dd)).abs() < 1e-12);
    }
    c.advance(0.1, &DriveInputs::default()).unwrap();
    assert_eq!(c.rope_length(), 2.5);
}

#[test]
fn a_step_that_would_take_the_rope_past_a_limit_is_refused_and_changes_nothing() {
    // Default limits [0.5, 20] m. From 2.5 m, reeling in at 1 m/s for 2.5 s would end at
    // 0 m: refused, naming the length it would reach and when. A speed that turns within the
    // step (-1.5 m/s rising at 1 m/s^2 over 3 s: lowest 2.5 - 1.125 = 1.375 m at 1.5 s) is
    // fine; -2.2 m/s turning at 2.2 s dips to 2.5 - 2.42 = 0.08 m at t = 2.2 s and is refused
    // even though it ends at 2.5 - 4.84 + 4.5 = 2.16 m.
    let mut c = crane(0.1, 0.0, DriveMode::Kinematic, dp(1e-8));
    c.advance(0.1, &DriveInputs::default()).unwrap();
    let before = c.clone();
    match c.advance(2.5, &hoist(-1.0, 0.0)) {
        Err(CraneError::RopeLimit {
            length,
            time,
            l_min,
            l_max,
        }) => {
            assert!(length.abs() < 1e-12 && (time - 2.6).abs() < 1e-12);
            assert_eq!((l_min, l_max), (0.5, 20.0));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(c.state_vector(), before.state_vector());
    let err = c.advance(3.0, &hoist(-2.2, 1.0)).unwrap_err();
    assert!(
        matches!(err, CraneError::RopeLimit { length, time, .. }
            if (length - 0.08).abs() < 1e-12 && (time - 2.3).abs() < 1e-12),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .contains("l_rope would leave [l_min, l_max] = [0.5, 20] m"),
        "{err}"
    );
    assert_eq!(c.state_vector(), before.state_vector());
    c.advance(3.0, &hoist(-1.5, 1.0)).unwrap();
    assert!((c.rope_length() - (2.5 - 4.5 + 4.5)).abs() < 1e-12);
    // Paying out past l_max = 20 m: 2.5 + 2 * 9 = 20.5 m.
    let mut c = before.clone();
    assert!(matches!(
        c.advance(9.0, &hoist(2.0, 0.0)),
        Err(CraneError::RopeLimit { .. })
    ));
    assert_eq!(c.state_vector(), before.state_vector());
}

#[test]
fn a_restored_state_continues_bit_for_bit_while_hoisting() {
    // The rope length is part of the saved state: saved mid-hoist and restored into a crane
    // started with another rope, the continuation is the uninterrupted run exactly.
    let u = hoist(0.2, -0.01);
    let mut a = crane(0.2, -0.1, DriveMode::Kinematic, dp(1e-9));
    for _ in 0..10 {
        a.advance(0.1, &u).unwrap();
    }
    let saved = a.state_vector();
    // Each step of 0.1 s adds 0.2 * 0.1 - 0.01 * 0.1^2 / 2 = 0.01995 m.
    assert!(
        (saved[10] - (2.5 + 10.0 * 0.01995)).abs() < 1e-12,
        "{saved:?}"
    );
    for _ in 0..10 {
        a.advance(0.1, &u).unwrap();
    }
    let params = CraneParams {
        l: 7.0,
        ..Default::default()
    };
    let mut b = Crane::new(params, DriveMode::Kinematic, dp(1e-9), 0.0).unwrap();
    b.restore(&saved).unwrap();
    for _ in 0..10 {
        b.advance(0.1, &u).unwrap();
    }
    assert_eq!(a.state_vector(), b.state_vector());
}

#[test]
fn dop853_follows_a_held_staircase_as_dormand_prince_does_in_fewer_evaluations() {
    // The references of a PD move held over each 10 ms step (a staircase, as a master
    // feeds them), 8 s: the force jumps at every step, so each step is integrated afresh.
    // Against Dormand-Prince 5(4) at rtol = 1e-12, both methods at the default tolerances
    // (rtol 1e-8, atol 1e-10) end within 1e-9 in positions and angles (measured: 1.8e-11
    // and 4.3e-13). DOP853 takes one step per 10 ms, 12 evaluations (the first stage and
    // 11 more; measured 12.09 per step), Dormand-Prince 5(4) about 27: under half.
    let run = |solver: Solver| {
        let mut c = crane(0.0, 0.0, DriveMode::Position, solver);
        for k in 0..800 {
            let t = f64::from(k) * 0.01;
            let inputs = DriveInputs::held(InputValues {
                x_ref: 0.5 * t,
                y_ref: 0.25 * t,
                ..Default::default()
            });
            c.advance(0.01, &inputs).unwrap();
        }
        (*c.state(), c.rhs_evaluations())
    };
    let (reference, _) = run(dp(1e-12));
    let defaults = |dop: bool| {
        let (rtol, atol) = (1e-8, 1e-10);
        if dop {
            Solver::Dop853 { rtol, atol }
        } else {
            Solver::DormandPrince { rtol, atol }
        }
    };
    let (five, five_evaluations) = run(defaults(false));
    let (eight, eight_evaluations) = run(defaults(true));
    for (name, s) in [("DormandPrince", five), ("Dop853", eight)] {
        let error = (0..4)
            .map(|i| (s[i] - reference[i]).abs())
            .fold(0.0, f64::max);
        assert!(error < 1e-9, "{name}: error {error:e}");
    }
    assert!(eight_evaluations < 800 * 25 / 2, "{eight_evaluations}");
    assert!(
        2 * eight_evaluations < five_evaluations,
        "{eight_evaluations} against {five_evaluations}"
    );
}
